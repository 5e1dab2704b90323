// The commands `liftplan operability` and `liftplan merge` (docs/operability.md).
//
// operability: checks every input before anything is written (exit 2 with the reason), writes
// DIR/study.json, then runs the cases of the study (or of its shard) that DIR does not hold yet,
// each in a process of its own: the command executes itself (/proc/self/exe) with `--case I`,
// keeping at most --jobs of them running (default: the CPUs this process may run on). A worker
// dies with the command (PR_SET_PDEATHSIG), so a killed run leaves only whole case files; the
// next run skips them. A progress bar goes to standard output when it is a terminal. Without
// --shard the tables are written once every case is done (operability_tables.h).
// merge: the tables of one study from the folders of its shards.
#pragma once

#include <ostream>

#include "engine/compile/scene_model.h"
#include "planner/base/outcome.h"
#include "planner/cli/cli_options.h"

namespace liftplan {

// `liftplan operability SCENE ...` on the compiled scene, and `liftplan merge DIR...`: the
// options as the command table parsed them, every message and the exit code through `outcome`.
void RunOperability(const SceneModel& model, const CliOptions& o, std::ostream& out,
                    Outcome& outcome);
void RunMerge(const CliOptions& o, std::ostream& out, Outcome& outcome);

// The help texts of the two commands.
extern const char kOperabilityUsage[];
extern const char kMergeUsage[];

}  // namespace liftplan
