#include "engine/physics/scene_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "engine/model/rope_path.h"
#include "engine/physics/private/rope_constraint.h"
#include "engine/physics/private/support_rows.h"

static_assert(
    std::is_same<btScalar, double>::value,
    "liftplan needs Bullet built with BT_USE_DOUBLE_PRECISION (pkg-config bullet-float64)");

namespace liftplan {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
Eigen::Matrix3d ToEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = m[i][j];
  }
  return R;
}
btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}

[[noreturn]] void Refuse(const std::string& what) {
  throw std::invalid_argument("SceneWorld: " + what);
}

// Natural cubic spline through (t, y): C2, zero second derivative at both ends; held constant
// outside the samples.
struct Spline {
  std::vector<double> t, y, m;  // m: second derivatives at the knots
  void Fit(const std::vector<double>& times, const std::vector<double>& values) {
    t = times;
    y = values;
    const size_t n = t.size();
    m.assign(n, 0.0);
    if (n < 3) return;
    // Tridiagonal system for m[1..n-2] (Thomas algorithm).
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
      const double r = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
      const double denom = b - a * c[i - 1];
      c[i] = cc / denom;
      d[i] = (r - a * d[i - 1]) / denom;
    }
    for (size_t i = n - 2; i >= 1; --i) {
      m[i] = d[i] - c[i] * m[i + 1];
      if (i == 1) break;
    }
  }
  void Eval(double x, double& value, double& rate, double& accel) const {
    const size_t n = t.size();
    rate = accel = 0.0;
    if (n == 0) {
      value = 0.0;
      return;
    }
    if (n == 1 || x <= t.front()) {
      value = y.front();
      return;
    }
    if (x >= t.back()) {
      value = y.back();
      return;
    }
    const size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
    const double h = t[i + 1] - t[i];
    const double A = (t[i + 1] - x) / h, B = (x - t[i]) / h;
    value = A * y[i] + B * y[i + 1] +
            ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * h * h / 6.0;
    rate = (y[i + 1] - y[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m[i] +
           (3.0 * B * B - 1.0) / 6.0 * h * m[i + 1];
    accel = A * m[i] + B * m[i + 1];
  }
};

// One constraint row on up to two multibodies whose Jacobian is a sum of point Jacobians:
// J v = sum_i dir_i . v(p_i). kRope: the implicit, tension-only spring of rope_constraint.h with
// J v = -dL/dt. kLength: a bilateral row driving J v = dL/dt to a desired rate (cylinders).
// Nothing in the world touches anything (every collider has mask 0; clearances are measured
// apart, physics/clearance.h): Bullet's broadphase and narrowphase would find no pair, so they
// are not run. The colliders stay for the island tags and the link frames.
class NoContactWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void performDiscreteCollisionDetection() override {}

 protected:
  // The predicted transforms serve continuous collision detection only.
  void predictUnconstraintMotion(btScalar) override {}
};

class PathRow : public btMultiBodyConstraint {
 public:
  enum class Kind { kRope, kLength };
  struct Point {
    int which = 0;  // 0: body A, 1: body B
    int link = -1;
    int body = -1;           // the scene body
    bool kinematic = false;  // on a driven crane part: in kinematic_rate, not in the Jacobian
    btVector3 p_W{0, 0, 0};
    btVector3 dir_W{0, 0, 0};
  };

  PathRow(btMultiBody* a, btMultiBody* b, const btCollisionObject* island_a,
          const btCollisionObject* island_b, Kind kind)
      : btMultiBodyConstraint(a, b, -1, -1, 1, kind == Kind::kRope, MAX_MULTIBODY_CONSTRAINT_TYPE),
        kind_(kind),
        island_a_(island_a),
        island_b_(island_b) {
    m_maxAppliedImpulse = BT_LARGE_FLOAT;
    allocateJacobiansMultiDof();
  }

  // Set before every step.
  std::vector<Point> points;
  bool active = true;
  double stiffness = 0;       // kRope: N/m
  double extension = 0;       // kRope: m, at the start of the step
  double damping_ratio = 0;   // kRope
  double desired_rate = 0;    // kLength: m/s
  double kinematic_rate = 0;  // J v of the points on driven crane parts, whose motion is given

  double Force(double h) { return getAppliedImpulse(0) / h; }

  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return island_a_ ? island_a_->getIslandTag() : -1; }
  int getIslandIdB() const override { return island_b_ ? island_b_->getIslandTag() : -1; }
  void debugDraw(btIDebugDraw*) override {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    // The impulse stays until the solver writes this step's back: Bullet starts the row from it
    // (articulated warm starting). No row this step: no force.
    if (!active || points.empty()) {
      internalSetAppliedImpulse(0, 0);
      return;
    }
    jac_a_.assign(static_cast<size_t>(6 + m_bodyA->getNumDofs()), 0.0);
    if (m_bodyB) jac_b_.assign(static_cast<size_t>(6 + m_bodyB->getNumDofs()), 0.0);
    // One Jacobian per link: sum_i d_i . v(p_i) = (sum_i d_i) . v(p_0) + w . sum_i (p_i - p_0) x
    // d_i over the points p_i on one link.
    done_.assign(points.size(), 0);
    for (size_t i = 0; i < points.size(); ++i) {
      if (done_[i] || points[i].kinematic) continue;
      const Point& p = points[i];
      btVector3 lin = p.dir_W, ang(0, 0, 0);
      for (size_t j = i + 1; j < points.size(); ++j) {
        const Point& q = points[j];
        if (done_[j] || q.kinematic || q.which != p.which || q.link != p.link) continue;
        lin += q.dir_W;
        ang += (q.p_W - p.p_W).cross(q.dir_W);
        done_[j] = 1;
      }
      btMultiBody* mb = p.which == 0 ? m_bodyA : m_bodyB;
      std::vector<btScalar>& jac = p.which == 0 ? jac_a_ : jac_b_;
      scratch_.assign(jac.size(), 0.0);
      mb->fillConstraintJacobianMultiDof(p.link, p.p_W, ang, lin, scratch_.data(), data.scratch_r,
                                         data.scratch_v, data.scratch_m);
      for (size_t k = 0; k < jac.size(); ++k) jac[k] += scratch_[k];
    }

    btMultiBodySolverConstraint& row = AddRow(rows, this, data);
    const btVector3 zero(0, 0, 0);
    const bool rope = kind_ == Kind::kRope;
    const double rel_vel =
        fillMultiBodyConstraint(row, data, jac_a_.data(), m_bodyB ? jac_b_.data() : nullptr, zero,
                                zero, zero, zero, 0, info, rope ? 0.0 : -m_maxAppliedImpulse,
                                m_maxAppliedImpulse, false, 1, false,
                                rope ? 0.0 : desired_rate - kinematic_rate) +
        kinematic_rate;
    if (row.m_jacDiagABInv <= 0) {  // nothing movable
      rows.pop_back();
      internalSetAppliedImpulse(0, 0);
      return;
    }
    if (rope) {
      MakeImplicitSpringRow(row, info.m_timeStep, stiffness, damping_ratio, extension, rel_vel,
                            m_maxAppliedImpulse);
    }
  }

 private:
  Kind kind_;
  const btCollisionObject* island_a_;
  const btCollisionObject* island_b_;
  std::vector<btScalar> jac_a_, jac_b_, scratch_;
  std::vector<char> done_;
};

}  // namespace

struct SceneWorld::Impl {
  // A multibody: a crane (fixed base at the vessel origin, one link per part), a floating body,
  // or the vessel itself (fixed base, no links), with a collider on every link.
  struct Multi {
    std::unique_ptr<btMultiBody> mb;
    std::unique_ptr<btMultiBodyLinkCollider> base_collider;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> link_colliders;
    bool floating = false;
    const btCollisionObject* IslandObject() const {
      if (!link_colliders.empty()) return link_colliders.front().get();
      return base_collider.get();
    }
  };
  // Where a scene body lives: its multibody and link (-1: base), and its link frame L (at the
  // COG, principal axes): X_BL = (R_BL, cog_B).
  struct BodyMap {
    int multi = -1;
    int link = -1;
    Eigen::Matrix3d R_BL = Eigen::Matrix3d::Identity();
    Eigen::Vector3d cog_B = Eigen::Vector3d::Zero();
    Eigen::Vector3d inertia_L = Eigen::Vector3d::Ones();
    double mass = 0;
    // A link's joint to its parent in the multibody tree: the parent body (kVessel for a crane
    // part on the vessel; -2 for a multibody's base) and the coupling it models (coupling
    // `joint_index` of `joint_body`: 0 primary, i + 1 extra i), whose parent is this body's
    // child when reversed.
    int joint_parent = -2;
    bool kinematic = false;  // a part of a driven crane: moved by its drives, not by Bullet
    int joint_body = -1;
    int joint_index = 0;
    bool joint_reversed = false;
  };

  struct ActuatorState {
    double value = 0;
    double target = 0;
    double rate = 0;  // the last step's rate of change
    double load = 0;
    std::unique_ptr<btMultiBodyJointMotor> motor;
    std::unique_ptr<PathRow> row;  // cylinders
    int rope = -1;                 // winches: the rope it pays out
    int drive_body = -1;           // joint drives and slewing gears of driven cranes: the part
    int drive_dof = -1;            // and the DOF they move
  };
  std::string failure;  // SceneWorld::Failure()

  struct RopeState {
    std::unique_ptr<PathRow> row;  // null for tuggers
    int multi_a = -1, multi_b = -1;
    RopePath path;
    bool active = true;
    double tension = 0;  // N, line, last step
    double tugger_tension = 0;
  };

  Impl(const SceneModel& m, double h) : model(m), kin(model), time_step(h) {}
  ~Impl() {
    for (SupportState& s : support_states) world.removeMultiBodyConstraint(s.rows.get());
    for (auto& r : ropes) {
      if (r.row) world.removeMultiBodyConstraint(r.row.get());
    }
    for (auto& a : actuators) {
      if (a.motor) world.removeMultiBodyConstraint(a.motor.get());
      if (a.row) world.removeMultiBodyConstraint(a.row.get());
    }
    for (auto& f : fixed_loops) world.removeMultiBodyConstraint(f.constraint.get());
    for (auto& p : pins) {
      for (auto& r : p.rows) world.removeMultiBodyConstraint(r.get());
    }
    for (auto& m : multis) {
      for (auto& c : m.link_colliders) world.removeCollisionObject(c.get());
      world.removeCollisionObject(m.base_collider.get());
      world.removeMultiBody(m.mb.get());
    }
  }

