// Clearance between the shapes of bodies (and the vessel's hull), from Bullet's convex distance
// query. No Bullet type appears here.
#pragma once

#include <memory>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"

namespace liftplan {

class ClearanceQuery {
 public:
  explicit ClearanceQuery(const SceneModel& model);
  ~ClearanceQuery();
  ClearanceQuery(const ClearanceQuery&) = delete;
  ClearanceQuery& operator=(const ClearanceQuery&) = delete;

  // True when the body has a shape (kVessel: when the vessel has a hull box).
  bool HasShape(int body) const;
  // Smallest distance between the two bodies' shapes at these poses, m; negative when they
  // overlap (minus the penetration depth). kVessel stands for the hull. Both must have shapes.
  double Distance(int body_a, int body_b, const std::vector<Pose>& poses) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liftplan
