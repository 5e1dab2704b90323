#include "engine/model/kinematics.h"

#include <functional>

namespace liftplan {

bool IsBall(const Coupling& c) {
  return !c.dofs[kRx].Suppressed() && !c.dofs[kRy].Suppressed() && !c.dofs[kRz].Suppressed();
}

Eigen::Matrix3d RotationZYX(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector4d QuaternionWxyz(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
  if (v[0] < 0.0) v = -v;
  return v;
}

Eigen::Matrix3d VesselAttitude(double heel, double trim) {
  // Port (+y) down is a negative rotation about x; bow (+x) down is a positive one about y.
  return (Eigen::AngleAxisd(trim, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(-heel, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d GravityInVessel(const SceneModel& model) {
  const Eigen::Matrix3d R_WV = VesselAttitude(model.vessel.heel, model.vessel.trim);
  return R_WV.transpose() * Eigen::Vector3d(0.0, 0.0, -model.gravity);
}

Kinematics::Kinematics(const SceneModel& model) : model_(model) {
  const int n = static_cast<int>(model.bodies.size());
  std::vector<int> state(n, 0);
  std::function<void(int)> visit = [&](int b) {
    if (state[b] == 2) return;
    state[b] = 1;
    const int p = model.bodies[b].primary.parent;
    if (p != kVessel && state[p] != 1) visit(p);
    state[b] = 2;
    order_.push_back(b);
  };
  for (int b = 0; b < n; ++b) visit(b);
  ancestor_.assign(n, std::vector<bool>(n, false));
  for (int b = 0; b < n; ++b) {
    for (int a = b; a != kVessel; a = model.bodies[a].primary.parent) ancestor_[a][b] = true;
  }
}

bool Kinematics::IsAncestor(int ancestor, int body) const {
  if (ancestor == kVessel) return true;
  if (body == kVessel) return false;
  return ancestor_[ancestor][body];
}

Configuration Kinematics::Initial() const {
  Configuration c;
  const size_t n = model_.bodies.size();
  c.translation.resize(n);
  c.angles.resize(n);
  c.ball.resize(n);
  for (size_t b = 0; b < n; ++b) {
    const Coupling& k = model_.bodies[b].primary;
    c.translation[b] = k.translation;
    c.angles[b] = k.rotation;
    c.ball[b] = RotationZYX(k.rotation);
  }
  c.actuator.assign(model_.actuators.size(), 0.0);
  for (size_t b = 0; b < n; ++b) {
    const Coupling& k = model_.bodies[b].primary;
    for (int d = 0; d < 6; ++d) {
      if (k.dofs[d].kind != DofMode::Kind::kActuated) continue;
      c.actuator[k.dofs[d].actuator] = d < 3 ? k.translation[d] : k.rotation[d - 3];
    }
  }
  for (const Rope& r : model_.ropes) {
    if (!r.path.empty() && r.path.front().kind == RopePoint::Kind::kWinch) {
      c.actuator[r.path.front().index] = r.length;
    }
  }
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const Actuator& act = model_.actuators[a];
    if (act.kind == Actuator::Kind::kTuggerWinch) c.actuator[a] = model_.ropes[act.rope].tension;
  }
  return c;
}

void Kinematics::ApplyActuators(Configuration& c) const {
  for (size_t b = 0; b < model_.bodies.size(); ++b) {
    const Coupling& k = model_.bodies[b].primary;
    for (int d = 0; d < 6; ++d) {
      if (k.dofs[d].kind != DofMode::Kind::kActuated) continue;
      const double v = c.actuator[k.dofs[d].actuator];
      if (d < 3) {
        c.translation[b][d] = v;
      } else {
        c.angles[b][d - 3] = v;
      }
    }
  }
}

void Kinematics::Poses(const Configuration& c, std::vector<Pose>& poses) const {
  poses.resize(model_.bodies.size());
  for (int b : order_) {
    const Body& body = model_.bodies[b];
    const Coupling& k = body.primary;
    Pose parent;  // the vessel frame for kVessel
    if (k.parent != kVessel) parent = poses[k.parent];
    const Eigen::Vector3d p_PV =
        k.parent_vertex >= 0
            ? (k.parent == kVessel ? model_.vessel.vertices[k.parent_vertex].p_B
                                   : model_.bodies[k.parent].vertices[k.parent_vertex].p_B)
            : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R_PC = IsBall(k) ? c.ball[b] : RotationZYX(c.angles[b]);
    Pose& X = poses[b];
    X.R = parent.R * R_PC;
    const Eigen::Vector3d point = parent.Apply(p_PV + c.translation[b]);
    const Eigen::Vector3d p_BV =
        k.child_vertex >= 0 ? body.vertices[k.child_vertex].p_B : Eigen::Vector3d::Zero();
    X.p = point - X.R * p_BV;
  }
}

Eigen::Vector3d Kinematics::VertexPosition(const std::vector<Pose>& poses, int body,
                                           int vertex) const {
  if (body == kVessel) return model_.vessel.vertices[vertex].p_B;
  return poses[body].Apply(model_.bodies[body].vertices[vertex].p_B);
}

Eigen::Matrix3d Kinematics::ParentAxes(const std::vector<Pose>& poses, int body) const {
  const int p = model_.bodies[body].primary.parent;
  return p == kVessel ? Eigen::Matrix3d::Identity() : poses[p].R;
}

Eigen::Vector3d Kinematics::CouplingPoint(const std::vector<Pose>& poses, const Configuration& c,
                                          int body) const {
  const Coupling& k = model_.bodies[body].primary;
  Pose parent;
  if (k.parent != kVessel) parent = poses[k.parent];
  Eigen::Vector3d p_PV = Eigen::Vector3d::Zero();
  if (k.parent_vertex >= 0) {
    p_PV = k.parent == kVessel ? model_.vessel.vertices[k.parent_vertex].p_B
                               : model_.bodies[k.parent].vertices[k.parent_vertex].p_B;
  }
  return parent.Apply(p_PV + c.translation[body]);
}

}  // namespace liftplan