  SceneModel model;
  Kinematics kin;
  double time_step;
  int64_t step_count = 0;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  NoContactWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btSphereShape collider_shape{0.1};  // never collides (mask 0); carries the island tag

  std::vector<Multi> multis;
  int vessel_multi = -1;
  std::vector<BodyMap> bodies;
  // A fixed coupling that closes a loop or joins a body to a crane part or the vessel.
  struct FixedLoop {
    int child = -1, index = 0, parent = kVessel;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // the coupling's, parent axes
    std::unique_ptr<btMultiBodyFixedConstraint> constraint;
  };
  std::vector<FixedLoop> fixed_loops;
  // A pinned coupling between two bodies (or a body and the vessel): three rows.
  struct PinState {
    int child = -1, index = 0, parent = kVessel;
    Eigen::Vector3d on_parent_B = Eigen::Vector3d::Zero();  // the pin on each body, body frame
    Eigen::Vector3d on_child_B = Eigen::Vector3d::Zero();
    std::array<std::unique_ptr<PathRow>, 3> rows;
  };
  std::vector<PinState> pins;
  // Driven cranes (see scene_world.h): their parts' poses follow from the actuator values
  // through the kinematics; velocities are the step's displacement over h.
  std::vector<bool> kinematic_crane;
  std::vector<int> kinematic_parts;  // in coupling order
  Configuration kin_config;
  std::vector<Pose> kin_poses;  // at the end of the current step
  std::vector<Eigen::Vector3d> kin_v, kin_w;
  std::vector<std::vector<bool>> tree_edge;  // per body and coupling index: a tree joint
  std::vector<ActuatorState> actuators;
  std::vector<RopeState> ropes;
  std::vector<Pose> poses;  // current X_VB of every body

  // Vessel state at the start of the current step.
  Eigen::Vector3d gravity_V = Eigen::Vector3d(0, 0, -9.80665);
  Eigen::Vector3d omega_V = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_V = Eigen::Vector3d::Zero();
  std::array<Spline, 6> motion;
  double settling_rate = 0;

  // Base reactions (see scene_world.h): per crane, the loads on its parts from everything but
  // the vessel, accumulated over the current step (force, moment about the base point), and
  // the last step's result.
  // Every body, parents before children in their trees: each multibody's bodies in link order,
  // then the driven cranes' parts in coupling order.
  std::vector<int> joint_order;
  // Per body over the current step: the loads added to it (V axes, moment about the V origin).
  std::vector<Eigen::Vector3d> load_force, load_moment;
  // Per body over the last step: what its parent in its multibody tree exerted on it through
  // its joint (moment about the V origin; nothing for a base).
  std::vector<Wrench> joint_wrench;
  std::vector<Wrench> base_reactions;
  struct BodyState;
  std::vector<BodyState> state_before;  // at the start of the current step
  std::vector<BodyState> state_after;   // scratch
  mutable std::vector<btVector3> scratch_omega, scratch_vel;
  mutable std::vector<Eigen::Vector3d> scratch_v, scratch_w;

  double Time() const { return static_cast<double>(step_count) * time_step; }

  // This step's move of an actuator towards its target: at most `speed`; with an acceleration
  // limit a, the rate changes by at most a h per step and never exceeds the rate from which it
  // can still stop in the distance d left (a trapezoidal profile, d / v + v / a to within a
  // step). The last step lands on the target.
  double RampStep(ActuatorState& s, double speed, double accel) const {
    const double h = time_step;
    const double left = s.target - s.value;
    if (!(accel > 0)) {
      const double step = std::clamp(left, -speed * h, speed * h);
      s.rate = step / h;
      return step;
    }
    const double dir = left > 0 ? 1.0 : (left < 0 ? -1.0 : 0.0);
    // Slowing down by a h per step from rate r covers r^2 / (2 a) + r h / 2.
    const double stop =
        -0.5 * accel * h + std::sqrt(0.25 * accel * accel * h * h + 2.0 * accel * std::abs(left));
    const double wanted = dir * std::min(speed, stop);
    s.rate += std::clamp(wanted - s.rate, -accel * h, accel * h);
    const double step = s.rate * h;
    if (dir == 0.0 || (dir > 0 && step >= left) || (dir < 0 && step <= left)) {
      s.rate = 0.0;
      return left;
    }
    return step;
  }

  // ---- construction ----------------------------------------------------------------------

  BodyMap MapFor(const Body& b) const {
    BodyMap m;
    m.mass = b.mass;
    m.cog_B = b.cog_B;
    const Eigen::Matrix3d& I = b.inertia_B;
    if (I.isDiagonal(0.0)) {
      m.inertia_L = I.diagonal();
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
      m.inertia_L = eigen.eigenvalues();
      m.R_BL = eigen.eigenvectors();
      if (m.R_BL.determinant() < 0) m.R_BL.col(2) *= -1.0;
    }
    return m;
  }

  Eigen::Vector3d ParentVertex(const Coupling& k) const {
    if (k.parent_vertex < 0) return Eigen::Vector3d::Zero();
    return k.parent == kVessel ? model.vessel.vertices[k.parent_vertex].p_B
                               : model.bodies[k.parent].vertices[k.parent_vertex].p_B;
  }
  Eigen::Vector3d ChildVertex(int body, const Coupling& k) const {
    return k.child_vertex >= 0 ? model.bodies[body].vertices[k.child_vertex].p_B
                               : Eigen::Vector3d::Zero();
  }

