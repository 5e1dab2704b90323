// Assembly of a warm start onto its extra couplings (problem.h Problem::AssembleCouplings).
#include <array>
#include <vector>

#include "engine/statics/problem.h"

namespace liftplan::statics_detail {

using Eigen::Vector3d;

bool Problem::AssembleCouplings(Configuration& config) const {
  bool moved = false;
  constexpr double kMiss = 1e-3;  // m: what a scene's initial geometry may miss by unmoved
  const auto free_translation = [&](int body) {
    const std::array<DofMode, 6>& d = model_.bodies[body].primary.dofs;
    return !d[0].Suppressed() && !d[1].Suppressed() && !d[2].Suppressed();
  };
  // The nearest of `body` and its ancestors that translates freely and does not carry `other`.
  const auto mover = [&](int body, int other) {
    for (int b = body; b != kVessel; b = model_.bodies[b].primary.parent) {
      if (other != kVessel && kin_.IsAncestor(b, other)) return kVessel;
      if (free_translation(b)) return b;
    }
    return kVessel;
  };
  std::vector<Pose> poses;
  for (size_t b = 0; b < model_.bodies.size(); ++b) {
    for (const Coupling& e : model_.bodies[b].extra) {
      if (!e.dofs[0].Suppressed() || !e.dofs[1].Suppressed() || !e.dofs[2].Suppressed()) continue;
      Configuration c = config;
      kin_.ApplyActuators(c);
      kin_.Poses(c, poses);
      const Pose X_t = e.parent == kVessel ? Pose{} : poses[e.parent];
      const Vector3d p_child = poses[b].Apply(
          e.child_vertex >= 0 ? model_.bodies[b].vertices[e.child_vertex].p_B : Vector3d::Zero());
      const Vector3d p_anchor =
          (e.parent_vertex >= 0 ? kin_.VertexPosition(poses, e.parent, e.parent_vertex) : X_t.p) +
          X_t.R * e.translation;
      const Vector3d miss = p_anchor - p_child;
      if (miss.norm() <= kMiss) continue;
      // Move the coupling's parent side onto the child's point, or else the child onto it.
      int body = e.parent == kVessel ? kVessel : mover(e.parent, static_cast<int>(b));
      Vector3d by = -miss;
      if (body == kVessel) {
        body = mover(static_cast<int>(b), e.parent);
        by = miss;
      }
      if (body == kVessel) continue;
      config.translation[body] += kin_.ParentAxes(poses, body).transpose() * by;
      moved = true;
    }
  }
  return moved;
}

}  // namespace liftplan::statics_detail
