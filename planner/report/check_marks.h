// What fails a check, drawn highlighted: one marking for the report's views, the sweep report's
// pictures and the window.
#pragma once

#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/checks/checks.h"
#include "render/renderer.h"

namespace liftplan {

// Marks in `state` every body and rope that a failed check names as its subject, and for a failed
// clearance the body it is nearest to as well.
void MarkFailedChecks(const SceneModel& model, const std::vector<CheckResult>& checks,
                      RenderState& state);

}  // namespace liftplan