  void AddCollider(Multi& m, int link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m.mb.get(), link);
    collider->setCollisionShape(&collider_shape);
    collider->setActivationState(DISABLE_DEACTIVATION);
    btTransform tr;
    if (link < 0) {
      tr = m.mb->getBaseWorldTransform();
    } else {
      tr.setOrigin(m.mb->localPosToWorld(link, btVector3(0, 0, 0)));
      tr.setBasis(m.mb->localFrameToWorld(link, btMatrix3x3::getIdentity()));
    }
    collider->setWorldTransform(tr);
    const bool is_static = link < 0 && !m.floating;
    world.addCollisionObject(
        collider.get(),
        is_static ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter,
        /*mask=*/0);
    if (link < 0) {
      m.mb->setBaseCollider(collider.get());
      m.base_collider = std::move(collider);
    } else {
      m.mb->getLink(link).m_collider = collider.get();
      m.link_colliders.push_back(std::move(collider));
    }
  }

  void Finish(Multi& m) {
    m.mb->setLinearDamping(0);  // Bullet's default is 0.04: damping is modelled on purpose
    m.mb->setAngularDamping(0);
    m.mb->finalizeMultiDof();
    world.addMultiBody(m.mb.get());
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> p;
    m.mb->forwardKinematics(q, p);
    AddCollider(m, -1);
    for (int i = 0; i < m.mb->getNumLinks(); ++i) AddCollider(m, i);
    m.mb->setBaseDynamicType(m.floating ? btCollisionObject::CF_DYNAMIC_OBJECT
                                        : btCollisionObject::CF_STATIC_OBJECT);
    m.mb->updateCollisionObjectWorldTransforms(q, p);
  }

  void BuildVessel() {
    Multi m;
    m.mb = std::make_unique<btMultiBody>(0, 1.0, btVector3(1, 1, 1), true, false);
    m.mb->setBasePos(btVector3(0, 0, 0));
    m.mb->setWorldToBaseRot(btQuaternion::getIdentity());
    multis.push_back(std::move(m));
    vessel_multi = static_cast<int>(multis.size()) - 1;
    Finish(multis.back());
  }

  void BuildCrane(int crane, const Configuration& config) {
    std::vector<int> parts;
    for (int b : kin.order()) {
      if (model.bodies[b].crane == crane && model.bodies[b].role == BodyRole::kCranePart) {
        parts.push_back(b);
      }
    }
    if (parts.empty()) return;
    if (kinematic_crane[static_cast<size_t>(crane)]) {
      for (int b : parts) {
        const Body& body = model.bodies[b];
        if (!body.extra.empty()) {
          Refuse("crane part '" + body.name +
                 "': extra couplings on crane parts (closed loops) are not supported yet");
        }
        BodyMap map = MapFor(body);
        map.kinematic = true;
        map.joint_parent = body.primary.parent;
        map.joint_body = b;
        bodies[b] = map;
        kinematic_parts.push_back(b);
      }
      return;
    }
    Multi m;
    m.mb = std::make_unique<btMultiBody>(static_cast<int>(parts.size()), 1.0, btVector3(1, 1, 1),
                                         true, false);
    m.mb->setBasePos(btVector3(0, 0, 0));
    m.mb->setWorldToBaseRot(btQuaternion::getIdentity());
    const int multi = static_cast<int>(multis.size());
    std::vector<std::pair<int, double>> joint_values;  // link, q
    for (size_t i = 0; i < parts.size(); ++i) {
      const int b = parts[i];
      const int link = static_cast<int>(i);
      const Body& body = model.bodies[b];
      const Coupling& k = body.primary;
      const std::string who = "crane part '" + body.name + "'";
      if (!body.extra.empty()) {
        Refuse(who + ": extra couplings on crane parts (closed loops) are not supported yet");
      }
      int parent_link = -1;
      if (k.parent != kVessel) {
        const Body& parent = model.bodies[k.parent];
        if (parent.role != BodyRole::kCranePart || parent.crane != crane) {
          Refuse(who + ": its parent '" + parent.name +
                 "' is not a part of the same crane; not supported yet");
        }
        parent_link = bodies[k.parent].link;
      }
      int dof = -1;
      for (int d = 0; d < 6; ++d) {
        if (k.dofs[d].kind == DofMode::Kind::kFixed) continue;
        if (dof >= 0) {
          Refuse(who + ": its coupling has more than one free or actuated DOF (" + kDofNames[dof] +
                 ", " + kDofNames[d] +
                 "); a crane part may have at most one until multi-DOF joints are supported");
        }
        dof = d;
      }
      BodyMap map = MapFor(body);
      map.multi = multi;
      map.link = link;
      map.joint_parent = k.parent;
      map.joint_body = b;
      bodies[b] = map;

      // Parent link frame: the base (vessel frame at the origin) or the parent's link frame.
      Eigen::Matrix3d R_BLp = Eigen::Matrix3d::Identity();
      Eigen::Vector3d cog_p = Eigen::Vector3d::Zero();
      if (k.parent != kVessel) {
        R_BLp = bodies[k.parent].R_BL;
        cog_p = bodies[k.parent].cog_B;
      }
      Eigen::Vector3d translation = config.translation[b];
      Eigen::Vector3d angles = config.angles[b];
      double q = 0;
      Eigen::Matrix3d R_PC0 = RotationZYX(angles);
      Eigen::Vector3d axis_C = Eigen::Vector3d::UnitZ();
      if (dof >= 0 && dof < 3) {
        q = translation[dof];
        translation[dof] = 0;
        axis_C = R_PC0.transpose() * Eigen::Vector3d::Unit(dof);
      } else if (dof >= 3) {
        q = angles[dof - 3];
        angles[dof - 3] = 0;
        const Eigen::Matrix3d Rx = Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()).matrix();
        const Eigen::Matrix3d Ry = Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()).matrix();
        // R_PC(q) = A Rot(e_d, q) B = (A B) Rot(B^T e_d, q).
        Eigen::Matrix3d B = Eigen::Matrix3d::Identity();
        if (dof == kRz) B = Ry * Rx;
        if (dof == kRy) B = Rx;
        R_PC0 = RotationZYX(angles);
        axis_C = B.transpose() * Eigen::Vector3d::Unit(dof - 3);
      }
      const Eigen::Vector3d pivot_P = ParentVertex(k) + translation;
      const Eigen::Vector3d e = R_BLp.transpose() * (pivot_P - cog_p);
      const Eigen::Matrix3d R_LpLc = R_BLp.transpose() * R_PC0 * map.R_BL;
      const btQuaternion rot_parent_to_this = ToBtQuat(R_LpLc.transpose());
      const Eigen::Vector3d d = map.R_BL.transpose() * (map.cog_B - ChildVertex(b, k));
      const Eigen::Vector3d axis_L = map.R_BL.transpose() * axis_C;
      if (dof < 0) {
        m.mb->setupFixed(link, map.mass, ToBt(map.inertia_L), parent_link, rot_parent_to_this,
                         ToBt(e), ToBt(d));
      } else if (dof >= 3) {
        m.mb->setupRevolute(link, map.mass, ToBt(map.inertia_L), parent_link, rot_parent_to_this,
                            ToBt(axis_L), ToBt(e), ToBt(d), true);
        joint_values.push_back({link, q});
      } else {
        m.mb->setupPrismatic(link, map.mass, ToBt(map.inertia_L), parent_link, rot_parent_to_this,
                             ToBt(axis_L), ToBt(e), ToBt(d), true);
        joint_values.push_back({link, q});
      }
    }
    multis.push_back(std::move(m));
    Multi& added = multis.back();
    for (const auto& [link, q] : joint_values) added.mb->setJointPos(link, q);
    Finish(added);
  }

  // A crane is driven when every DOF of its parts is fixed or moved by a joint drive or slewing
  // gear (none free, none held by a rope or cylinder) and nothing would be left between driven
  // parts and the vessel alone: a rope or cylinder needs a body Bullet moves, a fixed coupling
  // from a hook, load or rigging body a multibody to hold.
  bool IsDriven(int crane) const {
    const auto on_crane_or_vessel = [&](int b) {
      return b == kVessel ||
             (model.bodies[b].role == BodyRole::kCranePart && model.bodies[b].crane == crane);
    };
    bool any = false;
    for (const Body& body : model.bodies) {
      if (body.role != BodyRole::kCranePart || body.crane != crane) continue;
      any = true;
      if (!body.extra.empty()) return false;
      for (const DofMode& d : body.primary.dofs) {
        if (d.kind == DofMode::Kind::kFree) return false;
        if (d.kind != DofMode::Kind::kActuated) continue;
        const Actuator::Kind k = model.actuators[d.actuator].kind;
        if (k != Actuator::Kind::kJointDrive && k != Actuator::Kind::kSlewingGear) return false;
      }
    }
    if (!any) return false;
    for (const Rope& rope : model.ropes) {
      if (rope.kind == Rope::Kind::kTugger) continue;
      bool moved = false;
      for (const RopePoint& p : rope.path) moved = moved || !on_crane_or_vessel(PointBody(p));
      if (!moved) return false;
    }
    for (const Actuator& a : model.actuators) {
      if (a.kind == Actuator::Kind::kCylinder && on_crane_or_vessel(a.body) &&
          on_crane_or_vessel(a.to_body)) {
        return false;
      }
    }
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const Body& body = model.bodies[b];
      if (body.role == BodyRole::kCranePart) continue;
      for (size_t i = 0; i <= body.extra.size(); ++i) {
        const Coupling& k = CouplingOf(static_cast<int>(b), static_cast<int>(i));
        if (k.SuppressedCount() == 6 && k.parent != kVessel && on_crane_or_vessel(k.parent)) {
          return false;
        }
      }
    }
    return true;
  }

  // The poses of the driven cranes' parts at the end of the step (actuators at their ramped
  // values) and their velocities over it.
  void MoveDrivenCranes() {
    if (kinematic_parts.empty()) return;
    const double h = time_step;
    for (size_t a = 0; a < actuators.size(); ++a) kin_config.actuator[a] = actuators[a].value;
    kin.ApplyActuators(kin_config);
    kin.Poses(kin_config, kin_poses);
    for (int b : kinematic_parts) {
      const Eigen::Vector3d& cog = bodies[b].cog_B;
      kin_v[b] = (kin_poses[b].Apply(cog) - poses[b].Apply(cog)) / h;
      const Eigen::AngleAxisd turn(kin_poses[b].R * poses[b].R.transpose());
      kin_w[b] = turn.axis() * (turn.angle() / h);
    }
  }

  // The moment (force for a prismatic DOF) a driven crane's drive applies to its part: the
  // part's joint wrench about the coupling point, along the DOF's axis.
  double DriveLoad(const ActuatorState& s) const {
    const int b = s.drive_body;
    const Coupling& k = model.bodies[b].primary;
    const Eigen::Matrix3d R_P =
        k.parent == kVessel ? Eigen::Matrix3d::Identity() : poses[k.parent].R;
    const Eigen::Vector3d& angles = kin_config.angles[b];
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()).matrix();
    const Wrench& j = joint_wrench[b];
    const Eigen::Vector3d o = poses[b].Apply(ChildVertex(b, k));
    switch (s.drive_dof) {
      case kRz:
        return (j.moment - o.cross(j.force)).dot(R_P.col(2));
      case kRy:
        return (j.moment - o.cross(j.force)).dot(R_P * Rz.col(1));
      case kRx:
        return (j.moment - o.cross(j.force)).dot(R_P * Rz * Ry.col(0));
      default:
        return j.force.dot(R_P.col(s.drive_dof));
    }
  }

  // How a hook's, load's or rigging body's coupling is modelled: nothing (all DOF free), a pin
  // (translations suppressed, rotations free) or fixed (all six suppressed); anything else is
  // refused.
  enum class Joint { kFree, kPinned, kFixed };
  Joint ClassifyCoupling(int child, const Coupling& k) const {
    const std::string who = "body '" + model.bodies[child].name + "'";
    int suppressed = 0;
    for (int d = 0; d < 6; ++d) {
      if (k.dofs[d].kind == DofMode::Kind::kActuated) {
        Refuse(who + ": an actuated DOF (" + std::string(kDofNames[d]) +
               ") on a hook, load or rigging coupling is not supported");
      }
      suppressed += k.dofs[d].Suppressed() ? 1 : 0;
    }
    if (suppressed == 0) return Joint::kFree;
    const bool pinned = k.dofs[kX].Suppressed() && k.dofs[kY].Suppressed() &&
                        k.dofs[kZ].Suppressed() && !k.dofs[kRx].Suppressed() &&
                        !k.dofs[kRy].Suppressed() && !k.dofs[kRz].Suppressed();
    if (!pinned && suppressed != 6) {
      Refuse(who + ": coupling '" + k.name +
             "' suppresses a mix of DOF other than 'pinned' or 'fixed'; not supported yet");
    }
    return pinned ? Joint::kPinned : Joint::kFixed;
  }

  const Coupling& CouplingOf(int body, int index) const {
    return index == 0 ? model.bodies[body].primary
                      : model.bodies[body].extra[static_cast<size_t>(index - 1)];
  }

  // Hooks, loads and rigging joined by pins or fixed couplings form trees: each tree is one
  // floating multibody whose base is the tree's first body in coupling order, with a spherical
  // (pin) or fixed link per coupling. A coupling that would close a loop, or that joins a body
  // to the vessel or a crane part, is a constraint (BuildCoupling).
  void BuildFloatingTrees(const std::vector<Pose>& X) {
    struct Edge {
      int body, index, parent;
      bool fixed;
    };
    std::vector<Edge> edges;
    for (int b : kin.order()) {
      const Body& body = model.bodies[b];
      if (body.role == BodyRole::kCranePart) continue;
      for (int i = 0; i <= static_cast<int>(body.extra.size()); ++i) {
        const Coupling& k = CouplingOf(b, i);
        const Joint j = ClassifyCoupling(b, k);
        if (j == Joint::kFree || k.parent == kVessel) continue;
        if (model.bodies[k.parent].role == BodyRole::kCranePart) continue;
        edges.push_back({b, i, k.parent, j == Joint::kFixed});
      }
    }
    std::vector<bool> placed(model.bodies.size(), false), used(edges.size(), false);
    for (int root : kin.order()) {
      if (model.bodies[root].role == BodyRole::kCranePart || placed[root]) continue;
      placed[root] = true;
      std::vector<int> members = {root}, via = {-1}, up = {-1};
      for (size_t q = 0; q < members.size(); ++q) {
        const int u = members[q];
        for (size_t e = 0; e < edges.size(); ++e) {
          if (used[e]) continue;
          int v = -1;
          if (edges[e].body == u) v = edges[e].parent;
          if (edges[e].parent == u) v = edges[e].body;
          if (v < 0 || placed[v]) continue;
          placed[v] = used[e] = true;
          members.push_back(v);
          via.push_back(static_cast<int>(e));
          up.push_back(static_cast<int>(q));
        }
      }
      BodyMap base = MapFor(model.bodies[root]);
      Multi m;
      m.floating = true;
      m.mb = std::make_unique<btMultiBody>(static_cast<int>(members.size()) - 1, base.mass,
                                           ToBt(base.inertia_L), false, false);
      m.mb->setBasePos(ToBt(X[root].Apply(base.cog_B)));
      m.mb->setWorldToBaseRot(ToBtQuat(X[root].R * base.R_BL).inverse());
      const int multi = static_cast<int>(multis.size());
      base.multi = multi;
      base.link = -1;
      bodies[root] = base;
      std::vector<int> spherical;
      for (size_t i = 1; i < members.size(); ++i) {
        const int c = members[i];
        const int p = members[static_cast<size_t>(up[i])];
        const Edge& edge = edges[static_cast<size_t>(via[i])];
        const Coupling& k = CouplingOf(edge.body, edge.index);
        const bool reversed = edge.body != c;  // the tree child is the coupling's parent
        const Eigen::Vector3d on_parent = ParentVertex(k) + k.translation;
        const Eigen::Vector3d pivot_p = reversed ? ChildVertex(p, k) : on_parent;
        const Eigen::Vector3d pivot_c = reversed ? on_parent : ChildVertex(c, k);
        BodyMap map = MapFor(model.bodies[c]);
        map.multi = multi;
        map.link = static_cast<int>(i) - 1;
        map.joint_parent = p;
        map.joint_body = edge.body;
        map.joint_index = edge.index;
        map.joint_reversed = reversed;
        const BodyMap& pm = bodies[p];
        const Eigen::Matrix3d R_LpLc = (X[p].R * pm.R_BL).transpose() * (X[c].R * map.R_BL);
        const btQuaternion rot_parent_to_this = ToBtQuat(R_LpLc.transpose());
        const Eigen::Vector3d e = pm.R_BL.transpose() * (pivot_p - pm.cog_B);
        const Eigen::Vector3d d = map.R_BL.transpose() * (map.cog_B - pivot_c);
        if (edge.fixed) {
          m.mb->setupFixed(map.link, map.mass, ToBt(map.inertia_L), pm.link, rot_parent_to_this,
                           ToBt(e), ToBt(d));
        } else {
          m.mb->setupSpherical(map.link, map.mass, ToBt(map.inertia_L), pm.link, rot_parent_to_this,
                               ToBt(e), ToBt(d), true);
          spherical.push_back(map.link);
        }
        bodies[c] = map;
      }
      multis.push_back(std::move(m));
      Multi& added = multis.back();
      for (int link : spherical) {
        const btScalar identity[4] = {0, 0, 0, 1};
        added.mb->setJointPosMultiDof(link, identity);
      }
      Finish(added);
    }
    tree_edge.assign(model.bodies.size(), {});
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      tree_edge[b].assign(model.bodies[b].extra.size() + 1, false);
    }
    for (size_t e = 0; e < edges.size(); ++e) {
      if (used[e]) tree_edge[static_cast<size_t>(edges[e].body)][edges[e].index] = true;
    }
  }

  // Point of body b (body frame) in its link frame; the vessel's frame is the vessel base's.
  btVector3 LinkPoint(int b, const Eigen::Vector3d& p_B) const {
    if (b == kVessel) return ToBt(p_B);
    const BodyMap& m = bodies[b];
    return ToBt(Eigen::Vector3d(m.R_BL.transpose() * (p_B - m.cog_B)));
  }
  btMultiBody* MultiOf(int b) const {
    return multis[b == kVessel ? vessel_multi : bodies[b].multi].mb.get();
  }
  int LinkOf(int b) const { return b == kVessel ? -1 : bodies[b].link; }
  Eigen::Matrix3d R_BLOf(int b) const {
    return b == kVessel ? Eigen::Matrix3d::Identity() : bodies[b].R_BL;
  }

  // A pinned or fixed coupling that is not a tree joint: rows or a Bullet constraint.
  void BuildCoupling(int child, int index) {
    const Coupling& k = CouplingOf(child, index);
    const Joint joint = ClassifyCoupling(child, k);
    if (joint == Joint::kFree || tree_edge[child][index]) return;
    const bool pinned = joint == Joint::kPinned;
    const int parent = k.parent;
    const Eigen::Vector3d pivot_P = ParentVertex(k) + k.translation;
    const btVector3 pivot_a = parent == kVessel ? ToBt(pivot_P) : LinkPoint(parent, pivot_P);
    const btVector3 pivot_b = LinkPoint(child, ChildVertex(child, k));
    if (pinned) {
      // Three bilateral rows along the vessel axes (PathRow kLength), warm-started like the
      // ropes: J v = n . (v_child - v_parent) at the pin, driven to close the pin's gap.
      PinState pin;
      pin.child = child;
      pin.index = index;
      pin.parent = parent;
      pin.on_parent_B = pivot_P;
      pin.on_child_B = ChildVertex(child, k);
      const std::vector<int> movable = MovableMultis({parent, child});
      for (auto& row : pin.rows) row = MakeRow(movable, PathRow::Kind::kLength);
      pins.push_back(std::move(pin));
      return;
    }
    FixedLoop loop;
    loop.child = child;
    loop.index = index;
    loop.parent = parent;
    loop.rotation = RotationZYX(k.rotation);
    const Eigen::Matrix3d frame_a = R_BLOf(parent).transpose() * loop.rotation;
    const Eigen::Matrix3d frame_b = R_BLOf(child).transpose();
    loop.constraint = std::make_unique<btMultiBodyFixedConstraint>(
        MultiOf(parent), LinkOf(parent), MultiOf(child), LinkOf(child), pivot_a, pivot_b,
        ToBt(frame_a), ToBt(frame_b));
    loop.constraint->setMaxAppliedImpulse(BT_LARGE_FLOAT);
    loop.constraint->finalizeMultiDof();
    world.addMultiBodyConstraint(loop.constraint.get());
    fixed_loops.push_back(std::move(loop));
  }

  // The body a rope point sits on.
  int PointBody(const RopePoint& p) const {
    return p.kind == RopePoint::Kind::kWinch ? model.actuators[p.index].body : p.body;
  }

  // Multibodies (by index into multis) among bodies, vessel left out, in first-seen order.
  std::vector<int> MovableMultis(const std::vector<int>& on) const {
    std::vector<int> out;
    for (int b : on) {
      if (b == kVessel || bodies[b].kinematic) continue;
      const int m = bodies[b].multi;
      if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
    }
    return out;
  }

  std::unique_ptr<PathRow> MakeRow(const std::vector<int>& movable, PathRow::Kind kind) {
    btMultiBody* a = multis[movable[0]].mb.get();
    btMultiBody* b = movable.size() > 1 ? multis[movable[1]].mb.get() : nullptr;
    auto row = std::make_unique<PathRow>(
        a, b, multis[movable[0]].IslandObject(),
        movable.size() > 1 ? multis[movable[1]].IslandObject() : nullptr, kind);
    row->finalizeMultiDof();
    world.addMultiBodyConstraint(row.get());
    return row;
  }

  void BuildRope(int r) {
    const Rope& rope = model.ropes[r];
    RopeState& s = ropes[r];
    s.active = rope.initially_active;
    s.tugger_tension = rope.tension;
    if (rope.kind == Rope::Kind::kTugger) return;
    std::vector<int> on;
    for (const RopePoint& p : rope.path) on.push_back(PointBody(p));
    const std::vector<int> movable = MovableMultis(on);
    if (movable.size() > 2) {
      Refuse("rope '" + rope.name + "': touches " + std::to_string(movable.size()) +
             " movable multibodies; a rope may touch at most two (a crane and a hook) for now");
    }
    if (movable.empty()) {
      Refuse("rope '" + rope.name + "': both ends and every sheave are on the vessel");
    }
    if (!(rope.ea > 0)) Refuse("rope '" + rope.name + "': EA must be > 0");
    s.multi_a = movable[0];
    s.multi_b = movable.size() > 1 ? movable[1] : -1;
    s.row = MakeRow(movable, PathRow::Kind::kRope);
    s.row->damping_ratio = rope.damping;
  }

  void BuildActuator(int a, const Configuration& config) {
    const Actuator& act = model.actuators[a];
    ActuatorState& s = actuators[a];
    s.value = config.actuator[a];
    switch (act.kind) {
      case Actuator::Kind::kWinch:
        for (size_t r = 0; r < model.ropes.size(); ++r) {
          const Rope& rope = model.ropes[r];
          if (rope.path.empty()) continue;
          const auto is_this = [&](const RopePoint& p) {
            return p.kind == RopePoint::Kind::kWinch && p.index == a;
          };
          if (is_this(rope.path.front()) || is_this(rope.path.back())) {
            s.rope = static_cast<int>(r);
            break;
          }
        }
        if (s.value <= 0 && s.rope >= 0) {
          s.value = ComputeRopePath(model, kin, model.ropes[s.rope], poses, {}).length;
        }
        break;
      case Actuator::Kind::kCylinder: {
        const std::vector<int> movable = MovableMultis({act.body, act.to_body});
        if (movable.empty()) Refuse("cylinder '" + act.name + "': both ends on the vessel");
        if (s.value <= 0) {
          s.value = (kin.VertexPosition(poses, act.to_body, act.to_vertex) -
                     kin.VertexPosition(poses, act.body, act.vertex))
                        .norm();
        }
        s.row = MakeRow(movable, PathRow::Kind::kLength);
        break;
      }
      case Actuator::Kind::kSlewingGear:
      case Actuator::Kind::kJointDrive: {
        int body = -1;
        for (size_t b = 0; b < model.bodies.size() && body < 0; ++b) {
          for (const DofMode& d : model.bodies[b].primary.dofs) {
            if (d.kind == DofMode::Kind::kActuated && d.actuator == a) body = static_cast<int>(b);
          }
        }
        if (body < 0) break;  // drives nothing
        if (model.bodies[body].role != BodyRole::kCranePart) {
          Refuse("actuator '" + act.name + "': drives body '" + model.bodies[body].name +
                 "', which is not a crane part");
        }
        if (bodies[body].kinematic) {
          s.drive_body = body;
          for (int d = 0; d < 6; ++d) {
            const DofMode& mode = model.bodies[body].primary.dofs[d];
            if (mode.kind == DofMode::Kind::kActuated && mode.actuator == a) s.drive_dof = d;
          }
          break;
        }
        btMultiBody* mb = multis[bodies[body].multi].mb.get();
        s.motor =
            std::make_unique<btMultiBodyJointMotor>(mb, bodies[body].link, 0.0, BT_LARGE_FLOAT);
        s.motor->setMaxAppliedImpulse(BT_LARGE_FLOAT);
        s.motor->setPositionTarget(s.value, 1.0);
        s.motor->setVelocityTarget(0.0, 1.0);
        s.motor->finalizeMultiDof();
        world.addMultiBodyConstraint(s.motor.get());
        break;
      }
      case Actuator::Kind::kTuggerWinch:  // its value is its tugger's tension (SetActuatorTarget)
        break;
    }
    s.target = s.value;
  }

  // ---- state -----------------------------------------------------------------------------

  // The world frame of a body's link (at its COG): its collider's, which Bullet sets at the end
  // of every step (and Finish at construction); no walk down the tree.
  const btTransform& LinkTransform(int b) const {
    const BodyMap& m = bodies[b];
    const Multi& multi = multis[m.multi];
    return m.link < 0 ? multi.base_collider->getWorldTransform()
                      : multi.link_colliders[static_cast<size_t>(m.link)]->getWorldTransform();
  }
  void LinkFrame(int b, Eigen::Matrix3d& R_VL, Eigen::Vector3d& p_VL) const {
    if (bodies[b].kinematic) {
      R_VL = poses[b].R * bodies[b].R_BL;
      p_VL = poses[b].Apply(bodies[b].cog_B);
      return;
    }
    const btTransform& tr = LinkTransform(b);
    R_VL = ToEigen(tr.getBasis());
    p_VL = ToEigen(tr.getOrigin());
  }

  Eigen::Vector3d CogOf(int b) const {
    return bodies[b].kinematic ? poses[b].Apply(bodies[b].cog_B)
                               : ToEigen(LinkTransform(b).getOrigin());
  }

  void UpdatePoses() {
    poses.resize(model.bodies.size());
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      if (bodies[b].kinematic) {
        poses[b] = kin_poses[b];
        continue;
      }
      Eigen::Matrix3d R_VL;
      Eigen::Vector3d p_VL;
      LinkFrame(static_cast<int>(b), R_VL, p_VL);
      Pose& X = poses[b];
      X.R = R_VL * bodies[b].R_BL.transpose();
      X.p = p_VL - X.R * bodies[b].cog_B;
    }
  }

  void UpdatePaths() {
    UpdatePoses();
    for (size_t r = 0; r < model.ropes.size(); ++r) {
      RopeState& s = ropes[r];
      s.path = ComputeRopePath(model, kin, model.ropes[r], poses, s.path.touched);
    }
  }

  // Velocity (COG) and angular velocity of every body, V axes.
  void Velocities(std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3d>& w) const {
    v.assign(model.bodies.size(), Eigen::Vector3d::Zero());
    w.assign(model.bodies.size(), Eigen::Vector3d::Zero());
    std::vector<btVector3>& omega = scratch_omega;
    std::vector<btVector3>& vel = scratch_vel;
    for (size_t i = 0; i < multis.size(); ++i) {
      const btMultiBody& mb = *multis[i].mb;
      omega.assign(static_cast<size_t>(mb.getNumLinks() + 1), btVector3(0, 0, 0));
      vel.assign(omega.size(), btVector3(0, 0, 0));
      if (mb.getNumLinks() > 0) mb.compTreeLinkVelocities(omega.data(), vel.data());
      for (size_t b = 0; b < model.bodies.size(); ++b) {
        if (bodies[b].multi != static_cast<int>(i)) continue;
        const int link = bodies[b].link;
        if (link < 0) {
          v[b] = ToEigen(mb.getBaseVel());
          w[b] = ToEigen(mb.getBaseOmega());
        } else {
          const btMatrix3x3& R = LinkTransform(static_cast<int>(b)).getBasis();
          v[b] = ToEigen(R * vel[static_cast<size_t>(link + 1)]);
          w[b] = ToEigen(R * omega[static_cast<size_t>(link + 1)]);
        }
      }
    }
    for (int b : kinematic_parts) {
      v[static_cast<size_t>(b)] = kin_v[static_cast<size_t>(b)];
      w[static_cast<size_t>(b)] = kin_w[static_cast<size_t>(b)];
    }
  }

  void AddForce(int b, const Eigen::Vector3d& p_V, const Eigen::Vector3d& f_V) {
    if (b == kVessel) return;
    load_force[b] += f_V;
    load_moment[b] += p_V.cross(f_V);
    if (bodies[b].kinematic) return;
    const BodyMap& m = bodies[b];
    btMultiBody& mb = *multis[m.multi].mb;
    if (m.link < 0) {
      if (!multis[m.multi].floating) return;
      mb.addBaseForce(ToBt(f_V));
      mb.addBaseTorque(ToBt((p_V - ToEigen(mb.getBasePos())).cross(f_V)));
    } else {
      const Eigen::Vector3d com = ToEigen(LinkTransform(b).getOrigin());
      mb.addLinkForce(m.link, ToBt(f_V));
      mb.addLinkTorque(m.link, ToBt((p_V - com).cross(f_V)));
    }
  }
  void AddTorque(int b, const Eigen::Vector3d& t_V) {
    load_moment[b] += t_V;
    if (bodies[b].kinematic) return;
    const BodyMap& m = bodies[b];
    btMultiBody& mb = *multis[m.multi].mb;
    if (m.link < 0) {
      if (multis[m.multi].floating) mb.addBaseTorque(ToBt(t_V));
    } else {
      mb.addLinkTorque(m.link, ToBt(t_V));
    }
  }

  Eigen::Matrix3d InertiaV(int b) const {
    Eigen::Matrix3d R_VL;
    Eigen::Vector3d p_VL;
    LinkFrame(b, R_VL, p_VL);
    return R_VL * bodies[b].inertia_L.asDiagonal() * R_VL.transpose();
  }

  void UpdateVessel(double t) {
    const Eigen::Vector3d g_M = GravityInVessel(model);
    if (!model.vessel.has_motion) {
      gravity_V = g_M;
      omega_V.setZero();
      alpha_V.setZero();
      return;
    }
    double q[6], qd[6], qdd[6];
    for (int i = 0; i < 6; ++i) motion[static_cast<size_t>(i)].Eval(t, q[i], qd[i], qdd[i]);
    const Eigen::Matrix3d R_MV = RotationZYX(Eigen::Vector3d(q[3], q[4], q[5]));
    const Eigen::Vector3d a_O(qdd[0], qdd[1], qdd[2]);
    gravity_V = R_MV.transpose() * (g_M - a_O);
    const Eigen::Matrix3d RxT =
        Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()).matrix().transpose();
    const Eigen::Matrix3d RyT =
        Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()).matrix().transpose();
    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d ey_V = RxT * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d ez_V = RxT * RyT * Eigen::Vector3d::UnitZ();
    omega_V = qd[3] * ex + qd[4] * ey_V + qd[5] * ez_V;
    alpha_V =
        qdd[3] * ex + qdd[4] * ey_V - qd[4] * qd[3] * ex.cross(ey_V) + qdd[5] * ez_V -
        qd[5] * qd[3] * ex.cross(ez_V) -
        qd[5] * qd[4] * (RxT * Eigen::Vector3d::UnitY().cross(RyT * Eigen::Vector3d::UnitZ()));
  }

  // "" while the state is finite; else what first is not: a body's pose or velocity, a rope's
  // tension or an actuator's value or load (a diverged step: nothing after it is physics).
  std::string NonFiniteState() const {
    for (size_t b = 0; b < poses.size(); ++b) {
      if (!poses[b].p.allFinite() || !poses[b].R.allFinite()) {
        return "body '" + model.bodies[b].name + "': pose";
      }
    }
    // Velocities: each multibody's base twist and joint rates, as Bullet holds them.
    for (size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].multi < 0) continue;
      const btMultiBody& mb = *multis[static_cast<size_t>(bodies[b].multi)].mb;
      const btScalar* qd = mb.getVelocityVector();
      for (int i = 0; i < 6 + mb.getNumDofs(); ++i) {
        if (!std::isfinite(qd[i])) return "body '" + model.bodies[b].name + "': velocity";
      }
    }
    for (size_t r = 0; r < ropes.size(); ++r) {
      if (!std::isfinite(ropes[r].tension)) return "rope '" + model.ropes[r].name + "': tension";
    }
    for (size_t a = 0; a < actuators.size(); ++a) {
      if (!std::isfinite(actuators[a].value) || !std::isfinite(actuators[a].load)) {
        return "actuator '" + model.actuators[a].name + "': value or load";
      }
    }
    return "";
  }

  void Step() {
    const double h = time_step;
    UpdateVessel(Time());
    world.setGravity(ToBt(gravity_V));
    for (Multi& m : multis) m.mb->clearForcesAndTorques();
    load_force.assign(model.bodies.size(), Eigen::Vector3d::Zero());
    load_moment.assign(model.bodies.size(), Eigen::Vector3d::Zero());

    // Actuators: ramp towards the target within the speed limit, to the value at t_n+1.
    for (size_t a = 0; a < actuators.size(); ++a) {
      ActuatorState& s = actuators[a];
      const double speed = model.actuators[a].speed.At(s.load);
      s.value += RampStep(s, speed, model.actuators[a].acceleration);
      if (s.motor) s.motor->setPositionTarget(s.value, 1.0);
    }
    MoveDrivenCranes();
    for (size_t a = 0; a < actuators.size(); ++a) {
      ActuatorState& s = actuators[a];
      if (s.row) {
        const Actuator& act = model.actuators[a];
        const Eigen::Vector3d p_a = kin.VertexPosition(poses, act.body, act.vertex);
        const Eigen::Vector3d p_b = kin.VertexPosition(poses, act.to_body, act.to_vertex);
        const Eigen::Vector3d d = p_b - p_a;
        const double length = d.norm();
        s.row->points.clear();
        s.row->kinematic_rate = 0;
        if (length > 1e-9) {
          const Eigen::Vector3d u = d / length;
          AddRowPoint(*s.row, act.body, p_a, -u);
          AddRowPoint(*s.row, act.to_body, p_b, u);
        }
        s.row->desired_rate = (s.value - length) / h;
      }
    }

    // Pins: each row closes its share of the gap at the rate Bullet's own joints use (erp).
    const double erp = world.getSolverInfo().m_erp;
    for (PinState& pin : pins) {
      const Eigen::Vector3d p_c = poses[pin.child].Apply(pin.on_child_B);
      const Eigen::Vector3d p_p =
          pin.parent == kVessel ? pin.on_parent_B : poses[pin.parent].Apply(pin.on_parent_B);
      for (int i = 0; i < 3; ++i) {
        PathRow& row = *pin.rows[static_cast<size_t>(i)];
        const Eigen::Vector3d n = Eigen::Vector3d::Unit(i);
        row.points.clear();
        row.kinematic_rate = 0;
        AddRowPoint(row, pin.child, p_c, n);
        AddRowPoint(row, pin.parent, p_p, -n);
        row.desired_rate = -erp * n.dot(p_c - p_p) / h;
      }
    }

    UpdateSupports();
    // Ropes: rows over the current paths, weights, tuggers.
    for (size_t r = 0; r < ropes.size(); ++r) {
      RopeState& s = ropes[r];
      const Rope& rope = model.ropes[r];
      if (!s.active) {
        if (s.row) s.row->active = false;
        continue;
      }
      for (const RopeSpan& span : s.path.spans) {
        const Eigen::Vector3d w = 0.5 * rope.weight * span.multiplicity * span.Length() * gravity_V;
        if (rope.weight > 0) {
          AddForce(span.body_a, span.p_a, w);
          AddForce(span.body_b, span.p_b, w);
        }
      }
      if (rope.weight > 0 && s.path.wrap_length > 0) {
        std::vector<int> sheaves;
        for (size_t i = 1; i + 1 < rope.path.size(); ++i) {
          if (s.path.touched[i]) sheaves.push_back(static_cast<int>(i));
        }
        for (int i : sheaves) {
          const RopePoint& p = rope.path[static_cast<size_t>(i)];
          const Sheave& sh = model.bodies[p.body].sheaves[p.index];
          AddForce(p.body, poses[p.body].Apply(sh.p_B),
                   rope.weight * s.path.wrap_length / sheaves.size() * gravity_V);
        }
      }
      if (rope.kind == Rope::Kind::kTugger) {
        s.tension = s.tugger_tension;
        for (const RopeSpan& span : s.path.spans) {
          const Eigen::Vector3d d = span.p_b - span.p_a;
          if (d.norm() < 1e-9) continue;
          const Eigen::Vector3d f = s.tugger_tension * span.multiplicity * d.normalized();
          AddForce(span.body_a, span.p_a, f);
          AddForce(span.body_b, span.p_b, -f);
        }
        continue;
      }
      PathRow& row = *s.row;
      row.active = true;
      row.points.clear();
      row.kinematic_rate = 0;
      for (const RopeSpan& span : s.path.spans) {
        const Eigen::Vector3d d = span.p_b - span.p_a;
        const double length = d.norm();
        if (length < 1e-9) continue;
        const Eigen::Vector3d u = span.multiplicity * d / length;
        // J v = -dL/dt: +u at the span's start, -u at its end.
        AddRowPoint(row, span.body_a, span.p_a, u);
        AddRowPoint(row, span.body_b, span.p_b, -u);
      }
      const double l0 = RopeRestLength(static_cast<int>(r));
      row.stiffness = rope.ea / l0;
      row.extension = s.path.length - l0;
    }

    // Inertial loads of the vessel's rotation, and settling damping.
    const bool rotating = omega_V.squaredNorm() > 0 || alpha_V.squaredNorm() > 0;
    if (rotating || settling_rate > 0) {
      std::vector<Eigen::Vector3d> v, w;
      Velocities(v, w);
      for (size_t b = 0; b < model.bodies.size(); ++b) {
        const int bi = static_cast<int>(b);
        const bool floating = !bodies[b].kinematic && multis[bodies[b].multi].floating;
        if (!bodies[b].kinematic && bodies[b].link < 0 && !floating) continue;
        const double m = bodies[b].mass;
        const Eigen::Vector3d r = poses[b].Apply(bodies[b].cog_B);
        const Eigen::Matrix3d I = InertiaV(bi);
        if (rotating) {
          const Eigen::Vector3d& om = omega_V;
          const Eigen::Vector3d f =
              -m * (alpha_V.cross(r) + om.cross(om.cross(r)) + 2.0 * om.cross(v[b]));
          const Eigen::Vector3d tau = -I * alpha_V - I * om.cross(w[b]) - om.cross(I * om) -
                                      om.cross(I * w[b]) - w[b].cross(I * om);
          AddForce(bi, r, f);
          AddTorque(bi, tau);
        }
        if (settling_rate > 0 && floating) {
          AddForce(bi, r, -m * settling_rate * v[b]);
          AddTorque(bi, -settling_rate * (I * w[b]));
        }
      }
    }

    world.stepSimulation(h, /*maxSubSteps=*/0, h);
    ReadSupports();
    ++step_count;

    for (size_t r = 0; r < ropes.size(); ++r) {
      RopeState& s = ropes[r];
      if (s.row) s.tension = s.active ? s.row->Force(h) : 0.0;
      if (!s.active) s.tension = 0;
    }
    for (size_t a = 0; a < actuators.size(); ++a) {
      ActuatorState& s = actuators[a];
      if (s.motor) s.load = s.motor->getAppliedImpulse(0) / h;
      if (s.row) s.load = s.row->Force(h);
      if (s.rope >= 0) s.load = ropes[static_cast<size_t>(s.rope)].tension;
    }
    UpdatePaths();
    UpdateJointWrenches();
    for (ActuatorState& s : actuators) {
      if (s.drive_body >= 0) s.load = DriveLoad(s);
    }
  }

  // Every body's COG r, velocity v, angular velocity w and inertia I about the COG, V axes.
  struct BodyState {
    Eigen::Vector3d r, v, w;
    Eigen::Matrix3d I;
  };
  void BodyStates(std::vector<BodyState>& out) const {
    std::vector<Eigen::Vector3d>& v = scratch_v;
    std::vector<Eigen::Vector3d>& w = scratch_w;
    Velocities(v, w);
    out.resize(model.bodies.size());
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      BodyState& s = out[b];
      s.r = CogOf(static_cast<int>(b));
      s.v = v[b];
      s.w = w[b];
      s.I = InertiaV(static_cast<int>(b));
    }
  }

  // Newton-Euler over the step just taken (see "Joint and base reactions" in scene_world.h):
  // what each body's parent in its multibody tree exerts on it through its joint is the rate
  // of the momentum of the body and everything below it, less every other load on them. Loads:
  // the forces added to the body this step (rope weights, tuggers, inertial loads, damping),
  // the rows' forces at their points, the fixed loop constraints, and gravity.
  void UpdateJointWrenches() {
    const double h = time_step;
    std::vector<Eigen::Vector3d> f = load_force, m = load_moment;
    const auto add_row = [&](PathRow& row) {
      const double force = row.Force(h);
      if (force == 0.0) return;
      for (const PathRow::Point& p : row.points) {
        const Eigen::Vector3d fp = force * ToEigen(p.dir_W);
        f[static_cast<size_t>(p.body)] += fp;
        m[static_cast<size_t>(p.body)] += ToEigen(p.p_W).cross(fp);
      }
    };
    for (RopeState& s : ropes) {
      if (s.row && s.active) add_row(*s.row);
    }
    for (ActuatorState& s : actuators) {
      if (s.row) add_row(*s.row);
    }
    for (PinState& pin : pins) {
      for (auto& row : pin.rows) add_row(*row);
    }
    for (const FixedLoop& loop : fixed_loops) {
      const Wrench w = FixedLoopWrench(loop);  // on the child, about the V origin
      f[static_cast<size_t>(loop.child)] += w.force;
      m[static_cast<size_t>(loop.child)] += w.moment;
      if (loop.parent != kVessel) {
        f[static_cast<size_t>(loop.parent)] -= w.force;
        m[static_cast<size_t>(loop.parent)] -= w.moment;
      }
    }
    for (const SupportState& sup : support_states) {
      const std::vector<btVector3> p = SupportVertices(sup.body);
      const std::vector<btVector3>& force = sup.rows->forces();
      for (size_t i = 0; i < p.size() && i < force.size(); ++i) {
        f[static_cast<size_t>(sup.body)] += ToEigen(force[i]);
        m[static_cast<size_t>(sup.body)] += ToEigen(p[i]).cross(ToEigen(force[i]));
      }
    }
    std::vector<BodyState>& after = state_after;
    BodyStates(after);
    const size_t n = model.bodies.size();
    joint_wrench.assign(n, Wrench{});
    for (size_t b = 0; b < n; ++b) {
      const BodyState& a = state_before[b];
      const double mass = bodies[b].mass;
      const Eigen::Vector3d dp = mass * (after[b].v - a.v) / h;
      const Eigen::Vector3d dl = a.I * (after[b].w - a.w) / h + after[b].w.cross(a.I * after[b].w);
      const Eigen::Vector3d weight = mass * gravity_V;
      joint_wrench[b].force += dp - weight - f[b];
      joint_wrench[b].moment += a.r.cross(dp) + dl - a.r.cross(weight) - m[b];
    }
    // Children before parents.
    for (size_t i = joint_order.size(); i-- > 0;) {
      const int b = joint_order[i];
      const int p = bodies[b].joint_parent;
      if (p < 0) continue;  // the vessel or a multibody's base
      joint_wrench[p].force += joint_wrench[b].force;
      joint_wrench[p].moment += joint_wrench[b].moment;
    }
    for (size_t c = 0; c < base_reactions.size(); ++c) {
      base_reactions[c] = Wrench{};
      base_reactions[c].point = model.cranes[c].base;
    }
    for (size_t b = 0; b < n; ++b) {
      if (model.bodies[b].role != BodyRole::kCranePart || bodies[b].joint_parent != kVessel) {
        continue;
      }
      Wrench& w = base_reactions[static_cast<size_t>(model.bodies[b].crane)];
      w.force += joint_wrench[b].force;
      w.moment += joint_wrench[b].moment - w.point.cross(joint_wrench[b].force);
    }
    state_before.swap(state_after);  // the start of the next step
  }

  // What a fixed loop constraint exerted on its child over the last step, moment about the V
  // origin. Bullet's rows (btMultiBodyFixedConstraint): three along the vessel axes at the
  // pivots, +e_i on the parent and -e_i on the child per unit impulse, and three about the
  // parent's coupling axes, +n_i on the parent and -n_i on the child.
  Wrench FixedLoopWrench(const FixedLoop& loop) const {
    const double h = time_step;
    const Coupling& k = CouplingOf(loop.child, loop.index);
    const Eigen::Vector3d p = poses[loop.child].Apply(ChildVertex(loop.child, k));
    const Eigen::Matrix3d R_V =
        (loop.parent == kVessel ? Eigen::Matrix3d::Identity() : poses[loop.parent].R) *
        loop.rotation;
    Wrench w;
    for (int i = 0; i < 3; ++i) {
      w.force -= loop.constraint->getAppliedImpulse(i) / h * Eigen::Vector3d::Unit(i);
      w.moment -= loop.constraint->getAppliedImpulse(3 + i) / h * R_V.col(i);
    }
    w.moment += p.cross(w.force);
    return w;
  }

  // What coupling `index` of `body` (0 primary, i + 1 extra i) exerted on the body over the last
  // step: from its parent, at the coupling point, V axes.
  Wrench CouplingWrench(int body, int index) const {
    const Coupling& k = CouplingOf(body, index);
    Wrench w;  // moment about the V origin until the end
    bool found = false;
    for (size_t c = 0; c < bodies.size() && !found; ++c) {
      const BodyMap& m = bodies[c];
      if (m.joint_parent == -2 || m.joint_body != body || m.joint_index != index) continue;
      if (joint_wrench.empty()) break;
      const Wrench& j = joint_wrench[c];
      w.force = m.joint_reversed ? Eigen::Vector3d(-j.force) : j.force;
      w.moment = m.joint_reversed ? Eigen::Vector3d(-j.moment) : j.moment;
      found = true;
    }
    for (const PinState& pin : pins) {
      if (found || pin.child != body || pin.index != index) continue;
      for (int i = 0; i < 3; ++i) {
        PathRow& row = *pin.rows[static_cast<size_t>(i)];
        w.force += row.getAppliedImpulse(0) / time_step * Eigen::Vector3d::Unit(i);
      }
      if (!pin.rows[0]->points.empty())
        w.moment = ToEigen(pin.rows[0]->points[0].p_W).cross(w.force);
      found = true;
    }
    for (const FixedLoop& loop : fixed_loops) {
      if (found || loop.child != body || loop.index != index) continue;
      w = FixedLoopWrench(loop);
      found = true;
    }
    w.point = poses[body].Apply(ChildVertex(body, k));
    w.moment -= w.point.cross(w.force);
    return w;
  }

  void AddRowPoint(PathRow& row, int body, const Eigen::Vector3d& p_V,
                   const Eigen::Vector3d& dir_V) {
    if (body == kVessel) return;
    PathRow::Point p;
    p.body = body;
    p.p_W = ToBt(p_V);
    p.dir_W = ToBt(dir_V);
    if (bodies[body].kinematic) {
      const Eigen::Vector3d u = kin_v[body] + kin_w[body].cross(p_V - CogOf(body));
      row.kinematic_rate += dir_V.dot(u);
      p.kinematic = true;
      row.points.push_back(p);
      return;
    }
    btMultiBody* mb = multis[bodies[body].multi].mb.get();
    p.which = mb == row.getMultiBodyA() ? 0 : 1;
    p.link = bodies[body].link;
    p.body = body;
    p.p_W = ToBt(p_V);
    p.dir_W = ToBt(dir_V);
    row.points.push_back(p);
  }

  double RopeRestLength(int r) const {
    const Rope& rope = model.ropes[r];
    double payout = 0;
    for (const RopePoint* p : {&rope.path.front(), &rope.path.back()}) {
      if (p->kind == RopePoint::Kind::kWinch) payout = actuators[p->index].value;
    }
    return UnstretchedLength(rope, payout);
  }

  // ---- supports (scene_world.h, "Supports"; the rows in support_rows.h) -------------------

  struct SupportState {
    int body = -1;
    std::unique_ptr<SupportRows> rows;
  };
  std::vector<SupportState> support_states;
  std::vector<int> support_of_body;  // per body: index into support_states, or -1

  // The support vertices of a body where they are now (poses), V frame.
  std::vector<btVector3> SupportVertices(int b) const {
    std::vector<btVector3> out;
    for (int v : model.bodies[b].supports.vertices) {
      out.push_back(ToBt(poses[b].Apply(model.bodies[b].vertices[v].p_B)));
    }
    return out;
  }

  // One SupportRows per body with supports, on its plane at `height`; vertices that stand on it
  // now are anchored where they stand.
  void BuildSupports() {
    support_of_body.assign(model.bodies.size(), -1);
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const Body::Supports& sup = model.bodies[b].supports;
      if (sup.vertices.empty()) continue;
      const int bi = static_cast<int>(b);
      if (bodies[b].kinematic || !multis[bodies[b].multi].floating) {
        Refuse("body '" + model.bodies[b].name + "' has supports but is a crane part");
      }
      if (!(std::isfinite(sup.stiffness) && sup.stiffness > 0)) {
        Refuse("load '" + model.bodies[b].name + "': support stiffness must be > 0 N/m");
      }
      SupportState s;
      s.body = bi;
      s.rows = std::make_unique<SupportRows>(MultiOf(bi), LinkOf(bi),
                                             multis[bodies[b].multi].IslandObject(),
                                             static_cast<int>(sup.vertices.size()), sup.stiffness);
      s.rows->SetPlane(true, sup.height);
      s.rows->finalizeMultiDof();
      s.rows->Start(SupportVertices(bi));
      world.addMultiBodyConstraint(s.rows.get());
      support_of_body[b] = static_cast<int>(support_states.size());
      support_states.push_back(std::move(s));
    }
  }

  // Before a step: the vertices where they are, anchors from the last step's forces.
  void UpdateSupports() {
    for (SupportState& s : support_states) s.rows->Prepare(SupportVertices(s.body));
  }

  // After a step: the rows' forces.
  void ReadSupports() {
    for (SupportState& s : support_states) s.rows->Finish(time_step);
  }

  SupportRows* SupportsOf(int body) const {
    const int i = support_of_body[static_cast<size_t>(body)];
    return i < 0 ? nullptr : support_states[static_cast<size_t>(i)].rows.get();
  }
  SupportRows& SupportsOrRefuse(int body) const {
    if (body < 0 || static_cast<size_t>(body) >= model.bodies.size()) Refuse("unknown body");
    SupportRows* rows = SupportsOf(body);
    if (!rows) Refuse("body '" + model.bodies[body].name + "' has no supports");
    return *rows;
  }
};

