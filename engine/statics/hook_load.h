// The load on a hook: what the crane carries through it. One quantity that the load-chart check,
// the hook's own SWL check, the report's tables and labels, the snapshot's tags and the window's
// plots all read, whichever way the rigging reaches the hook (slings hung straight from its eye
// or over it, a shackle or master link pinned to it, a spreader bar on one or two hooks).
//
// The crane's side of the hook is every rope span between the hook and a crane part (the hoist
// tackle, whatever its parts of line), and every coupling between the hook and a crane part.
// What hangs below is everything else, so the hook load is the crane's pull along the vertical
// less the hook's own weight: in an equilibrium, the weight of the rigging and the load it
// carries (with what tuggers and supports add or take away); in the time domain, the dynamic load
// the crane feels.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"
#include "engine/model/rope_path.h"
#include "engine/statics/scene_state.h"

namespace liftplan {

struct HookLoad {
  int hook = -1;  // body index of the hook
  // N, vessel axes: the resultant that the crane exerts on the hook through its ropes and
  // couplings (the hook block's weight included).
  Eigen::Vector3d crane_pull_V = Eigen::Vector3d::Zero();
  // kg: the crane's pull along the vertical over g, less the hook's mass, never below 0: the
  // static hook load a load chart's SWL is for (charts that include the block add it back).
  double load_kg = 0.0;
};

// The load on `hook` at state s, whose active ropes follow `paths` (per rope; an inactive rope's
// path is ignored). `up` is the unit vertical in vessel axes (against gravity).
HookLoad HookLoadOf(const SceneModel& model, const SceneState& s,
                    const std::vector<RopePath>& paths, int hook, const Eigen::Vector3d& up);

// The load on every hook of the model, in body order, with `up` from the vessel's heel and trim.
std::vector<HookLoad> HookLoadsOf(const SceneModel& model, const SceneState& s,
                                  const std::vector<RopePath>& paths);

// The rope paths of every active rope at state s (an inactive rope's path is empty).
std::vector<RopePath> ActiveRopePaths(const SceneModel& model, const Kinematics& kin,
                                      const SceneState& s);

}  // namespace liftplan
