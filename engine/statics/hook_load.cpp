#include "engine/statics/hook_load.h"

#include <algorithm>

namespace liftplan {

HookLoad HookLoadOf(const SceneModel& model, const SceneState& s,
                    const std::vector<RopePath>& paths, int hook, const Eigen::Vector3d& up) {
  const auto crane_part = [&](int body) {
    return body != kVessel && model.bodies[body].role == BodyRole::kCranePart;
  };
  HookLoad out;
  out.hook = hook;
  // Rope spans between the hook and a crane part: the hoist tackle, each span's parts of line.
  for (size_t r = 0; r < model.ropes.size() && r < s.ropes.size() && r < paths.size(); ++r) {
    if (!s.ropes[r].active || model.ropes[r].kind == Rope::Kind::kTugger) continue;
    for (const RopeSpan& span : paths[r].spans) {
      const double len = span.Length();
      if (len < 1e-12) continue;
      const Eigen::Vector3d f = span.multiplicity * s.ropes[r].line_tension / len *
                                (span.p_b - span.p_a);  // the rope's pull on body_a
      if (span.body_a == hook && crane_part(span.body_b)) out.crane_pull_V += f;
      if (span.body_b == hook && crane_part(span.body_a)) out.crane_pull_V -= f;
    }
  }
  // Couplings between the hook and a crane part: what the crane part exerts on the hook.
  size_t e = 0;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (static_cast<int>(b) == hook && crane_part(body.primary.parent) && b < s.couplings.size()) {
      out.crane_pull_V += s.couplings[b].force;
    }
    for (const Coupling& x : body.extra) {
      if (e < s.extra_couplings.size()) {
        if (static_cast<int>(b) == hook && crane_part(x.parent)) {
          out.crane_pull_V += s.extra_couplings[e].force;
        }
        if (x.parent == hook && crane_part(static_cast<int>(b))) {
          out.crane_pull_V -= s.extra_couplings[e].force;
        }
      }
      ++e;
    }
    if (body.primary.parent == hook && crane_part(static_cast<int>(b)) && b < s.couplings.size()) {
      out.crane_pull_V -= s.couplings[b].force;
    }
  }
  out.load_kg = std::max(0.0, out.crane_pull_V.dot(up) / model.gravity - model.bodies[hook].mass);
  return out;
}

std::vector<HookLoad> HookLoadsOf(const SceneModel& model, const SceneState& s,
                                  const std::vector<RopePath>& paths) {
  const Eigen::Vector3d up = -GravityInVessel(model).normalized();
  std::vector<HookLoad> out;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (model.bodies[b].role == BodyRole::kHook) {
      out.push_back(HookLoadOf(model, s, paths, static_cast<int>(b), up));
    }
  }
  return out;
}

std::vector<RopePath> ActiveRopePaths(const SceneModel& model, const Kinematics& kin,
                                      const SceneState& s) {
  std::vector<RopePath> paths(model.ropes.size());
  for (size_t r = 0; r < model.ropes.size() && r < s.ropes.size(); ++r) {
    if (s.ropes[r].active) {
      paths[r] = ComputeRopePath(model, kin, model.ropes[r], s.poses, s.ropes[r].touched);
    }
  }
  return paths;
}

}  // namespace liftplan
