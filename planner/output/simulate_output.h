// The text and JSON of a time-domain run (run/simulate.h): what `liftplan simulate` prints.
#pragma once

#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/run/simulate.h"

namespace liftplan {

// What `liftplan simulate` prints: the scene, the time step and settling criteria, one line per
// step, then per step one line per check: "  ok   KIND SUBJECT: worst at t = T s (dT s into the
// step): TEXT" ("  FAIL" when it fails), and at the end "checks: N failed in M steps" or "checks:
// all passed".
std::string SimulateText(const SceneModel& model, const SimulateOptions& options,
                         const std::vector<SimulatedStep>& steps);

// The same for programs: {"time_step" (s), "settling": {"damping" (1/s), "speed" (m/s, rad/s),
// "hold" (s)}, "steps": [STEP, ...]}. A STEP holds the keys of `liftplan solve --json` that a
// time-domain step has, read from the world at its end: "bodies", "hooks", "loads" (position m,
// quaternion w x y z), "supports" ({"reaction" N, "landed"}), "ropes" ({"active", "tension" N,
// "max_tension" N over the step}), "reactions" (CRANE.base {"force" N, "moment" N*m, "point"
// m}), "actuators" ({"value"}); and the times in s: "start", "end", "duration" of the move with
// its "governing_actuator" (null when nothing moved), "wait", "settle" and "settled"; "checks":
// [{"kind", "subject", "ok", "value", "limit", "utilisation" (at the end), "worst": {"time" (s,
// simulated), "time_in_step" (s), "value", "limit", "utilisation", "ok", "other", "text"}}].
// At the top, "checks_ok": every check of every step passed.
std::string SimulateJson(const SceneModel& model, const SimulateOptions& options,
                         const std::vector<SimulatedStep>& steps);

// One step as its line of text (no newline at the end).
std::string SimulatedStepText(const SceneModel& model, int index, const SimulatedStep& step);

}  // namespace liftplan
