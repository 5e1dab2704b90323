// Statics results for people (a table) and for programs (the result JSON of the README).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/io/json_writer.h"
#include "planner/base/outcome.h"
#include "planner/run/static_plan.h"

namespace liftplan {

// A pose as JSON: {"position": [x, y, z] m, "quaternion": [w, x, y, z]} (vessel frame).
void PoseJson(JsonWriter& w, const Pose& X);

// One step as a JSON object: name, converged, residual, bodies, hooks, loads, ropes, reactions,
// couplings, actuators, warnings, checks. Poses are vessel-frame position (m) and quaternion
// (w, x, y, z, w >= 0).
void WriteStepJson(const SceneModel& model, const StepResult& step, JsonWriter& w);

// A sweep as {"vary": {"name", "values"}, "points": [step, ...]}, values in SI.
std::string SweepJson(const SceneModel& model, int controller, const std::vector<double>& values,
                      const std::vector<StepResult>& points);

// The same as a readable block.
std::string StepText(const SceneModel& model, int index, const StepResult& step);

// Slack lines and other things a person should know about the step, one sentence each.
std::vector<std::string> StepWarnings(const SceneModel& model, const StepResult& step);

// One "liftplan: check failed: ..." line per failed check, naming the step, the check and its
// subject; true when there was one (exit 1).
bool ReportFailedChecks(const std::vector<StepResult>& steps, std::ostream& err);
void ReportFailedChecks(const std::vector<StepResult>& steps, Outcome& outcome);

}  // namespace liftplan
