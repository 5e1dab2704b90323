// Building the Bullet world of a scene: multibodies, joints, rows, motors, supports.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/physics/private/scene_world_impl.h"

namespace liftplan {

SceneWorld::Impl::BodyMap SceneWorld::Impl::MapFor(const Body& b) const {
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

Eigen::Vector3d SceneWorld::Impl::ParentVertex(const Coupling& k) const {
  if (k.parent_vertex < 0) return Eigen::Vector3d::Zero();
  return k.parent == kVessel ? model.vessel.vertices[k.parent_vertex].p_B
                             : model.bodies[k.parent].vertices[k.parent_vertex].p_B;
}

Eigen::Vector3d SceneWorld::Impl::ChildVertex(int body, const Coupling& k) const {
  return k.child_vertex >= 0 ? model.bodies[body].vertices[k.child_vertex].p_B
                             : Eigen::Vector3d::Zero();
}

void SceneWorld::Impl::AddCollider(Multi& m, int link) {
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

void SceneWorld::Impl::Finish(Multi& m) {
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

void SceneWorld::Impl::BuildVessel() {
  Multi m;
  m.mb = std::make_unique<btMultiBody>(0, 1.0, btVector3(1, 1, 1), true, false);
  m.mb->setBasePos(btVector3(0, 0, 0));
  m.mb->setWorldToBaseRot(btQuaternion::getIdentity());
  multis.push_back(std::move(m));
  vessel_multi = static_cast<int>(multis.size()) - 1;
  // Into the world only when a closed loop to the vessel needs it as the constraint's other body
  // (AddVesselToWorld): a fixed base without links has no motion, but Bullet would still run its
  // articulated-body pass, integration and islands every step.
}

void SceneWorld::Impl::AddVesselToWorld() {
  if (vessel_in_world) return;
  vessel_in_world = true;
  Finish(multis[static_cast<size_t>(vessel_multi)]);
}

void SceneWorld::Impl::BuildCrane(int crane, const Configuration& config) {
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

SceneWorld::Impl::Joint SceneWorld::Impl::ClassifyCoupling(int child, const Coupling& k) const {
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

const Coupling& SceneWorld::Impl::CouplingOf(int body, int index) const {
  return index == 0 ? model.bodies[body].primary
                    : model.bodies[body].extra[static_cast<size_t>(index - 1)];
}

void SceneWorld::Impl::BuildFloatingTrees(const std::vector<Pose>& X) {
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

btVector3 SceneWorld::Impl::LinkPoint(int b, const Eigen::Vector3d& p_B) const {
  if (b == kVessel) return ToBt(p_B);
  const BodyMap& m = bodies[b];
  return ToBt(Eigen::Vector3d(m.R_BL.transpose() * (p_B - m.cog_B)));
}

btMultiBody* SceneWorld::Impl::MultiOf(int b) const {
  return multis[b == kVessel ? vessel_multi : bodies[b].multi].mb.get();
}

Eigen::Matrix3d SceneWorld::Impl::R_BLOf(int b) const {
  return b == kVessel ? Eigen::Matrix3d::Identity() : bodies[b].R_BL;
}

void SceneWorld::Impl::BuildCoupling(int child, int index) {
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
  if (parent == kVessel) AddVesselToWorld();
  loop.constraint = std::make_unique<btMultiBodyFixedConstraint>(
      MultiOf(parent), LinkOf(parent), MultiOf(child), LinkOf(child), pivot_a, pivot_b,
      ToBt(frame_a), ToBt(frame_b));
  loop.constraint->setMaxAppliedImpulse(BT_LARGE_FLOAT);
  loop.constraint->finalizeMultiDof();
  world.addMultiBodyConstraint(loop.constraint.get());
  fixed_loops.push_back(std::move(loop));
}

int SceneWorld::Impl::PointBody(const RopePoint& p) const {
  return p.kind == RopePoint::Kind::kWinch ? model.actuators[p.index].body : p.body;
}

std::vector<int> SceneWorld::Impl::MovableMultis(const std::vector<int>& on) const {
  std::vector<int> out;
  for (int b : on) {
    if (b == kVessel || bodies[b].kinematic) continue;
    const int m = bodies[b].multi;
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

std::unique_ptr<PathRow> SceneWorld::Impl::MakeRow(const std::vector<int>& movable,
                                                   PathRow::Kind kind) {
  btMultiBody* a = multis[movable[0]].mb.get();
  btMultiBody* b = movable.size() > 1 ? multis[movable[1]].mb.get() : nullptr;
  auto row = std::make_unique<PathRow>(
      a, b, multis[movable[0]].IslandObject(),
      movable.size() > 1 ? multis[movable[1]].IslandObject() : nullptr, kind);
  row->finalizeMultiDof();
  world.addMultiBodyConstraint(row.get());
  return row;
}

void SceneWorld::Impl::BuildRope(int r) {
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

void SceneWorld::Impl::BuildActuator(int a, const Configuration& config) {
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
      s.motor = std::make_unique<btMultiBodyJointMotor>(mb, bodies[body].link, 0.0, BT_LARGE_FLOAT);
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

void SceneWorld::Impl::BuildSupports() {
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
    s.rows = std::make_unique<SupportRows>(
        MultiOf(bi), LinkOf(bi), multis[bodies[b].multi].IslandObject(),
        static_cast<int>(sup.vertices.size()), sup.stiffness, support_friction);
    s.rows->SetPlane(true, sup.height);
    s.rows->finalizeMultiDof();
    SupportVertices(bi, scratch_vertices);
    s.rows->Start(scratch_vertices);
    world.addMultiBodyConstraint(s.rows.get());
    support_of_body[b] = static_cast<int>(support_states.size());
    support_states.push_back(std::move(s));
  }
}

}  // namespace liftplan
