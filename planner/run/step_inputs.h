// A plan step's inputs besides its controller references: the rigging it attaches and
// detaches, its tugger tensions and its support planes. This is the one place that reads them
// from a step, in the order they take effect; the statics plan (static_plan.cpp) applies them
// to its configuration and the time-domain player (simulate_player.cpp) to the world, each
// through a StepInputSink of its own. The references go to statics alone, which turns them into
// the actuator targets the time domain ramps to.
#pragma once

#include "engine/compile/scene_model.h"

namespace liftplan {

class StepInputSink {
 public:
  virtual ~StepInputSink() = default;
  virtual void SetRopeActive(int rope, bool active) = 0;
  virtual void SetTuggerTension(int rope, double tension_newton) = 0;
  // The body's support plane at z = height_m (vessel frame).
  virtual void SetSupportHeight(int body, double height_m) = 0;
  virtual void RemoveSupportPlane(int body) = 0;
};

// Attachments, then detachments, then tugger tensions, then support planes.
void ApplyStepInputs(const PlanStep& step, StepInputSink& sink);

}  // namespace liftplan