SceneWorld::SceneWorld(const SceneModel& model, const Configuration& initial,
                       double time_step_sec) {
  if (!(std::isfinite(time_step_sec) && time_step_sec > 0)) {
    Refuse("time step must be > 0 s");
  }
  impl_ = std::make_unique<Impl>(model, time_step_sec);
  Impl& w = *impl_;
  const SceneModel& m = w.model;
  const size_t n = m.bodies.size();
  if (initial.translation.size() != n || initial.angles.size() != n || initial.ball.size() != n ||
      initial.actuator.size() != m.actuators.size()) {
    Refuse("the configuration does not match the model");
  }
  Configuration config = initial;
  w.kin.ApplyActuators(config);
  std::vector<Pose> X;
  w.kin.Poses(config, X);
  w.poses = X;

  if (m.vessel.has_motion) {
    const MotionSeries& s = m.vessel.motion;
    for (size_t i = 0; i < 6; ++i) {
      std::vector<double> values(s.time.size());
      for (size_t k = 0; k < s.time.size(); ++k) values[k] = s.q[k][i];
      w.motion[i].Fit(s.time, values);
    }
  }
  w.UpdateVessel(0.0);
  w.world.setGravity(ToBt(w.gravity_V));
  // PGS: up to 30 sweeps, stopping once no row's velocity changes by more than 1e-4 m/s in a
  // sweep (Bullet's test is on the largest squared change, in (m/s)^2; on an implicit rope row
  // the "velocity" is the rate of extension, so 1e-4 m/s is a tension change of 1e-4 k h).
  // Every row starts from its impulse of the last step (articulated warm starting, factor 1):
  // a lift changes little from one millisecond to the next, so a few sweeps suffice.
  // Deterministic: the test and the start are on the state only.
  w.world.getSolverInfo().m_numIterations = 30;
  w.world.getSolverInfo().m_leastSquaresResidualThreshold = 1e-8;
  w.world.getSolverInfo().m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  w.world.getSolverInfo().m_articulatedWarmstartingFactor = 1.0;

  w.bodies.resize(n);
  w.ropes.resize(m.ropes.size());
  w.actuators.resize(m.actuators.size());
  w.BuildVessel();
  w.kinematic_crane.assign(m.cranes.size(), false);
  for (size_t c = 0; c < m.cranes.size(); ++c)
    w.kinematic_crane[c] = w.IsDriven(static_cast<int>(c));
  w.kin_config = config;
  w.kin_poses = X;
  w.kin_v.assign(n, Eigen::Vector3d::Zero());
  w.kin_w.assign(n, Eigen::Vector3d::Zero());
  for (size_t c = 0; c < m.cranes.size(); ++c) w.BuildCrane(static_cast<int>(c), config);
  for (int b : w.kin.order()) {
    if (m.bodies[b].role == BodyRole::kCranePart && m.bodies[b].crane < 0) {
      Refuse("crane part '" + m.bodies[b].name + "' has no crane");
    }
  }
  w.BuildFloatingTrees(X);
  for (size_t b = 0; b < n; ++b) {
    if (w.bodies[b].multi >= 0) w.joint_order.push_back(static_cast<int>(b));
  }
  std::sort(w.joint_order.begin(), w.joint_order.end(), [&](int a, int b) {
    return std::make_pair(w.bodies[a].multi, w.bodies[a].link) <
           std::make_pair(w.bodies[b].multi, w.bodies[b].link);
  });
  w.joint_order.insert(w.joint_order.end(), w.kinematic_parts.begin(), w.kinematic_parts.end());

  w.load_force.assign(n, Eigen::Vector3d::Zero());
  w.load_moment.assign(n, Eigen::Vector3d::Zero());
  w.base_reactions.assign(m.cranes.size(), Wrench{});
  for (size_t c = 0; c < m.cranes.size(); ++c) w.base_reactions[c].point = m.cranes[c].base;
  for (size_t b = 0; b < n; ++b) {
    if (m.bodies[b].role == BodyRole::kCranePart) continue;
    for (size_t i = 0; i <= m.bodies[b].extra.size(); ++i) {
      w.BuildCoupling(static_cast<int>(b), static_cast<int>(i));
    }
  }
  w.UpdatePoses();
  for (size_t a = 0; a < m.actuators.size(); ++a) w.BuildActuator(static_cast<int>(a), config);
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    const Rope& rope = m.ropes[r];
    if (rope.weight < 0) Refuse("rope '" + rope.name + "': negative weight");
    w.BuildRope(static_cast<int>(r));
  }
  w.UpdatePaths();
  w.BuildSupports();
  w.BodyStates(w.state_before);
}

