// Why a statics solve found no equilibrium, in physical terms.
#include "engine/statics/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/base/numbers.h"

namespace liftplan::statics_detail {
namespace {

using Eigen::Vector3d;

std::string Direction(const Vector3d& u) {
  static const char* const kNames[3][2] = {{"+x (to the bow)", "-x (aft)"},
                                           {"+y (to port)", "-y (to starboard)"},
                                           {"+z (up)", "-z (down)"}};
  int i = 0;
  u.cwiseAbs().maxCoeff(&i);
  return kNames[i][u[i] < 0.0 ? 1 : 0];
}

bool RopeTouches(const SceneModel& model, const Rope& rope, int body) {
  for (const RopePoint& p : rope.path) {
    const int b = p.kind == RopePoint::Kind::kWinch ? model.actuators[p.index].body : p.body;
    if (b == body) return true;
  }
  return false;
}

// How far each body's balance is from being met, in tolerances.
std::vector<double> Scores(const Problem& problem, const Eigen::VectorXd& F,
                           const StaticsResult& r) {
  std::vector<double> score(problem.model().bodies.size(), 0.0);
  for (int j = 0; j < problem.coordinate_count(); ++j) {
    const Unknown& u = problem.unknowns()[j];
    const double tol = problem.IsRotation(j) ? r.moment_tolerance : r.force_tolerance;
    score[u.body] = std::max(score[u.body], std::abs(F[j]) / tol);
  }
  return score;
}

}  // namespace

std::string Problem::Infeasible(const Configuration& config) const {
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

std::string Problem::TuggerHint(const Configuration& config) const {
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

void Diagnose(const Problem& problem, const Kinematics& kin, const StaticsSettings& settings,
              const State& start, const State& state, const Evaluation& eval,
              const std::string& reason, StaticsResult& result) {
  const SceneModel& model = problem.model();
  const size_t nb = model.bodies.size();
  (void)state;
  const std::vector<double> score = Scores(problem, eval.residual, result);
  int worst = -1;
  for (size_t b = 0; b < nb; ++b) {
    if (score[b] > 1.0 && (worst < 0 || score[b] > score[worst])) worst = static_cast<int>(b);
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "; last residual: force %.3g N, moment %.3g N*m (tolerances %.3g N, %.3g N*m)",
                result.force_residual, result.moment_residual, result.force_tolerance,
                result.moment_tolerance);
  const std::string residual = text;
  if (worst < 0) {
    result.failure = reason + residual;
    return;
  }
  for (size_t b = 0; b < nb; ++b) {
    if (score[b] > 0.01 * score[worst] && score[b] > 1.0)
      result.unsettled.push_back(model.bodies[b].name);
  }
  // The force the body (with what hangs from it) is left with, and what it stands or hangs on.
  Vector3d net = Vector3d::Zero();
  for (const AppliedForce& f : eval.forces) {
    if (f.body != kVessel && kin.IsAncestor(worst, f.body)) net += f.force;
  }
  // The loads on the body itself but its supports'.
  const auto applied_at = [&](const Evaluation& e) {
    Vector3d sum = Vector3d::Zero();
    for (const AppliedForce& f : e.forces) {
      if (f.body == worst && f.source != AppliedForce::Source::kSupport) sum += f.force;
    }
    return sum;
  };
  const Vector3d applied = applied_at(eval);
  bool slides = false, stands = false;
  int sliding = 0;
  for (Contact c : eval.contact[worst]) {
    stands = stands || c != Contact::kOpen;
    slides = slides || c == Contact::kSlip;
    sliding += c == Contact::kSlip ? 1 : 0;
  }
  bool held = false;
  for (size_t r = 0; r < model.ropes.size(); ++r) {
    const Rope& rope = model.ropes[r];
    if (!eval.ropes[r].active || !RopeTouches(model, rope, worst)) continue;
    if (eval.ropes[r].slack) {
      result.slack_ropes.push_back(rope.name);
    } else if (rope.kind != Rope::Kind::kTugger) {
      held = true;
    }
  }
  const Body& body = model.bodies[worst];
  result.runaway_body = worst;
  result.runaway_direction = net.norm() > 0.0 ? Vector3d(net.normalized()) : Vector3d::Zero();
  std::string what;
  const double weight = body.mass * problem.gravity().norm();
  const auto sideways = [&](const Vector3d& f) {
    return std::hypot(f.x(), f.y()) / std::max(weight, 1e-300);
  };
  const double side = sideways(applied);
  // A body that slides is judged past its friction only if it is so both at its last iterate and
  // where the plan put it (the warm start), and the message gives the load at the warm start:
  // the last iterate has slid by however far the solver let it, and its tuggers and slings pull
  // at other angles there.
  Vector3d applied_start = applied;
  if (slides) {
    Evaluation at_start;
    problem.Evaluate(start, at_start);
    applied_start = applied_at(at_start);
  }
  const double side_start = sideways(applied_start);
  if (slides && side > settings.support_friction && side_start > settings.support_friction) {
    Vector3d side_dir(applied_start.x(), applied_start.y(), 0.0);
    std::snprintf(text, sizeof text,
                  "%s slides off its supports toward %s: friction %.2f cannot hold the %.3g g "
                  "sideways load",
                  body.name.c_str(), Direction(side_dir).c_str(), settings.support_friction,
                  side_start);
    if (side_dir.norm() > 0.0) result.runaway_direction = side_dir.normalized();
    // More sideways load than friction holds on the body's own weight: no equilibrium to find
    // in smaller parts.
    result.infeasible = true;
    what = text;
  } else if (slides) {
    // Some support points slide (those that carry little as the body lands or lifts off one
    // edge first), but friction on the whole weight would hold the sideways load: the solver
    // found no settled contact pattern, which is not a load that friction cannot hold.
    std::snprintf(text, sizeof text,
                  "%s is left with %.3g kN toward %s on its supports: %d of %zu support points "
                  "slide as it lands or lifts off, although friction %.2f holds its %.3g g "
                  "sideways load",
                  body.name.c_str(), net.norm() / 1000.0, Direction(net).c_str(), sliding,
                  eval.contact[worst].size(), settings.support_friction, side);
    what = text;
  } else if (!stands && !held) {
    std::snprintf(text, sizeof text, "%s falls toward %s: nothing holds it", body.name.c_str(),
                  Direction(net).c_str());
    what = text;
  } else if (net.norm() > result.force_tolerance) {
    std::snprintf(text, sizeof text, "%s is left with %.3g kN toward %s", body.name.c_str(),
                  net.norm() / 1000.0, Direction(net).c_str());
    what = text;
  } else {
    what = body.name + " does not settle in rotation";
  }
  if (!result.slack_ropes.empty()) {
    what += "; slack:";
    for (const std::string& r : result.slack_ropes) what += " " + r;
  }
  result.failure = what + residual + " (" + reason + ")";
}

}  // namespace liftplan::statics_detail
