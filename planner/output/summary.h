// What `liftplan check` prints: the model as the compiler understood it.
#pragma once

#include <string>

#include "engine/compile/diagnostics.h"
#include "engine/compile/scene_model.h"

namespace liftplan {

struct SceneCounts {
  int bodies = 0;
  int crane_parts = 0;
  int hooks = 0;
  int loads = 0;
  int rigging = 0;  // spreader bars and shackles
  int primary_couplings = 0;
  int extra_couplings = 0;
  int dof_fixed = 0;  // over all couplings
  int dof_actuated = 0;
  int dof_free = 0;         // free DOF of the primary couplings
  int dof_constrained = 0;  // suppressed by extra couplings (kinematic constraints)
  int ropes = 0;            // hoist and luffing ropes, slings, grommets, tuggers
  int slings = 0;           // slings and grommets
  int tuggers = 0;
  int actuators = 0;
  int controllers = 0;
  int load_charts = 0;
  int plan_steps = 0;
  int cranes = 0;
  // Free DOF left for the equilibrium: dof_free - dof_constrained.
  int NetFreeDof() const { return dof_free - dof_constrained; }
};

SceneCounts CountScene(const SceneModel& model);
std::string CheckSummaryText(const SceneModel& model);
std::string CheckSummaryJson(const SceneModel& model);

// What a command refuses as bad input for a reason the scene alone gives, where compiling
// accepts it (the compiler accepts what `solve` can run): `check` refuses it too, so that
// `check` refuses what any command would refuse. Today: in a sea state, a plan whose waits
// alone outlast the record, which `simulate` and `report` stop at.
void CheckWhatCommandsRefuse(const SceneModel& model, Diagnostics& diagnostics);

}  // namespace liftplan
