// Why a statics solve found no equilibrium, in physical terms (internal to engine/statics).
#pragma once

#include <string>

#include "engine/statics/problem.h"

namespace liftplan::statics_detail {

// Fills `result.failure`, `unsettled`, `runaway_body`, `runaway_direction` and `slack_ropes`
// from the last iterate: which body is left with a force (and which way), whether it slides on
// its supports beyond what friction holds or hangs on slack ropes, and the last residual.
// `reason` is how the iteration ended.
void Diagnose(const Problem& problem, const Kinematics& kin, const StaticsSettings& settings,
              const State& start, const State& state, const Evaluation& eval,
              const std::string& reason, StaticsResult& result);

}  // namespace liftplan::statics_detail
