// Joint, coupling and crane base reactions of the step just taken, by Newton-Euler.
#include <Eigen/Geometry>
#include <string>

#include "engine/physics/private/scene_world_impl.h"

namespace liftplan {

double SceneWorld::Impl::DriveLoad(const ActuatorState& s) const {
  const int b = s.drive_body;
  const Coupling& k = model.bodies[b].primary;
  const Eigen::Matrix3d R_P = k.parent == kVessel ? Eigen::Matrix3d::Identity() : poses[k.parent].R;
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

void SceneWorld::Impl::BodyStates(std::vector<BodyState>& out) const {
  std::vector<Eigen::Vector3d>& v = scratch_v;
  std::vector<Eigen::Vector3d>& w = scratch_w;
  Velocities(v, w);
  out.resize(model.bodies.size());
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    BodyState& s = out[b];
    Eigen::Matrix3d R_VL;
    LinkFrame(static_cast<int>(b), R_VL, s.r);  // s.r: the COG (CogOf)
    s.v = v[b];
    s.w = w[b];
    const Eigen::Matrix3d I = R_VL * bodies[b].inertia_L.asDiagonal() * R_VL.transpose();
    s.I = I;  // InertiaV's
  }
}

void SceneWorld::Impl::UpdateJointWrenches() {
  BodyStates(state_after);
  wrenches_pending = true;
}

void SceneWorld::Impl::EnsureJointWrenches() {
  if (wrenches_pending) {
    wrenches_pending = false;
    SumJointWrenches();
  }
  if (drive_loads_pending) {
    drive_loads_pending = false;
    for (ActuatorState& s : actuators) {
      if (s.drive_body >= 0) s.load = DriveLoad(s);
    }
  }
}

void SceneWorld::Impl::SumJointWrenches() {
  const double h = time_step;
  // Every load on each body: the step's added loads (load_force, load_moment, not read again
  // before the next step clears them), then the rows' and constraints' forces.
  std::vector<Eigen::Vector3d>& f = load_force;
  std::vector<Eigen::Vector3d>& m = load_moment;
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
    std::vector<btVector3>& p = scratch_vertices;
    SupportVertices(sup.body, p);
    const std::vector<btVector3>& force = sup.rows->forces();
    for (size_t i = 0; i < p.size() && i < force.size(); ++i) {
      f[static_cast<size_t>(sup.body)] += ToEigen(force[i]);
      m[static_cast<size_t>(sup.body)] += ToEigen(p[i]).cross(ToEigen(force[i]));
    }
  }
  const std::vector<BodyState>& after = state_after;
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
}

Wrench SceneWorld::Impl::FixedLoopWrench(const FixedLoop& loop) const {
  const double h = time_step;
  const Coupling& k = CouplingOf(loop.child, loop.index);
  const Eigen::Vector3d p = poses[loop.child].Apply(ChildVertex(loop.child, k));
  const Eigen::Matrix3d R_V =
      (loop.parent == kVessel ? Eigen::Matrix3d::Identity() : poses[loop.parent].R) * loop.rotation;
  Wrench w;
  for (int i = 0; i < 3; ++i) {
    w.force -= loop.constraint->getAppliedImpulse(i) / h * Eigen::Vector3d::Unit(i);
    w.moment -= loop.constraint->getAppliedImpulse(3 + i) / h * R_V.col(i);
  }
  w.moment += p.cross(w.force);
  return w;
}

Wrench SceneWorld::Impl::CouplingWrench(int body, int index) const {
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
    if (!pin.rows[0]->points.empty()) w.moment = ToEigen(pin.rows[0]->points[0].p_W).cross(w.force);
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

}  // namespace liftplan