SceneWorld::~SceneWorld() = default;

void SceneWorld::Step() {
  if (!impl_->failure.empty()) return;
  impl_->Step();
  const std::string what = impl_->NonFiniteState();
  if (!what.empty()) {
    impl_->failure =
        "the state became non-finite at t = " + std::to_string(impl_->Time()) + " s (" + what + ")";
  }
}
const std::string& SceneWorld::Failure() const { return impl_->failure; }
double SceneWorld::time_sec() const { return impl_->Time(); }
double SceneWorld::time_step_sec() const { return impl_->time_step; }
int64_t SceneWorld::step_count() const { return impl_->step_count; }
const SceneModel& SceneWorld::model() const { return impl_->model; }

namespace {
void CheckIndex(int i, size_t n, const char* what) {
  if (i < 0 || static_cast<size_t>(i) >= n) Refuse(std::string("unknown ") + what);
}
}  // namespace

void SceneWorld::SetActuatorTarget(int actuator, double value) {
  CheckIndex(actuator, impl_->actuators.size(), "actuator");
  if (!std::isfinite(value)) Refuse("actuator target must be finite");
  const Actuator& a = impl_->model.actuators[actuator];
  // A tugger winch holds the tension it is set to, at once.
  if (a.kind == Actuator::Kind::kTuggerWinch) return SetTuggerTension(a.rope, value);
  if (a.min != 0.0 || a.max != 0.0) value = std::clamp(value, a.min, a.max);
  impl_->actuators[actuator].target = value;
}

