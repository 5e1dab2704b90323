// The command `liftplan simulate` on a compiled scene: SimulatePlan (run/simulate.h), its text
// (or with options.json its JSON, output/simulate_output.h) on `out`, and the CSV written to
// options.csv_path through OutputFile (output_files.h): a file gets a temporary file beside it
// that is renamed over it when the run succeeds (nothing is left on an error); a symbolic link
// keeps pointing at its target, which is replaced so; /dev/stdout, a FIFO or a terminal get the
// rows as they are made.
#pragma once

#include <ostream>

#include "engine/compile/scene_model.h"
#include "planner/base/outcome.h"
#include "planner/run/simulate.h"

namespace liftplan {

// Errors and failed checks through `outcome` (its exit code the run's).
void RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                 Outcome& outcome);
// The same with an Outcome of its own on `err`; returns its exit code.
int RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                std::ostream& err);

}  // namespace liftplan
