// Forward kinematics of the compiled model: the pose of every body in the vessel frame from its
// coupling values and the actuator values. Shared by statics, dynamics and rendering.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "engine/compile/scene_model.h"

namespace liftplan {

// X_VB: body frame B in the vessel frame V.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d Apply(const Eigen::Vector3d& p_B) const { return p + R * p_B; }
};

// The values of every body's primary coupling and of every actuator. Rotations of a coupling
// whose three rotational DOF are all free are kept as a rotation matrix (a ball joint has no
// good angles); other couplings keep angles about x, y, z, applied z, then y, then x.
struct Configuration {
  std::vector<Eigen::Vector3d> translation;  // per body, m, parent axes
  std::vector<Eigen::Vector3d> angles;       // per body, rad (not for ball couplings)
  std::vector<Eigen::Matrix3d> ball;         // per body, R_PC (ball couplings only)
  std::vector<double> actuator;              // per actuator: joint angle (rad) or position (m),
                                             // winch payout (m), cylinder length (m), tugger
                                             // winch tension (N)
};

// True when a coupling's three rotational DOF are all free.
bool IsBall(const Coupling& c);

Eigen::Matrix3d RotationZYX(const Eigen::Vector3d& angles);

// The rotation as a unit quaternion (w, x, y, z) with w >= 0: one answer for results and files.
Eigen::Vector4d QuaternionWxyz(const Eigen::Matrix3d& R);

// Attitude of the vessel in a level world frame W: heel about x (port down positive), then trim
// about y (bow down positive). R_WV.
Eigen::Matrix3d VesselAttitude(double heel, double trim);

// Gravity in vessel axes, m/s^2.
Eigen::Vector3d GravityInVessel(const SceneModel& model);

class Kinematics {
 public:
  explicit Kinematics(const SceneModel& model);

  // The scene's initial values: offsets as written, actuators from the DOF they drive, winch
  // payouts from the rope lengths (0 where the scene leaves it to the geometry), tugger winches
  // at their tugger's tension.
  Configuration Initial() const;

  // Writes actuator values into the DOF they drive.
  void ApplyActuators(Configuration& config) const;

  // Poses of all bodies, parents before children.
  void Poses(const Configuration& config, std::vector<Pose>& poses) const;

  // Body order with every parent before its children.
  const std::vector<int>& order() const { return order_; }
  // True when `ancestor` is `body` or lies on its parent chain.
  bool IsAncestor(int ancestor, int body) const;

  // World position of a vertex (body or vessel).
  Eigen::Vector3d VertexPosition(const std::vector<Pose>& poses, int body, int vertex) const;
  // The point where body b's primary coupling sits, in the vessel frame.
  Eigen::Vector3d CouplingPoint(const std::vector<Pose>& poses, const Configuration& config,
                                int body) const;
  // The parent's axes in which body b's coupling offsets are written.
  Eigen::Matrix3d ParentAxes(const std::vector<Pose>& poses, int body) const;

 private:
  const SceneModel& model_;
  std::vector<int> order_;
  std::vector<std::vector<bool>> ancestor_;
};

}  // namespace liftplan
