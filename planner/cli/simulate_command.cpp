#include "planner/cli/simulate_command.h"

#include <string>
#include <vector>

#include "planner/output/output_files.h"
#include "planner/output/simulate_output.h"

namespace liftplan {

void RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                 Outcome& outcome) {
  // The CSV: opened before the run so that a path that cannot be written fails at once.
  OutputFile csv;
  std::string error;
  if (!options.csv_path.empty() && !csv.Open(options.csv_path, error)) {
    outcome.Error(Fault::kIo, "simulate: --csv " + options.csv_path + ": " + error);
    return;
  }
  std::vector<SimulatedStep> steps;
  SimulatePlan(model, options, steps, options.csv_path.empty() ? nullptr : &csv.stream(), outcome);
  const int code = outcome.ExitCode();
  if (code == kExitBadInput && steps.empty()) return;  // `csv` discards the file
  out << (options.json ? SimulateJson(model, options, steps) : SimulateText(model, options, steps));
  // A check that fails is a result of a complete run: its CSV is written. Any other code, or a
  // run that stopped early, leaves nothing.
  const bool complete = steps.size() == model.plan.size();
  if (code != kExitOk && !(code == kExitCheckFailed && complete)) return;
  if (!options.csv_path.empty() && !csv.Commit(error)) {
    outcome.Error(Fault::kIo, "simulate: --csv " + options.csv_path + ": " + error);
  }
}

int RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                std::ostream& err) {
  Outcome outcome(err);
  RunSimulate(model, options, out, outcome);
  return outcome.ExitCode();
}

}  // namespace liftplan
