// Where a rope runs: from its start over the sheaves it actually touches to its end, found from
// the geometry. Shared by statics and dynamics.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"

namespace liftplan {

// One straight span of a rope between two points on two bodies (kVessel for the vessel).
struct RopeSpan {
  int body_a = kVessel;
  int body_b = kVessel;
  Eigen::Vector3d p_a = Eigen::Vector3d::Zero();  // vessel frame, m
  Eigen::Vector3d p_b = Eigen::Vector3d::Zero();
  int multiplicity = 1;  // parts of line running in parallel along this span
  double Length() const { return (p_b - p_a).norm(); }
};

struct RopePath {
  std::vector<RopeSpan> spans;
  std::vector<bool> touched;  // per path point; the ends are always touched
  double wrap_length = 0.0;   // rope lying on sheaves, m
  // A multi-part tackle (n parts in the last span) is lumped: its n falls hang from one tangent
  // point on the last sheave. In the real block each fall has its own tangent point, and its
  // length change is stationary there, so when the falls swing, the rope's length changes by
  // n times the span's share alone. The lumped path counts the wrap change at that tangent point
  // once; this term, (n - 1) r psi, counts it for the other n - 1 falls (psi: the tangent
  // point's angle, right-handed about the sheave axis, from the sheave body's -z projected into
  // the sheave plane; its x when -z is along the axis). With it the length is stationary at the
  // tangent point, so the rope force, n x the unit span vector, is the gradient of the length
  // whose stretch it is (a conservative rope). Part of `length`; not rope on the sheave.
  double tackle_wrap = 0.0;
  // Geometric length of the whole rope: spans times their multiplicity, plus the wraps and the
  // tackle term, m.
  double length = 0.0;
  int parts = 1;
  // Index in the rope's path of the last sheave the rope touches, or -1.
  int LastTouchedSheave(const Rope& rope) const;
};

// The path for the current poses. `touched_hint` (per path point, may be empty) is where the
// search for touched sheaves starts; a sheave is touched when the straight line between its
// neighbours on the rope would cut into it from the side the rope wraps (right-handed about the
// sheave axis), and skipped otherwise. Tangent points lie in each sheave's plane.
RopePath ComputeRopePath(const SceneModel& model, const Kinematics& kinematics, const Rope& rope,
                         const std::vector<Pose>& poses, const std::vector<bool>& touched_hint);

// Working space of ComputeRopePath, kept by a caller that finds paths over and over (SceneWorld,
// every step), so that finding one allocates nothing once the vectors have grown.
struct RopePathScratch {
  struct Sheave {
    Eigen::Vector3d center;
    Eigen::Vector3d axis;  // unit
    double radius;
  };
  std::vector<Eigen::Vector3d> fixed, arrival, departure;
  std::vector<Sheave> sheave;
  std::vector<size_t> points;
};
// The same path written into `path` (its vectors reused); `touched_hint` may be path.touched.
void ComputeRopePath(const SceneModel& model, const Kinematics& kinematics, const Rope& rope,
                     const std::vector<Pose>& poses, const std::vector<bool>& touched_hint,
                     RopePath& path, RopePathScratch& scratch);

// Unstretched total length of a rope for a winch payout or a sling length: the length of rope
// between its ends over all parts, m.
double UnstretchedLength(const Rope& rope, double winch_payout);

}  // namespace liftplan

namespace liftplan {
// Sets every winch payout that the scene leaves to the geometry (0) to the rope's geometric
// length in `config`: the rope just taut, without tension.
void InitializeWinchPayouts(const SceneModel& model, const Kinematics& kinematics,
                            Configuration& config);
}  // namespace liftplan
