// The lift report: a folder with a self-contained index.html (cover sheet with the scene's
// SHA-256, the design basis and a GO / NO-GO banner; weight and COG, hook load, rigging,
// duration, actuator and support tables; per step an isometric view, a side elevation and a
// plan view as PNGs with radius, hook height, boom angle and the smallest clearance drawn over
// them in SVG; inline SVG plots), results.json (as `liftplan solve --json`), results.csv and the
// `.liftplan-report` marker that lets a later report replace it. Same scene, options and build:
// the same bytes.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/base/outcome.h"
#include "planner/report/report_charts.h"
#include "planner/report/report_data.h"
#include "planner/run/static_plan.h"

namespace liftplan {

// Runs the scene's plan in statics, renders the three views of every step and writes the report
// folder `out_dir` (OutputFolder, output_files.h): it must be a new name, an empty folder or an
// earlier report (it holds the `.liftplan-report` marker); anything else is refused and nothing
// is written. The files go into a staging folder beside it that is swapped into place whole at
// the end; on any error `out_dir` is left as it was. One line per step on `progress`; errors on
// `err`. When the folder was written and `results_json` is given, it receives the text of
// results.json. Returns kExitOk, kExitCheckFailed (written; a check failed), kExitBadInput (no
// plan, a plan statics cannot run, a folder that is not ours or cannot be written, a rendering
// failure) or kExitNotConverged (a step without equilibrium: nothing is written).
// The cover sheet names the scene file by its SHA-256 (an unreadable scene file is bad input),
// lists `options.overrides` and shows `options.date`.
int WriteReport(const SceneModel& model, const std::string& out_dir, std::ostream& progress,
                std::ostream& err, std::string* results_json = nullptr,
                const ReportOptions& options = {});
// The same, its errors and failed checks through `outcome` (the command line's).
void WriteReport(const SceneModel& model, const std::string& out_dir, std::ostream& progress,
                 Outcome& outcome, std::string* results_json, const ReportOptions& options);

// One row per step: step, name, converged, iterations, hook positions (m), rope tensions (N,
// one part), crane base reactions (N, N*m). The first line names the columns with their units.
std::string StepsCsv(const SceneModel& model, const std::vector<StepResult>& steps);

// A sweep's report folder: index.html with the base reactions against the varied value,
// snapshots of the first, middle and last points, a table of every point with its checks, and
// results.json (as `liftplan sweep --json`). Written like WriteReport, into the same kind of
// folder.
int WriteSweepReport(const SceneModel& model, int controller, const std::string& step_name,
                     const std::vector<double>& values, const std::vector<StepResult>& points,
                     const std::string& out_dir, std::ostream& progress, std::ostream& err);
void WriteSweepReport(const SceneModel& model, int controller, const std::string& step_name,
                      const std::vector<double>& values, const std::vector<StepResult>& points,
                      const std::string& out_dir, std::ostream& progress, Outcome& outcome);

}  // namespace liftplan
