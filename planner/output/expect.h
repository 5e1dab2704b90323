// Regression expectations: the final hook and load poses of every plan step, stored as JSON and
// compared within stated tolerances (`liftplan solve --write-expect FILE`, `--expect FILE`).
#pragma once

#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/run/static_plan.h"

namespace liftplan {

struct ExpectTolerance {
  double position_mm = 1.0;
  double angle_deg = 0.1;
};

// {"scene", "tolerance": {"position_mm", "angle_deg"}, "steps": [{"name", "hooks": {NAME:
// {"position", "quaternion"}}, "loads": {...}}]}
std::string ExpectationJson(const SceneModel& model, const std::vector<StepResult>& steps,
                            const ExpectTolerance& tolerance = {});

// Compares the steps with the expectation file. Returns one line per difference (a step, hook or
// load that moved or turned beyond the tolerance, or is missing on either side); empty when all
// match. A file that cannot be read or is not an expectation fills `error` instead.
std::vector<std::string> CompareWithExpectation(const SceneModel& model,
                                                const std::vector<StepResult>& steps,
                                                const std::string& path, std::string& error);

}  // namespace liftplan
