#include "statics/statics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/rope_path.h"

namespace liftplan {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kLengthScale = 10.0;  // m: moments are compared with forces over this arm
constexpr double kPi = 3.14159265358979323846;

// One unknown of the Newton system.
// kActuator is one controller's s: every actuator it drives moves by it (value = initial + s).
struct Unknown {
  enum class Kind { kTranslation, kAngle, kBall, kActuator, kLambda };
  Kind kind = Kind::kTranslation;
  int body = -1;        // coupling coordinates
  int axis = 0;         // 0..2
  int actuator = -1;    // kActuator: the controller's first actuator
  int lambda = -1;      // kLambda: index into the constraint list
  int controller = -1;  // kActuator
};

// One kinematic constraint row: a suppressed DOF of an extra coupling, or a cylinder.
struct ConstraintRow {
  enum class Kind { kExtra, kCylinder };
  Kind kind = Kind::kExtra;
  int body = -1;   // kExtra: the body that owns the coupling
  int extra = -1;  // index into body.extra
  int dof = 0;     // 0..5
  int actuator = -1;
};

struct Equation {
  int controller = -1;
  double value = 0.0;
};

// A force (and a free moment) applied to a body at a point, vessel axes.
struct AppliedForce {
  int body = kVessel;
  Vector3d point = Vector3d::Zero();
  Vector3d force = Vector3d::Zero();
  Vector3d moment = Vector3d::Zero();
};

struct State {
  Configuration config;
  VectorXd lambda;
  std::vector<std::vector<bool>> touched;  // per rope, the last contact pattern
};

struct Evaluation {
  std::vector<Pose> poses;
  std::vector<AppliedForce> forces;
  std::vector<RopeState> ropes;
  std::vector<double> support_reaction;  // per body, N
  VectorXd residual;
};

Vector3d LogRotation(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Matrix3d ExpRotation(const Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

class Problem {
 public:
  Problem(const SceneModel& model, const Kinematics& kin, const std::vector<StaticsTarget>& targets,
          const std::vector<bool>& rope_active, const std::vector<double>& tugger_tension,
          const std::vector<double>& support_height)
      : model_(model),
        kin_(kin),
        rope_active_(rope_active),
        tugger_tension_(tugger_tension),
        support_height_(support_height) {
    if (support_height_.empty()) {
      for (const Body& b : model.bodies) {
        support_height_.push_back(b.supports.vertices.empty() ? std::nan("") : b.supports.height);
      }
    }
    if (rope_active_.empty()) {
      rope_active_.resize(model.ropes.size());
      for (size_t r = 0; r < model.ropes.size(); ++r)
        rope_active_[r] = model.ropes[r].initially_active;
    }
    if (tugger_tension_.empty()) {
      for (const Rope& r : model.ropes) tugger_tension_.push_back(r.tension);
    }
    weight_ = 0.0;
    for (const Body& b : model.bodies) weight_ += b.mass * model.gravity;
    weight_ = std::max(weight_, 1.0);

    // Coupling coordinates: every free DOF of every body's coupling to its parent.
    for (int b : kin.order()) {
      const Coupling& c = model.bodies[b].primary;
      for (int d = 0; d < 3; ++d) {
        if (!c.dofs[d].Suppressed()) {
          unknowns_.push_back({Unknown::Kind::kTranslation, b, d, -1, -1, -1});
        }
      }
      const bool ball = IsBall(c);
      for (int d = 3; d < 6; ++d) {
        if (!c.dofs[d].Suppressed()) {
          unknowns_.push_back(
              {ball ? Unknown::Kind::kBall : Unknown::Kind::kAngle, b, d - 3, -1, -1, -1});
        }
      }
    }
    coordinate_count_ = static_cast<int>(unknowns_.size());

    // Constraint rows.
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      for (size_t e = 0; e < model.bodies[b].extra.size(); ++e) {
        for (int d = 0; d < 6; ++d) {
          if (model.bodies[b].extra[e].dofs[d].Suppressed()) {
            rows_.push_back(
                {ConstraintRow::Kind::kExtra, static_cast<int>(b), static_cast<int>(e), d, -1});
          }
        }
      }
    }
    for (size_t a = 0; a < model.actuators.size(); ++a) {
      if (model.actuators[a].kind == Actuator::Kind::kCylinder) {
        rows_.push_back({ConstraintRow::Kind::kCylinder, -1, -1, 0, static_cast<int>(a)});
      }
    }

    // Controllers. slew_angle and actuator controllers set each of their actuators to the
    // reference. The others need the equilibrium: one unknown s per controller, and every
    // actuator it drives moves by s, keeping its offset from the scene's initial value
    // (value = initial + s; Synchronise). spreader_yaw drives tugger winches: s is a tension.
    driven_.assign(model.actuators.size(), -1);
    for (const StaticsTarget& t : targets) {
      const Controller& c = model.controllers.at(t.controller);
      for (int a : c.actuators) {
        if (driven_[a] >= 0 && driven_[a] != t.controller) {
          throw std::invalid_argument("controllers '" + model.controllers[driven_[a]].name +
                                      "' and '" + c.name + "' both drive '" +
                                      model.actuators[a].name + "'");
        }
        driven_[a] = t.controller;
        const Actuator& act = model.actuators[a];
        if (act.kind == Actuator::Kind::kTuggerWinch && !rope_active_[act.rope]) {
          throw std::invalid_argument("controller '" + c.name + "' turns its bar by tugger '" +
                                      act.name + "', which is not attached in this step");
        }
      }
      if (c.kind == Controller::Kind::kSlewAngle || c.kind == Controller::Kind::kActuator) {
        direct_.push_back(t);
      } else {
        equations_.push_back({t.controller, t.value});
        unknowns_.push_back({Unknown::Kind::kActuator, -1, 0, c.actuators[0], -1, t.controller});
      }
    }
    tugger_winch_.assign(model.ropes.size(), -1);
    for (size_t a = 0; a < model.actuators.size(); ++a) {
      if (model.actuators[a].kind == Actuator::Kind::kTuggerWinch) {
        tugger_winch_[model.actuators[a].rope] = static_cast<int>(a);
      }
    }
    for (size_t i = 0; i < rows_.size(); ++i) {
      unknowns_.push_back({Unknown::Kind::kLambda, -1, 0, -1, static_cast<int>(i), -1});
    }
    g_ = GravityInVessel(model);
  }

  // Where each support vertex sticks: where it stands at the warm start.
  void AnchorSupports(const Configuration& start) {
    Configuration c = start;
    kin_.ApplyActuators(c);
    std::vector<Pose> poses;
    kin_.Poses(c, poses);
    support_anchor_.assign(model_.bodies.size(), {});
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
      for (int v : model_.bodies[b].supports.vertices) {
        support_anchor_[b].push_back(poses[b].Apply(model_.bodies[b].vertices[v].p_B));
      }
    }
  }

  int size() const { return static_cast<int>(unknowns_.size()); }
  double weight() const { return weight_; }
  const std::vector<Unknown>& unknowns() const { return unknowns_; }
  int coordinate_count() const { return coordinate_count_; }
  int row_count() const { return static_cast<int>(rows_.size()); }
  const std::vector<ConstraintRow>& rows() const { return rows_; }

  void ApplyDirect(Configuration& config) const {
    for (const StaticsTarget& t : direct_) {
      for (int a : model_.controllers[t.controller].actuators) config.actuator[a] = t.value;
    }
  }

  // Puts the warm start on the rule: the actuators of one controller keep their offsets from
  // `initial` (the first one's offset is s), and a tugger winch that no controller drives
  // holds its tugger's set tension.
  void Synchronise(Configuration& config, const std::vector<double>& initial) const {
    for (const Unknown& u : unknowns_) {
      if (u.kind != Unknown::Kind::kActuator) continue;
      const std::vector<int>& acts = model_.controllers[u.controller].actuators;
      const int first = acts[0];
      // A cylinder length of 0 is one that nothing has set yet: start at the initial lengths.
      const bool unset = model_.actuators[first].kind == Actuator::Kind::kCylinder &&
                         !(config.actuator[first] > 0);
      const double s = unset ? 0.0 : config.actuator[first] - initial[first];
      for (int a : acts) config.actuator[a] = initial[a] + s;
    }
    for (size_t a = 0; a < model_.actuators.size(); ++a) {
      const Actuator& act = model_.actuators[a];
      if (act.kind == Actuator::Kind::kTuggerWinch && driven_[a] < 0) {
        config.actuator[a] = tugger_tension_[act.rope];
      }
    }
  }

  bool IsTension(int j) const {
    const Unknown& u = unknowns_[j];
    return u.kind == Unknown::Kind::kActuator &&
           model_.actuators[u.actuator].kind == Actuator::Kind::kTuggerWinch;
  }

  // When no equilibrium was found: where the solved tuggers got to, as a hint that the yaw may
  // be beyond what they can hold (a tugger whose lever arm about the bar's pin vanishes).
  std::string TuggerHint(const Configuration& config) const {
    std::string out;
    for (const Equation& e : equations_) {
      const Controller& c = model_.controllers[e.controller];
      if (c.kind != Controller::Kind::kSpreaderYaw) continue;
      std::string tuggers;
      for (int a : c.actuators) {
        char text[160];
        std::snprintf(text, sizeof text, "%s tugger '%s' at %.1f kN", tuggers.empty() ? "" : ",",
                      model_.actuators[a].name.c_str(), config.actuator[a] / 1000.0);
        tuggers += text;
      }
      out += " (controller '" + c.name + "' last had" + tuggers +
             ": the yaw may be more than the tuggers can hold)";
    }
    return out;
  }

  // After convergence: why the equilibrium cannot be had (a tugger that would have to push),
  // or "".
  std::string Infeasible(const Configuration& config) const {
    for (size_t i = 0; i < equations_.size(); ++i) {
      const Controller& c = model_.controllers[equations_[i].controller];
      for (int a : c.actuators) {
        const Actuator& act = model_.actuators[a];
        if (act.kind != Actuator::Kind::kTuggerWinch || config.actuator[a] >= 0.0) continue;
        char text[200];
        std::snprintf(text, sizeof text,
                      "controller '%s' at %.2f deg needs tugger '%s' to push with %.1f kN; a "
                      "tugger line only pulls (command a smaller yaw, or change the tension of "
                      "the tuggers that hold against it)",
                      c.name.c_str(), equations_[i].value * 180.0 / kPi, act.name.c_str(),
                      -config.actuator[a] / 1000.0);
        return text;
      }
    }
    return "";
  }

  // Row scale: what a unit of each equation is worth.
  VectorXd RowScale() const {
    VectorXd s(size());
    for (int i = 0; i < coordinate_count_; ++i) {
      s[i] = unknowns_[i].kind == Unknown::Kind::kTranslation ? 1.0 / weight_
                                                              : 1.0 / (weight_ * kLengthScale);
    }
    int k = coordinate_count_;
    for (const ConstraintRow& r : rows_) {
      s[k++] = (r.kind == ConstraintRow::Kind::kCylinder || r.dof < 3) ? 1.0 / kLengthScale : 1.0;
    }
    for (const Equation& e : equations_) s[k++] = IsAngle(e.controller) ? 1.0 : 1.0 / kLengthScale;
    return s;
  }

  // Unknown scale: the size of a unit step in each unknown.
  VectorXd ColumnScale() const {
    VectorXd s(size());
    for (int i = 0; i < size(); ++i) {
      s[i] = unknowns_[i].kind == Unknown::Kind::kLambda || IsTension(i) ? weight_ : 1.0;
    }
    return s;
  }

  // The largest change of unknown j in one Newton step; 0 for no limit.
  double StepLimit(int j) const {
    const Unknown& u = unknowns_[j];
    switch (u.kind) {
      case Unknown::Kind::kTranslation:
        return 2.0;
      case Unknown::Kind::kAngle:
      case Unknown::Kind::kBall:
        return 0.5;
      case Unknown::Kind::kActuator:
        switch (model_.actuators[u.actuator].kind) {
          case Actuator::Kind::kWinch:
            return 20.0;
          case Actuator::Kind::kCylinder:
            return 2.0;
          case Actuator::Kind::kTuggerWinch:
            return 1.0;  // of the total weight (the column scale)
          default:
            return 0.2;
        }
      case Unknown::Kind::kLambda:
        return 0.0;
    }
    return 0.0;
  }

  void Step(State& state, const VectorXd& dx) const {
    for (int i = 0; i < size(); ++i) {
      const Unknown& u = unknowns_[i];
      switch (u.kind) {
        case Unknown::Kind::kTranslation:
          state.config.translation[u.body][u.axis] += dx[i];
          break;
        case Unknown::Kind::kAngle:
          state.config.angles[u.body][u.axis] += dx[i];
          break;
        case Unknown::Kind::kBall: {
          Vector3d w = Vector3d::Zero();
          w[u.axis] = dx[i];
          state.config.ball[u.body] = state.config.ball[u.body] * ExpRotation(w);
          break;
        }
        case Unknown::Kind::kActuator: {
          // The controller's actuators move together. A winch cannot pay out less than nothing.
          const std::vector<int>& acts = model_.controllers[u.controller].actuators;
          double d = dx[i];
          for (int a : acts) {
            if (model_.actuators[a].kind == Actuator::Kind::kWinch) {
              d = std::max(d, 1e-3 - state.config.actuator[a]);
            }
          }
          for (int a : acts) state.config.actuator[a] += d;
          break;
        }
        case Unknown::Kind::kLambda:
          state.lambda[u.lambda] += dx[i];
          break;
      }
    }
    // Keep ball rotations orthonormal.
    for (Matrix3d& R : state.config.ball) {
      const Eigen::Quaterniond q(R);
      R = q.normalized().toRotationMatrix();
    }
  }

  // With `linearize` (the unperturbed evaluation the Jacobian is taken about), a slack rope and a
  // support out of contact act as springs of a thousandth of their stiffness that are relaxed
  // at that point: the Jacobian then still sees the direction that takes up the slack or makes
  // the contact, without a made-up force of its own.
  void Evaluate(const State& state, Evaluation& out, const Evaluation* linearize = nullptr) const {
    Configuration config = state.config;
    kin_.ApplyActuators(config);
    kin_.Poses(config, out.poses);
    const std::vector<Pose>& poses = out.poses;
    out.forces.clear();
    out.ropes.assign(model_.ropes.size(), RopeState{});

    // Gravity.
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
      const Body& body = model_.bodies[b];
      out.forces.push_back(
          {static_cast<int>(b), poses[b].Apply(body.cog_B), body.mass * g_, Vector3d::Zero()});
    }
    // Ropes, slings, grommets, tuggers.
    for (size_t r = 0; r < model_.ropes.size(); ++r) {
      const Rope& rope = model_.ropes[r];
      RopeState& rs = out.ropes[r];
      rs.active = rope_active_[r];
      if (!rs.active) {
        rs.slack = true;
        continue;
      }
      const RopePath path = ComputeRopePath(model_, kin_, rope, poses, state.touched[r]);
      rs.touched = path.touched;
      rs.last_sheave = path.LastTouchedSheave(rope);
      rs.length = path.length;
      double T = 0.0;
      if (rope.kind == Rope::Kind::kTugger) {
        // A tugger winch holds the tension it is set to, or the one a controller solves for.
        T = tugger_winch_[r] >= 0 ? config.actuator[tugger_winch_[r]] : tugger_tension_[r];
        rs.unstretched = path.length;
      } else {
        const double payout = rope.path.front().kind == RopePoint::Kind::kWinch
                                  ? config.actuator[rope.path.front().index]
                                  : 0.0;
        rs.unstretched = UnstretchedLength(rope, payout);
        if (rs.unstretched > 0.0) {
          const double strain = (path.length - rs.unstretched) / rs.unstretched;
          if (strain > 0.0) {
            T = rope.ea * strain;
          } else if (linearize != nullptr && !linearize->ropes[r].touched.empty()) {
            T = 1e-3 * rope.ea * (path.length - linearize->ropes[r].length) / rs.unstretched;
          }
        }
      }
      rs.line_tension = T;
      rs.slack = !(T > 0.0);
      for (const RopeSpan& span : path.spans) {
        const double len = span.Length();
        if (len < 1e-12) continue;
        const Vector3d u = (span.p_b - span.p_a) / len;
        const double pull = span.multiplicity * T;
        if (span.body_a != kVessel)
          out.forces.push_back({span.body_a, span.p_a, pull * u, Vector3d::Zero()});
        if (span.body_b != kVessel)
          out.forces.push_back({span.body_b, span.p_b, -pull * u, Vector3d::Zero()});
        if (rope.weight > 0.0) {
          const Vector3d half = 0.5 * rope.weight * span.multiplicity * len * g_;
          if (span.body_a != kVessel)
            out.forces.push_back({span.body_a, span.p_a, half, Vector3d::Zero()});
          if (span.body_b != kVessel)
            out.forces.push_back({span.body_b, span.p_b, half, Vector3d::Zero()});
        }
      }
    }
    // Support planes push up on the vertices that press into them, and hold them sideways.
    out.support_reaction.assign(model_.bodies.size(), 0.0);
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
      const Body::Supports& sup = model_.bodies[b].supports;
      if (sup.vertices.empty() || !std::isfinite(support_height_[b])) continue;
      for (size_t k = 0; k < sup.vertices.size(); ++k) {
        const Vector3d p = poses[b].Apply(model_.bodies[b].vertices[sup.vertices[k]].p_B);
        const double depth = support_height_[b] - p.z();
        Vector3d push = Vector3d::Zero();
        if (depth > 0.0) {
          const Vector3d& at = support_anchor_[b][k];
          push.z() = sup.stiffness * depth;
          // A vertex that stood on the plane already sticks there. One that lands during this
          // solve is held softly (a thousandth of the stiffness) below where it hung: firm
          // enough to make its place definite, soft enough not to fight the slings that still
          // carry the load while it comes down.
          const double k = at.z() <= support_height_[b] ? sup.stiffness : 1e-3 * sup.stiffness;
          push.x() = k * (at.x() - p.x());
          push.y() = k * (at.y() - p.y());
        } else if (linearize != nullptr) {
          // Only a vertex close above its plane: one far above has no contact to make.
          const Vector3d p0 =
              linearize->poses[b].Apply(model_.bodies[b].vertices[sup.vertices[k]].p_B);
          if (p0.z() - support_height_[b] < 1.0) {
            push.z() = 1e-3 * sup.stiffness * (p0.z() - p.z());
          }
        }
        if (push.isZero(0.0)) continue;
        out.forces.push_back({static_cast<int>(b), p, push, Vector3d::Zero()});
        if (depth > 0.0) out.support_reaction[b] += push.z();
      }
    }
    // Constraint forces.
    VectorXd c(row_count());
    for (int i = 0; i < row_count(); ++i) {
      const ConstraintRow& row = rows_[i];
      const double lambda = state.lambda[i];
      if (row.kind == ConstraintRow::Kind::kCylinder) {
        const Actuator& a = model_.actuators[row.actuator];
        const Vector3d p_from = kin_.VertexPosition(poses, a.body, a.vertex);
        const Vector3d p_to = kin_.VertexPosition(poses, a.to_body, a.to_vertex);
        const Vector3d d = p_to - p_from;
        const double len = d.norm();
        const Vector3d u = len > 1e-12 ? Vector3d(d / len) : Vector3d::UnitZ();
        c[i] = len - config.actuator[row.actuator];
        if (a.to_body != kVessel)
          out.forces.push_back({a.to_body, p_to, lambda * u, Vector3d::Zero()});
        if (a.body != kVessel)
          out.forces.push_back({a.body, p_from, -lambda * u, Vector3d::Zero()});
        continue;
      }
      const Body& body = model_.bodies[row.body];
      const Coupling& e = body.extra[row.extra];
      const Pose& X_b = poses[row.body];
      const Pose X_t = e.parent == kVessel ? Pose{} : poses[e.parent];
      const Vector3d p_child =
          X_b.Apply(e.child_vertex >= 0 ? body.vertices[e.child_vertex].p_B : Vector3d::Zero());
      const Vector3d p_anchor =
          (e.parent_vertex >= 0 ? kin_.VertexPosition(poses, e.parent, e.parent_vertex) : X_t.p) +
          X_t.R * e.translation;
      if (row.dof < 3) {
        const Vector3d axis = X_t.R.col(row.dof);
        c[i] = axis.dot(p_child - p_anchor);
        out.forces.push_back({row.body, p_child, lambda * axis, Vector3d::Zero()});
        if (e.parent != kVessel)
          out.forces.push_back({e.parent, p_anchor, -lambda * axis, Vector3d::Zero()});
      } else {
        const Matrix3d R_target = X_t.R * RotationZYX(e.rotation);
        const Vector3d err = LogRotation(R_target.transpose() * X_b.R);
        const Vector3d axis = R_target.col(row.dof - 3);
        c[i] = err[row.dof - 3];
        out.forces.push_back({row.body, p_child, Vector3d::Zero(), lambda * axis});
        if (e.parent != kVessel)
          out.forces.push_back({e.parent, p_anchor, Vector3d::Zero(), -lambda * axis});
      }
    }

