#include "planner/report/check_marks.h"

namespace liftplan {

void MarkFailedChecks(const SceneModel& model, const std::vector<CheckResult>& checks,
                      RenderState& state) {
  for (const CheckResult& c : checks) {
    if (c.ok) continue;
    const int b = model.FindBody(c.subject);
    if (b >= 0) state.body_highlight[b] = true;
    const int r = model.FindRope(c.subject);
    if (r >= 0) state.rope_highlight[r] = true;
    const int other = c.kind == "clearance" ? model.FindBody(c.other) : -1;
    if (other >= 0) state.body_highlight[other] = true;
  }
}

}  // namespace liftplan
