// One instant of a scene, whoever computed it: a statics equilibrium (StateOf below) or a sample
// of the time-domain world (planner/run/simulate.h, SampleWorld). The limit checks
// (planner/checks/checks.h) read this and nothing else, so a plan step's equilibrium and every
// instant of `simulate` are checked by the same code.
//
// Where it lives. The state is made of the engine's own value types (Pose of model/kinematics.h,
// RopeState and Wrench of statics/statics.h), so it sits beside them in engine/statics: the
// physics layer, which already includes statics.h for Wrench, and the planner can both include
// it, and nothing here includes anything above it. The conversion from a SceneWorld lives in the
// planner (simulate.cpp), which drives the world: SceneWorld stays a narrow facade without a
// dependency on how the planner wants its samples.
//
// Plain and copyable; every vector is per model entity, in SceneModel order. Units SI, vessel
// frame V (see scene_world.h).
#pragma once

#include <vector>

#include "engine/model/kinematics.h"
#include "engine/statics/statics.h"

namespace liftplan {

struct SceneState {
  double time_sec = 0.0;    // s: simulated time; 0 for a statics equilibrium
  std::vector<Pose> poses;  // per body: X_VB
  // Per rope: active, line tension (N, one part), stretched and unstretched length (m), slack,
  // the path points it touches.
  std::vector<RopeState> ropes;
  std::vector<Wrench> couplings;         // per body: what its parent exerts on it, at the coupling
  std::vector<Wrench> extra_couplings;   // per extra coupling in body order: what `to` exerts
  std::vector<Wrench> bases;             // per crane: what the vessel exerts on it, about `base`
  std::vector<double> actuator_value;    // per actuator: rad, m
  std::vector<double> actuator_load;     // per actuator: N*m (drives, gears), N (winch, cylinder)
  std::vector<double> support_reaction;  // per body: N, what its support plane carries (0: none)
};

// The state of a statics equilibrium (time 0). Copies exactly: a check of StateOf(r) gives the
// very numbers a check of r itself gave.
inline SceneState StateOf(const StaticsResult& r) {
  SceneState s;
  s.poses = r.poses;
  s.ropes = r.ropes;
  s.couplings = r.couplings;
  s.extra_couplings = r.extra_couplings;
  s.bases = r.bases;
  s.actuator_value = r.actuator_value;
  s.actuator_load = r.actuator_load;
  s.support_reaction = r.support_reaction;
  return s;
}

}  // namespace liftplan
