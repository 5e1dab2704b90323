#include "planner/run/step_inputs.h"

namespace liftplan {

void ApplyStepInputs(const PlanStep& step, StepInputSink& sink) {
  for (int r : step.attach) sink.SetRopeActive(r, true);
  for (int r : step.detach) sink.SetRopeActive(r, false);
  for (const PlanStep::TuggerTension& t : step.tuggers) sink.SetTuggerTension(t.rope, t.tension);
  for (const PlanStep::SupportHeight& s : step.supports) {
    if (s.remove) {
      sink.RemoveSupportPlane(s.body);
    } else {
      sink.SetSupportHeight(s.body, s.height);
    }
  }
}

}  // namespace liftplan