double SceneWorld::ActuatorValue(int actuator) const {
  CheckIndex(actuator, impl_->actuators.size(), "actuator");
  const Actuator& a = impl_->model.actuators[actuator];
  if (a.kind == Actuator::Kind::kTuggerWinch) return impl_->ropes[a.rope].tugger_tension;
  return impl_->actuators[actuator].value;
}

double SceneWorld::ActuatorTarget(int actuator) const {
  CheckIndex(actuator, impl_->actuators.size(), "actuator");
  const Actuator& a = impl_->model.actuators[actuator];
  if (a.kind == Actuator::Kind::kTuggerWinch) return impl_->ropes[a.rope].tugger_tension;
  return impl_->actuators[actuator].target;
}

Wrench SceneWorld::CouplingReaction(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  return impl_->CouplingWrench(body, 0);
}

Wrench SceneWorld::ExtraCouplingReaction(int index) const {
  int i = index;
  for (size_t b = 0; b < impl_->model.bodies.size(); ++b) {
    const int extra = static_cast<int>(impl_->model.bodies[b].extra.size());
    if (i >= 0 && i < extra) return impl_->CouplingWrench(static_cast<int>(b), i + 1);
    i -= extra;
  }
  Refuse("unknown extra coupling");
}

Wrench SceneWorld::BaseReaction(int crane) const {
  CheckIndex(crane, impl_->base_reactions.size(), "crane");
  return impl_->base_reactions[crane];
}