    // Generalized forces on the coupling coordinates.
    out.residual.resize(size());
    for (int j = 0; j < coordinate_count_; ++j) {
      const Unknown& u = unknowns_[j];
      const Matrix3d R_P = kin_.ParentAxes(poses, u.body);
      const Vector3d pivot = kin_.CouplingPoint(poses, config, u.body);
      Vector3d axis;
      switch (u.kind) {
        case Unknown::Kind::kTranslation:
          axis = R_P.col(u.axis);
          break;
        case Unknown::Kind::kAngle: {
          const Vector3d& a = config.angles[u.body];
          if (u.axis == 2) {
            axis = R_P * Vector3d::UnitZ();
          } else if (u.axis == 1) {
            axis = R_P * Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()).toRotationMatrix() *
                   Vector3d::UnitY();
          } else {
            axis = R_P *
                   (Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(a.y(), Vector3d::UnitY()))
                       .toRotationMatrix() *
                   Vector3d::UnitX();
          }
          break;
        }
        default:
          axis = poses[u.body].R.col(u.axis);
          break;
      }
      double q = 0.0;
      for (const AppliedForce& f : out.forces) {
        if (!kin_.IsAncestor(u.body, f.body)) continue;
        if (u.kind == Unknown::Kind::kTranslation) {
          q += f.force.dot(axis);
        } else {
          q += axis.dot((f.point - pivot).cross(f.force) + f.moment);
        }
      }
      out.residual[j] = q;
    }
    int k = coordinate_count_;
    for (int i = 0; i < row_count(); ++i) out.residual[k++] = c[i];
    for (const Equation& e : equations_) {
      double d = ControllerValue(e.controller, poses, config) - e.value;
      if (model_.controllers[e.controller].kind == Controller::Kind::kSpreaderYaw) {
        d = std::remainder(d, 2.0 * kPi);  // a turn either way is no error
      }
      out.residual[k++] = d;
    }
  }

  double ControllerValue(int controller, const std::vector<Pose>& poses,
                         const Configuration& config) const {
    const Controller& c = model_.controllers[controller];
    switch (c.kind) {
      case Controller::Kind::kLuffAngle: {
        const double s = std::clamp(poses[c.body].R(2, 0), -1.0, 1.0);
        return std::asin(s);
      }
      case Controller::Kind::kHookHeight:
        return poses[c.body].p.z() - model_.vessel.deck_height;
      case Controller::Kind::kHookBelowTip: {
        const Vector3d tip =
            poses[c.sheave_body].Apply(model_.bodies[c.sheave_body].sheaves[c.sheave].p_B);
        return tip.z() - poses[c.body].p.z();
      }
      case Controller::Kind::kOutreach: {
        const Vector3d d = poses[c.body].p - model_.cranes[c.crane].base;
        return std::hypot(d.x(), d.y());
      }
      case Controller::Kind::kSpreaderYaw: {
        // The heading of the bar's x axis in the vessel's x-y plane, positive towards y.
        const Matrix3d& R = poses[c.body].R;
        return std::atan2(R(1, 0), R(0, 0));
      }
      default:
        return config.actuator[c.actuators[0]];
    }
  }

  bool IsAngle(int controller) const {
    const Controller::Kind k = model_.controllers[controller].kind;
    return k == Controller::Kind::kLuffAngle || k == Controller::Kind::kSlewAngle ||
           k == Controller::Kind::kSpreaderYaw;
  }

  // Largest residuals by kind.
  void Measure(const VectorXd& F, StaticsResult& r) const {
    r.force_residual = r.moment_residual = r.constraint_residual = r.controller_residual = 0.0;
    for (int j = 0; j < coordinate_count_; ++j) {
      double& slot =
          unknowns_[j].kind == Unknown::Kind::kTranslation ? r.force_residual : r.moment_residual;
      slot = std::max(slot, std::abs(F[j]));
    }
    int k = coordinate_count_;
    for (int i = 0; i < row_count(); ++i)
      r.constraint_residual = std::max(r.constraint_residual, std::abs(F[k++]));
    for (size_t i = 0; i < equations_.size(); ++i) {
      r.controller_residual = std::max(r.controller_residual, std::abs(F[k++]));
    }
  }

  std::vector<std::string> Unsettled(const VectorXd& F, double force_tol, double moment_tol) const {
    std::vector<std::string> out;
    for (int j = 0; j < coordinate_count_; ++j) {
      const double tol = unknowns_[j].kind == Unknown::Kind::kTranslation ? force_tol : moment_tol;
      if (!(std::abs(F[j]) <= tol)) {
        const std::string& name = model_.bodies[unknowns_[j].body].name;
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
      }
    }
    return out;
  }

 private:
  const SceneModel& model_;
  const Kinematics& kin_;
  std::vector<bool> rope_active_;
  std::vector<double> tugger_tension_;
  std::vector<double> support_height_;
  std::vector<std::vector<Vector3d>> support_anchor_;  // per body and support vertex
  std::vector<Unknown> unknowns_;
  int coordinate_count_ = 0;
  std::vector<ConstraintRow> rows_;
  std::vector<Equation> equations_;
  std::vector<StaticsTarget> direct_;
  std::vector<int> driven_;        // per actuator: the controller in force that drives it, or -1
  std::vector<int> tugger_winch_;  // per rope: its tugger winch actuator, or -1
  Vector3d g_ = Vector3d::Zero();
  double weight_ = 1.0;
};