double SceneWorld::ActuatorLoad(int actuator) const {
  CheckIndex(actuator, impl_->actuators.size(), "actuator");
  const Actuator& a = impl_->model.actuators[actuator];
  if (a.kind == Actuator::Kind::kTuggerWinch) return RopeLineTension(a.rope);
  return impl_->actuators[actuator].load;
}

Pose SceneWorld::BodyPose(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  return impl_->poses[body];
}

Eigen::Vector3d SceneWorld::BodyVelocity(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  std::vector<Eigen::Vector3d> v, w;
  impl_->Velocities(v, w);
  return v[body];
}

Eigen::Vector3d SceneWorld::BodyAngularVelocity(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  std::vector<Eigen::Vector3d> v, w;
  impl_->Velocities(v, w);
  return w[body];
}

void SceneWorld::SetBodyVelocity(int body, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  CheckIndex(body, impl_->poses.size(), "body");
  const Impl::BodyMap& m = impl_->bodies[body];
  if (m.kinematic || !impl_->multis[m.multi].floating) {
    Refuse("body '" + impl_->model.bodies[body].name + "' is a crane part: set its actuators");
  }
  if (!v.allFinite() || !w.allFinite()) Refuse("velocities must be finite");
  // The body's whole tree moves with it as one rigid body: the base's COG at v + w x (r_base -
  // r_body), every joint at rest relative to its parent.
  btMultiBody& mb = *impl_->multis[m.multi].mb;
  const Eigen::Vector3d r_body = ToEigen(impl_->LinkTransform(body).getOrigin());
  const Eigen::Vector3d r_base = ToEigen(mb.getBasePos());
  mb.setBaseVel(ToBt(Eigen::Vector3d(v + w.cross(r_base - r_body))));
  mb.setBaseOmega(ToBt(w));
  for (int i = 0; i < mb.getNumDofs(); ++i) mb.getJointVelMultiDof(0)[i] = 0;
  impl_->BodyStates(impl_->state_before);
}

double SceneWorld::RopeLineTension(int rope) const {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  return impl_->ropes[rope].tension;
}

bool SceneWorld::RopeSlack(int rope) const { return RopeLineTension(rope) == 0.0; }

double SceneWorld::RopeLength(int rope) const {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  return impl_->ropes[rope].path.length;
}

double SceneWorld::RopeUnstretchedLength(int rope) const {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  return impl_->RopeRestLength(rope);
}

std::vector<bool> SceneWorld::RopeTouched(int rope) const {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  return impl_->ropes[rope].path.touched;
}

void SceneWorld::SetRopeActive(int rope, bool active) {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  impl_->ropes[rope].active = active;
}

void SceneWorld::SetTuggerTension(int rope, double tension_newton) {
  CheckIndex(rope, impl_->ropes.size(), "rope");
  if (impl_->model.ropes[rope].kind != Rope::Kind::kTugger) Refuse("not a tugger");
  if (!(std::isfinite(tension_newton) && tension_newton >= 0)) Refuse("tension must be >= 0 N");
  impl_->ropes[rope].tugger_tension = tension_newton;
}

int SceneWorld::SolverSweeps() const { return impl_->solver.m_analyticsData.m_numIterationsUsed; }

void SceneWorld::SetSettlingDamping(double rate_per_sec) {
  if (!(std::isfinite(rate_per_sec) && rate_per_sec >= 0)) Refuse("damping must be >= 0 1/s");
  impl_->settling_rate = rate_per_sec;
}

double SceneWorld::MechanicalEnergy() const {
  const Impl& w = *impl_;
  std::vector<Eigen::Vector3d> v, om;
  w.Velocities(v, om);
  double energy = 0;
  for (size_t b = 0; b < w.model.bodies.size(); ++b) {
    const double m = w.bodies[b].mass;
    const Eigen::Matrix3d I = w.InertiaV(static_cast<int>(b));
    const Eigen::Vector3d r = w.poses[b].Apply(w.bodies[b].cog_B);
    energy += 0.5 * m * v[b].squaredNorm() + 0.5 * om[b].dot(I * om[b]) - m * w.gravity_V.dot(r);
  }
  for (size_t r = 0; r < w.ropes.size(); ++r) {
    const Impl::RopeState& s = w.ropes[r];
    if (!s.row || !s.active) continue;
    const double l0 = w.RopeRestLength(static_cast<int>(r));
    const double e = s.path.length - l0;
    if (e > 0) energy += 0.5 * w.model.ropes[r].ea / l0 * e * e;
  }
  return energy;
}

// ---- supports ------------------------------------------------------------------------------

void SceneWorld::SetSupportHeight(int body, double height_m) {
  SupportRows& rows = impl_->SupportsOrRefuse(body);
  if (!std::isfinite(height_m)) Refuse("support height must be finite");
  rows.SetPlane(true, height_m);
}

void SceneWorld::RemoveSupportPlane(int body) { impl_->SupportsOrRefuse(body).SetPlane(false, 0); }

double SceneWorld::SupportHeight(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  const SupportRows* rows = impl_->SupportsOf(body);
  return rows && rows->plane_present() ? rows->plane_height() : std::nan("");
}

double SceneWorld::SupportReaction(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  const SupportRows* rows = impl_->SupportsOf(body);
  return rows ? rows->Reaction() : 0.0;
}

bool SceneWorld::SupportLanded(int body) const { return SupportReaction(body) > 0.0; }

std::vector<Eigen::Vector3d> SceneWorld::SupportForces(int body) const {
  CheckIndex(body, impl_->poses.size(), "body");
  std::vector<Eigen::Vector3d> out;
  if (const SupportRows* rows = impl_->SupportsOf(body)) {
    for (const btVector3& f : rows->forces()) out.push_back(ToEigen(f));
  }
  return out;
}

}  // namespace liftplan