bool AllFinite(const VectorXd& v) { return v.allFinite(); }

}  // namespace

StaticsSolver::StaticsSolver(const SceneModel& model) : model_(model), kin_(model) {
  // The scene's initial actuator values, the origin of the offsets that several actuators of
  // one controller keep: as written, winch payouts and cylinder lengths from the geometry.
  Configuration c = kin_.Initial();
  InitializeWinchPayouts(model_, kin_, c);
  std::vector<Pose> poses;
  kin_.ApplyActuators(c);
  kin_.Poses(c, poses);
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const Actuator& act = model_.actuators[a];
    if (act.kind == Actuator::Kind::kCylinder && !(c.actuator[a] > 0.0)) {
      c.actuator[a] = (kin_.VertexPosition(poses, act.to_body, act.to_vertex) -
                       kin_.VertexPosition(poses, act.body, act.vertex))
                          .norm();
    }
  }
  initial_actuator_ = c.actuator;
}

StaticsResult StaticsSolver::Solve(Configuration& config, const std::vector<StaticsTarget>& targets,
                                   const std::vector<bool>& rope_active,
                                   const std::vector<double>& tugger_tension,
                                   const std::vector<double>& constraint_forces,
                                   const std::vector<double>& support_height) const {
  Problem problem(model_, kin_, targets, rope_active, tugger_tension, support_height);
  StaticsResult result;
  result.force_tolerance = 1e-8 * problem.weight();
  result.moment_tolerance = 1e-8 * problem.weight() * 1.0;
  constexpr double kConstraintTolerance = 1e-9;

  State state;
  state.config = config;
  problem.ApplyDirect(state.config);
  InitializeWinchPayouts(model_, kin_, state.config);
  problem.Synchronise(state.config, initial_actuator_);
  problem.AnchorSupports(state.config);
  state.lambda = VectorXd::Zero(problem.row_count());
  if (static_cast<int>(constraint_forces.size()) == problem.row_count()) {
    for (int i = 0; i < problem.row_count(); ++i) state.lambda[i] = constraint_forces[i];
  }
  state.touched.assign(model_.ropes.size(), {});

  const int n = problem.size();
  const VectorXd row_scale = problem.RowScale();
  const VectorXd col_scale = problem.ColumnScale();
  Evaluation eval;
  problem.Evaluate(state, eval);
  for (size_t r = 0; r < model_.ropes.size(); ++r) state.touched[r] = eval.ropes[r].touched;

  const auto converged = [&](const VectorXd& F) {
    StaticsResult m;
    problem.Measure(F, m);
    return m.force_residual <= result.force_tolerance &&
           m.moment_residual <= result.moment_tolerance &&
           m.constraint_residual <= kConstraintTolerance &&
           m.controller_residual <= kConstraintTolerance;
  };

  Eigen::MatrixXd J(n, n);
  Evaluation plus, minus;
  constexpr int kMaxIterations = 200;
  int iteration = 0;
  for (; iteration < kMaxIterations; ++iteration) {
    if (!AllFinite(eval.residual)) {
      result.failure = "the force balance became non-finite";
      break;
    }
    if (converged(eval.residual)) {
      result.converged = true;
      break;
    }
    // Central differences of the exact balances.
    for (int j = 0; j < n; ++j) {
      const Unknown& u = problem.unknowns()[j];
      const double h = u.kind == Unknown::Kind::kLambda || problem.IsTension(j)
                           ? problem.weight() * 1e-6
                       : (u.kind == Unknown::Kind::kAngle || u.kind == Unknown::Kind::kBall) ? 1e-7
                                                                                             : 1e-6;
      VectorXd dx = VectorXd::Zero(n);
      State sp = state, sm = state;
      dx[j] = h;
      problem.Step(sp, dx);
      dx[j] = -h;
      problem.Step(sm, dx);
      problem.Evaluate(sp, plus, &eval);
      problem.Evaluate(sm, minus, &eval);
      J.col(j) = (plus.residual - minus.residual) / (2.0 * h);
    }
    const Eigen::MatrixXd Js = row_scale.asDiagonal() * J * col_scale.asDiagonal();
    const VectorXd Fs = eval.residual.cwiseProduct(row_scale);
    // Minimum-norm Newton step: directions the balances do not feel (a hook's yaw on one rope)
    // get no motion. Central differences are good to about 1e-10, well below the cut.
    Eigen::BDCSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(1e-8);
    VectorXd dy = svd.solve(-Fs);
    if (!dy.allFinite()) dy.setZero();

    // Limit the step: no body turns more than half a radian or moves more than 2 m at once, no
    // actuator moves more than its own limit (Newton far from the solution overshoots).
    double biggest = 0.0;
    for (int j = 0; j < n; ++j) {
      const double limit = problem.StepLimit(j);
      if (limit > 0.0) biggest = std::max(biggest, std::abs(dy[j]) / limit);
    }
    if (biggest > 1.0) dy /= biggest;

    const double phi = Fs.squaredNorm();
    bool accepted = false;
    Evaluation trial;
    for (double alpha = 1.0; alpha > 1e-4 && !accepted; alpha *= 0.5) {
      State next = state;
      problem.Step(next, (alpha * dy).cwiseProduct(col_scale));
      problem.Evaluate(next, trial);
      if (!AllFinite(trial.residual)) continue;
      const double phi_next = trial.residual.cwiseProduct(row_scale).squaredNorm();
      if (phi_next <= (1.0 - 1e-4 * alpha) * phi) {
        state = next;
        eval = trial;
        accepted = true;
      }
    }
    if (!accepted) {
      // Levenberg-Marquardt steps when Newton's direction does not reduce the residual.
      const Eigen::MatrixXd A = Js.transpose() * Js;
      const VectorXd g = Js.transpose() * Fs;
      double mu = 1e-6 * std::max(A.diagonal().maxCoeff(), 1e-30);
      for (int attempt = 0; attempt < 12 && !accepted; ++attempt, mu *= 10.0) {
        Eigen::MatrixXd M = A;
        M.diagonal().array() += mu;
        const VectorXd step = M.ldlt().solve(-g);
        State next = state;
        problem.Step(next, step.cwiseProduct(col_scale));
        problem.Evaluate(next, trial);
        if (!AllFinite(trial.residual)) continue;
        if (trial.residual.cwiseProduct(row_scale).squaredNorm() < phi) {
          state = next;
          eval = trial;
          accepted = true;
        }
      }
    }
    if (!accepted) {
      result.failure = "no step reduces the force balance any further";
      break;
    }
    for (size_t r = 0; r < model_.ropes.size(); ++r) state.touched[r] = eval.ropes[r].touched;
  }
  if (iteration == kMaxIterations && !result.converged) {
    result.failure = "no equilibrium within " + std::to_string(kMaxIterations) + " iterations";
  }
  if (result.converged) {
    result.failure = problem.Infeasible(state.config);
    if (!result.failure.empty()) {
      result.converged = false;
      result.infeasible = true;
    }
  } else {
    result.failure += problem.TuggerHint(state.config);
  }
  result.iterations = iteration;
  problem.Measure(eval.residual, result);
  if (!result.converged) {
    result.unsettled =
        problem.Unsettled(eval.residual, result.force_tolerance, result.moment_tolerance);
  }

  // Loads: rope states, and the wrench at every coupling from the leaves to the vessel.
  kin_.ApplyActuators(state.config);
  config = state.config;
  result.poses = eval.poses;
  result.ropes = eval.ropes;
  result.support_reaction = eval.support_reaction;
  const size_t nb = model_.bodies.size();
  std::vector<Vector3d> f(nb, Vector3d::Zero()), m(nb, Vector3d::Zero()), o(nb);
  for (size_t b = 0; b < nb; ++b)
    o[b] = kin_.CouplingPoint(eval.poses, config, static_cast<int>(b));
  for (const AppliedForce& af : eval.forces) {
    if (af.body == kVessel) continue;
    f[af.body] += af.force;
    m[af.body] += (af.point - o[af.body]).cross(af.force) + af.moment;
  }
  const std::vector<int>& order = kin_.order();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int b = *it;
    const int p = model_.bodies[b].primary.parent;
    if (p != kVessel) {
      f[p] += f[b];
      m[p] += m[b] + (o[b] - o[p]).cross(f[b]);
    }
  }
  result.couplings.resize(nb);
  for (size_t b = 0; b < nb; ++b) result.couplings[b] = Wrench{-f[b], -m[b], o[b]};
  int row = 0;
  for (size_t b = 0; b < nb; ++b) {
    for (size_t e = 0; e < model_.bodies[b].extra.size(); ++e) {
      Wrench w;
      const Coupling& c = model_.bodies[b].extra[e];
      const Pose& X_b = eval.poses[b];
      w.point = X_b.Apply(c.child_vertex >= 0 ? model_.bodies[b].vertices[c.child_vertex].p_B
                                              : Vector3d::Zero());
      const Pose X_t = c.parent == kVessel ? Pose{} : eval.poses[c.parent];
      for (int d = 0; d < 6; ++d) {
        if (!c.dofs[d].Suppressed()) continue;
        const double lambda = state.lambda[row++];
        if (d < 3)
          w.force += lambda * X_t.R.col(d);
        else
          w.moment += lambda * (X_t.R * RotationZYX(c.rotation)).col(d - 3);
      }
      result.extra_couplings.push_back(w);
    }
  }
  result.bases.resize(model_.cranes.size());
  for (size_t k = 0; k < model_.cranes.size(); ++k) {
    Wrench& w = result.bases[k];
    w.point = model_.cranes[k].base;
    for (int b : model_.cranes[k].bodies) {
      if (model_.bodies[b].primary.parent != kVessel) continue;
      w.force += -f[b];
      w.moment += -(m[b] + (o[b] - w.point).cross(f[b]));
    }
  }
  result.actuator_value = config.actuator;
  result.constraint_forces.assign(state.lambda.data(), state.lambda.data() + state.lambda.size());
  result.actuator_load.assign(model_.actuators.size(), 0.0);
  for (size_t b = 0; b < nb; ++b) {
    const Coupling& c = model_.bodies[b].primary;
    const Matrix3d R_P = kin_.ParentAxes(eval.poses, static_cast<int>(b));
    const Vector3d& a = config.angles[b];
    for (int d = 0; d < 6; ++d) {
      if (c.dofs[d].kind != DofMode::Kind::kActuated) continue;
      Vector3d axis;
      if (d < 3)
        axis = R_P.col(d);
      else if (d == 5)
        axis = R_P * Vector3d::UnitZ();
      else if (d == 4)
        axis = R_P * Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()).toRotationMatrix() *
               Vector3d::UnitY();
      else
        axis = R_P *
               (Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()) *
                Eigen::AngleAxisd(a.y(), Vector3d::UnitY()))
                   .toRotationMatrix() *
               Vector3d::UnitX();
      const Wrench& w = result.couplings[b];
      result.actuator_load[c.dofs[d].actuator] = d < 3 ? w.force.dot(axis) : w.moment.dot(axis);
    }
  }
  for (size_t r = 0; r < model_.ropes.size(); ++r) {
    const Rope& rope = model_.ropes[r];
    if (!rope.path.empty() && rope.path.front().kind == RopePoint::Kind::kWinch) {
      result.actuator_load[rope.path.front().index] = result.ropes[r].line_tension;
    }
  }
  for (int i = 0; i < problem.row_count(); ++i) {
    const ConstraintRow& cr = problem.rows()[i];
    if (cr.kind == ConstraintRow::Kind::kCylinder)
      result.actuator_load[cr.actuator] = state.lambda[i];
  }
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const Actuator& act = model_.actuators[a];
    if (act.kind == Actuator::Kind::kTuggerWinch) {
      result.actuator_load[a] = result.ropes[act.rope].line_tension;
    }
  }
  return result;
}

}  // namespace liftplan
