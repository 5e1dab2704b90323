#include "planner/cli.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>

#include "engine/compile/compiler.h"
#include "engine/compile/units.h"
#include "engine/io/json_writer.h"
#include "engine/model/controllers.h"
#include "engine/waves/environment.h"
#include "planner/expect.h"
#include "planner/gui/gui.h"
#include "planner/operability_cli.h"
#include "planner/output_files.h"
#include "planner/report.h"
#include "planner/results.h"
#include "planner/simulate.h"
#include "planner/static_plan.h"
#include "planner/summary.h"
#include "planner/version.h"
#include "render/mesh.h"

namespace liftplan {
namespace {

constexpr const char* kUsage =
    "usage: liftplan COMMAND SCENE [options]\n"
    "\n"
    "liftplan plans lifts with ship and offshore cranes from a YAML scene file.\n"
    "\n"
    "commands:\n"
    "  check SCENE     validate the scene and print a summary of the model\n"
    "  solve SCENE     the static equilibrium at the end of every plan step\n"
    "  sweep SCENE --vary CONTROLLER=START:STOP:STEP [--step NAME]\n"
    "                  the equilibrium of one step for each value of one controller\n"
    "  simulate SCENE [--dt SEC] [--csv FILE]\n"
    "                  the plan run in time, step by step, at the actuators' speed limits\n"
    "  report SCENE --out DIR\n"
    "                  a report folder: HTML page, a PNG snapshot per step, plots, results\n"
    "  gui SCENE       the interactive window: controllers, live checks, the plan by hand\n"
    "  operability SCENE --hs A:B:S --tp A:B:S --heading A:B:S --out DIR\n"
    "                  every plan step in a grid of sea states, on every core (--jobs N) or\n"
    "                  a shard of them (--shard K/N): GO / NO-GO tables and heatmaps\n"
    "  merge DIR...    the operability tables from the folders of a study's shards\n"
    "\n"
    "options for every command:\n"
    "  --set PATH=VALUE  override a value of the scene by its dotted path before compiling,\n"
    "                    e.g. --set vessel.heel=3deg --set loads.payload.mass=100t\n"
    "                    (repeatable; list items by index: plan.0.name=start)\n"
    "  --json            print the result as JSON on stdout\n"
    "  -h, --help        this help; 'liftplan COMMAND --help' for one command\n"
    "  --version         print the version\n"
    "\n"
    "exit codes: 0 success, 1 a limit check failed, 2 bad input (nothing written),\n"
    "            3 the solver did not converge\n";

constexpr const char* kCheckUsage =
    "usage: liftplan check SCENE [--set PATH=VALUE]... [--json]\n"
    "\n"
    "Reads SCENE with its includes, applies the --set overrides and compiles it: units, names,\n"
    "inertia, rope paths and the determinacy of every body (at most six suppressed DOF from all\n"
    "couplings of a body; every body held by something that leads to the vessel). Prints the\n"
    "bodies, couplings, DOF count, ropes with their paths, actuators, controllers and plan steps.\n"
    "Writes no file. Exit 0 when the scene is well-formed, 2 with every error found otherwise,\n"
    "each as FILE:LINE:COLUMN: error: what was expected, what was found.\n";

constexpr const char* kSolveUsage =
    "usage: liftplan solve SCENE [--set PATH=VALUE]... [--json]\n"
    "                            [--expect FILE | --write-expect FILE]\n"
    "\n"
    "Runs the plan step by step in statics. Each step applies its controller references (which\n"
    "stay in force for later steps), attachments and tugger tensions, then finds the equilibrium\n"
    "of everything that hangs or is free, warm-started from the step before. Prints, per step,\n"
    "the hook and load positions, rope tensions and lengths (slack lines flagged), the reactions\n"
    "at every crane base (the force and moment the vessel exerts on the crane, vessel axes, at\n"
    "the base point), and actuator values and loads. --json prints\n"
    "{\"steps\": [{name, converged, residual, bodies, hooks, loads, ropes, reactions, couplings,\n"
    "actuators, warnings, duration, checks}]}. Every step is checked: load charts (dynamic hook\n"
    "load = DAF x static hook load against the SWL at the radius), rope tension against MBL over\n"
    "the safety factor, slack ropes, clearance, load tilt, actuator ranges; a failed check is\n"
    "exit 1 and names the step, the subject and the check.\n"
    "--write-expect FILE stores the final hook and load poses of every step; --expect FILE\n"
    "compares them (tolerances in the file, default 1 mm and 0.1 deg) and exits 1 with a diff\n"
    "naming the step, the hook or load and the offset.\n"
    "Exit 3 when a step does not converge (its bodies named).\n";

constexpr const char* kSimulateUsage =
    "usage: liftplan simulate SCENE [--dt SEC] [--csv FILE] [--set PATH=VALUE]... [--json]\n"
    "\n"
    "Runs the plan in time. The world starts at rest in the statics equilibrium of the first\n"
    "step. For each step, statics turns the step's references into actuator values; the step's\n"
    "attachments and tugger tensions are applied, and every actuator ramps to its value at its\n"
    "speed limit (load-dependent where the scene gives a table). The step's wait follows, then\n"
    "a settling phase: viscous damping of 1 1/s on the hooks, loads and rigging (off during the\n"
    "move and the wait) until all of them move slower than 1 mm/s and 1 mrad/s for 1 s. Prints\n"
    "one line per step: start and end time, move duration and the actuator that governed it,\n"
    "the final hook positions, the largest rope tension in the step.\n"
    "\n"
    "  --dt SEC    time step in s, default 0.001 (units allowed: --dt 0.01s)\n"
    "  --csv FILE  a time series every 0.1 s: time[s], step, x/y/z [m] of every hook and load,\n"
    "              the line tension [N] of every rope, and each crane's base reaction (force\n"
    "              [N], moment [N*m] the vessel exerts on the crane, vessel axes, at the base\n"
    "              point). A file is written whole or not at all (a link keeps pointing at it);\n"
    "              /dev/stdout, a FIFO or a terminal get the rows as they are made.\n"
    "  --json      print {\"time_step\", \"settling\", \"steps\": [{name, start, end, duration,\n"
    "              governing_actuator, wait, settle, settled, bodies, hooks, loads, supports,\n"
    "              ropes (tension, max_tension), reactions, actuators}]} instead of the text:\n"
    "              the state at the end of each step, keys as in 'liftplan solve --json'\n"
    "              (not with --csv /dev/stdout: both would go to standard output).\n"
    "\n"
    "Exit 1 when a step needs an actuator value outside its range, 2 for a model the time\n"
    "domain does not support yet or an unwritable CSV, 3 when a step's statics target cannot\n"
    "be found.\n";

constexpr const char* kReportUsage =
    "usage: liftplan report SCENE --out DIR [--date YYYY-MM-DD] [--set PATH=VALUE]... [--json]\n"
    "\n"
    "Solves the plan in statics and writes a report folder DIR: index.html (self-contained, it\n"
    "opens offline), a 1280x720 PNG snapshot of every step (OSMesa, headless), SVG plots of\n"
    "rope tensions and base reactions over the steps, the table of every step's limit checks\n"
    "with pass or fail, results.json (as 'liftplan solve --json') and results.csv. DIR must be\n"
    "a new name, an empty folder or an earlier report (marked by its .liftplan-report file);\n"
    "any other folder is refused (exit 2). The folder is written whole into a staging folder\n"
    "beside DIR and swapped into place in one step: on any error DIR is left as it was.\n"
    "--json also prints results.json on stdout once the folder is written. A progress line\n"
    "per step goes to stderr. Exit 1 when a check failed (the report is written and shows it),\n"
    "2 on bad input, 3 when a step has no equilibrium.\n"
    "The cover sheet names the scene file with its SHA-256, the --set overrides, the design\n"
    "basis and one GO / NO-GO banner with the governing check. Its date is --date, else the\n"
    "day of SOURCE_DATE_EPOCH (UTC), else 'not stated': never the clock, so the same scene\n"
    "and build write the same bytes.\n";

constexpr const char* kSweepUsage =
    "usage: liftplan sweep SCENE --vary CONTROLLER=START:STOP:STEP [--step NAME]\n"
    "                            [--report DIR] [--set PATH=VALUE]... [--json]\n"
    "\n"
    "Runs the plan up to step NAME (default: the last), then solves that step again for each\n"
    "value START, START+STEP, ... up to STOP of the controller's reference, each warm-started\n"
    "from the one before. START, STOP and STEP take units: --vary crane.slew=0deg:345deg:15deg.\n"
    "--json prints {\"vary\": {\"name\", \"values\"}, \"points\": [<step result as in solve>]}\n"
    "with values in SI. --report DIR also writes a report folder: the base reactions plotted\n"
    "against the value, snapshots of the first, middle and last points, a table of every\n"
    "point with its checks, results.json (written whole or not at all, into a new name, an\n"
    "empty folder or an earlier report, as 'liftplan report --out').\n"
    "Exit 1 when a check failed at a point, 3 when a point does not converge.\n";

constexpr const char* kGuiUsage =
    "usage: liftplan gui SCENE [--set PATH=VALUE]... [--script FILE]\n"
    "\n"
    "Opens the scene in a window (GLFW and Dear ImGui): the report's 3D view (drag to orbit,\n"
    "right-drag to pan, wheel to zoom; isometric, side, plan and follow-hook presets), a slider\n"
    "for every controller in the scene's units, the equilibrium re-solved from the last one as a\n"
    "slider moves, every limit check live (failing rows and bodies red, utilisation bars), the\n"
    "hook loads, rope tensions and base reactions. When no equilibrium is found the window says\n"
    "why and keeps the last one. The plan is a list: click a step to see its end; add the\n"
    "current references as a step, rename, move and delete steps, and save them to a new scene\n"
    "file that includes SCENE and overrides its plan (SCENE is never rewritten): 'liftplan\n"
    "solve' of that file gives the poses the window showed. The snapshot button writes the\n"
    "view as the report draws it (1280x720 PNG).\n"
    "Needs a display: without one it exits 2; run it under a virtual display with\n"
    "  xvfb-run -a liftplan gui SCENE\n"
    "  --script FILE  run the UI actions in FILE frame by frame (for tests and demonstrations;\n"
    "                 see docs/gui.md), then stay open unless it ends with 'quit'\n";

struct Options {
  std::string command;
  std::string scene;
  std::vector<Override> overrides;
  bool json = false;
  bool help = false;
  std::string vary;
  std::string step;
  std::string expect;
  std::string write_expect;
  std::string dt;           // simulate
  std::string csv;          // simulate
  std::string out;          // report
  std::string date_option;  // report --date
  std::string date;         // report: --date or SOURCE_DATE_EPOCH, YYYY-MM-DD, or empty
  std::string script;       // gui --script
};

// The commands this build runs, each with its help, in the order the help lists them.
struct Command {
  const char* name;
  const char* usage;
};
constexpr Command kCommands[] = {{"check", kCheckUsage},
                                 {"solve", kSolveUsage},
                                 {"sweep", kSweepUsage},
                                 {"simulate", kSimulateUsage},
                                 {"report", kReportUsage},
                                 {"gui", kGuiUsage},
                                 {"operability", kOperabilityUsage},
                                 {"merge", kMergeUsage}};

const Command* FindCommand(const std::string& name) {
  for (const Command& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

// "check, solve, sweep, simulate, report" (last_separator ", ") or "... simulate or report".
std::string CommandList(const char* last_separator) {
  std::string list;
  const size_t n = sizeof kCommands / sizeof kCommands[0];
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) list += i + 1 == n ? last_separator : ", ";
    list += kCommands[i].name;
  }
  return list;
}

int ParseArgs(const std::vector<std::string>& args, Options& o, std::ostream& out,
              std::ostream& err) {
  if (args.empty()) {
    err << kUsage;
    return kExitBadInput;
  }
  if (args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    out << kUsage;
    return -1;
  }
  if (args[0] == "--version") {
    out << "liftplan " << kVersion << " (scene format " << kSceneFormatVersion << ")\n";
    return -1;
  }
  o.command = args[0];
  if (FindCommand(o.command) == nullptr) {
    err << "liftplan: error: unknown command '" << o.command << "'; expected "
        << CommandList(" or ") << " (see 'liftplan --help')\n";
    return kExitBadInput;
  }
  const auto value_of = [&](size_t& i, const std::string& a, const std::string& name,
                            std::string& value) {
    if (a == name) {
      if (i + 1 >= args.size()) {
        err << "liftplan: error: " << name << ": expected a value after it, found the end of the "
            << "command line\n";
        return false;
      }
      value = args[++i];
    } else {
      value = a.substr(name.size() + 1);
    }
    return true;
  };
  const auto is_option = [](const std::string& a, const std::string& name) {
    return a == name || a.rfind(name + "=", 0) == 0;
  };
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--json" && o.command != "gui") {
      o.json = true;
    } else if (is_option(a, "--set")) {
      if (!value_of(i, a, "--set", value)) return kExitBadInput;
      o.overrides.push_back(Override{value});
    } else if (o.command == "sweep" && is_option(a, "--vary")) {
      if (!value_of(i, a, "--vary", value)) return kExitBadInput;
      if (!o.vary.empty()) {
        err << "liftplan: error: sweep: expected one --vary, got a second: '" << value << "'\n";
        return kExitBadInput;
      }
      o.vary = value;
    } else if (o.command == "sweep" && is_option(a, "--step")) {
      if (!value_of(i, a, "--step", o.step)) return kExitBadInput;
    } else if (o.command == "sweep" && is_option(a, "--report")) {
      if (!value_of(i, a, "--report", o.out)) return kExitBadInput;
    } else if (o.command == "report" && is_option(a, "--out")) {
      if (!value_of(i, a, "--out", o.out)) return kExitBadInput;
    } else if (o.command == "report" && is_option(a, "--date")) {
      if (!value_of(i, a, "--date", o.date_option)) return kExitBadInput;
    } else if (o.command == "simulate" && is_option(a, "--dt")) {
      if (!value_of(i, a, "--dt", o.dt)) return kExitBadInput;
    } else if (o.command == "simulate" && is_option(a, "--csv")) {
      if (!value_of(i, a, "--csv", o.csv)) return kExitBadInput;
    } else if (o.command == "gui" && is_option(a, "--script")) {
      if (!value_of(i, a, "--script", o.script)) return kExitBadInput;
    } else if (o.command == "solve" && is_option(a, "--expect")) {
      if (!value_of(i, a, "--expect", o.expect)) return kExitBadInput;
    } else if (o.command == "solve" && is_option(a, "--write-expect")) {
      if (!value_of(i, a, "--write-expect", o.write_expect)) return kExitBadInput;
    } else if (!a.empty() && a[0] == '-') {
      err << "liftplan: error: " << o.command << ": unknown option '" << a << "' (see 'liftplan "
          << o.command << " --help')\n";
      return kExitBadInput;
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      err << "liftplan: error: " << o.command << ": expected one scene file, got a second: '" << a
          << "'\n";
      return kExitBadInput;
    }
  }
  if (o.help) {
    out << FindCommand(o.command)->usage;
    return -1;
  }
  if (o.scene.empty()) {
    err << "liftplan: error: " << o.command << ": expected a scene file (see 'liftplan "
        << o.command << " --help')\n";
    return kExitBadInput;
  }
  if (!o.expect.empty() && !o.write_expect.empty()) {
    err << "liftplan: error: solve: expected --expect or --write-expect, not both\n";
    return kExitBadInput;
  }
  if (o.command == "report" && o.out.empty()) {
    err << "liftplan: error: report: expected --out DIR\n";
    return kExitBadInput;
  }
  if (o.command == "report") {
    std::string error;
    if (!ResolveReportDate(o.date_option, std::getenv("SOURCE_DATE_EPOCH"), o.date, error)) {
      err << "liftplan: error: report: " << error << "\n";
      return kExitBadInput;
    }
  }
  if (o.command == "sweep" && o.vary.empty()) {
    err << "liftplan: error: sweep: expected --vary CONTROLLER=START:STOP:STEP\n";
    return kExitBadInput;
  }
  return 0;
}

// Drawing meshes are read by the renderer, which only `report` runs; a file that exists but
// does not load is bad input all the same, refused by every command where it is named.
void CheckMeshes(const SceneModel& model, Diagnostics& diagnostics) {
  std::map<std::string, std::string> errors;  // by path: "" when it loads
  const auto check = [&](const std::string& path, const SourceLoc& loc, const std::string& what) {
    if (path.empty()) return;
    auto it = errors.find(path);
    if (it == errors.end()) {
      TriangleMesh mesh;
      std::string error;
      LoadMeshFile(path, mesh, error);
      it = errors.emplace(path, error).first;
    }
    if (!it->second.empty()) diagnostics.Error(loc, what + ": mesh: " + it->second);
  };
  check(model.vessel.mesh, model.vessel.mesh_loc, "vessel");
  for (const Body& b : model.bodies) {
    check(b.mesh, b.mesh_loc, std::string(BodyRoleName(b.role)) + " '" + b.name + "'");
  }
}

std::optional<SceneModel> Compile(const Options& o, std::ostream& err) {
  Diagnostics diagnostics;
  std::optional<SceneModel> model = CompileScene(o.scene, o.overrides, diagnostics);
  if (model) {
    CheckMeshes(*model, diagnostics);
    CheckEnvironment(*model, diagnostics);  // the RAO file, read as simulate reads it
    if (diagnostics.HasErrors()) model.reset();
  }
  if (!model) {
    err << diagnostics.Format();
    const size_t n = diagnostics.errors().size();
    err << n << (n == 1 ? " error" : " errors") << "; nothing was written\n";
  }
  return model;
}

void ReportFailure(const StepResult& step, std::ostream& err) {
  err << "liftplan: error: " << NoEquilibriumText(step) << "\n";
}

int Solve(const SceneModel& model, const Options& o, std::ostream& out, std::ostream& err) {
  if (model.plan.empty()) {
    err << "liftplan: error: solve: the scene has no plan steps to solve\n";
    return kExitBadInput;
  }
  StaticPlan plan(model);
  std::vector<StepResult> steps;
  try {
    steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  } catch (const std::invalid_argument& e) {
    err << "liftplan: error: solve: " << e.what() << "\n";
    return kExitBadInput;
  }
  const bool converged = steps.size() == model.plan.size() && steps.back().statics.converged;
  if (o.json) {
    JsonWriter w;
    w.BeginObject().Key("steps").BeginArray();
    for (const StepResult& s : steps) WriteStepJson(model, s, w);
    w.EndArray().EndObject();
    out << w.str() << "\n";
  } else {
    out << "scene " << model.file << (model.name.empty() ? "" : ": " + model.name) << "\n\n";
    for (size_t i = 0; i < steps.size(); ++i)
      out << StepText(model, static_cast<int>(i), steps[i]) << "\n";
  }
  if (!converged) {
    ReportFailure(steps.back(), err);
    return kExitNotConverged;
  }
  int code = kExitOk;
  if (!o.write_expect.empty()) {
    std::string error;
    if (!WriteOutputFile(o.write_expect, ExpectationJson(model, steps), error)) {
      err << "liftplan: error: solve: --write-expect " << o.write_expect << ": " << error << "\n";
      return kExitBadInput;
    }
  }
  if (!o.expect.empty()) {
    std::string error;
    const std::vector<std::string> diff = CompareWithExpectation(model, steps, o.expect, error);
    if (!error.empty()) {
      err << error << "\n";
      return kExitBadInput;
    }
    for (const std::string& line : diff)
      err << "liftplan: differs from " << o.expect << ": " << line << "\n";
    if (!diff.empty()) code = kExitCheckFailed;
  }
  if (ReportFailedChecks(steps, err)) code = kExitCheckFailed;
  return code;
}

bool ParseVary(const SceneModel& model, const std::string& text, int& controller,
               std::vector<double>& values, std::ostream& err) {
  const size_t eq = text.find('=');
  const auto fail = [&](const std::string& why) {
    err << "liftplan: error: --vary " << text << ": " << why << "\n";
    return false;
  };
  if (eq == std::string::npos) return fail("expected CONTROLLER=START:STOP:STEP");
  const std::string name = text.substr(0, eq);
  controller = model.FindController(name);
  if (controller < 0) {
    std::string known;
    for (const Controller& c : model.controllers) known += (known.empty() ? "" : ", ") + c.name;
    return fail("unknown controller '" + name + "'; known: " + known);
  }
  const Dimension d = IsAngleController(model, controller) ? Dimension::kAngle : Dimension::kLength;
  std::vector<std::string> parts;
  std::string rest = text.substr(eq + 1);
  for (size_t start = 0;;) {
    const size_t colon = rest.find(':', start);
    parts.push_back(
        rest.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 3)
    return fail("expected START:STOP:STEP, got " + std::to_string(parts.size()) + " parts");
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const QuantityResult q = ParseQuantity(parts[i], d);
    if (!q.ok) return fail(q.error);
    v[i] = q.value;
  }
  if (!(v[2] > 0.0)) return fail("expected a positive STEP, got '" + parts[2] + "'");
  if (v[1] < v[0]) return fail("expected STOP at or above START");
  const double count = std::floor((v[1] - v[0]) / v[2] * (1.0 + 1e-12) + 1e-9);
  if (count > 100000) return fail("expected at most 100001 points");
  values.clear();
  for (int i = 0; i <= static_cast<int>(count); ++i) values.push_back(v[0] + i * v[2]);
  return true;
}

int Sweep(const SceneModel& model, const Options& o, std::ostream& out, std::ostream& err) {
  if (model.plan.empty()) {
    err << "liftplan: error: sweep: the scene has no plan steps\n";
    return kExitBadInput;
  }
  int controller = -1;
  std::vector<double> values;
  if (!ParseVary(model, o.vary, controller, values, err)) return kExitBadInput;
  int last = static_cast<int>(model.plan.size()) - 1;
  if (!o.step.empty()) {
    last = -1;
    for (size_t i = 0; i < model.plan.size(); ++i) {
      if (model.plan[i].name == o.step) last = static_cast<int>(i);
    }
    if (last < 0) {
      err << "liftplan: error: --step: the plan has no step '" << o.step << "'\n";
      return kExitBadInput;
    }
  }
  StaticPlan plan(model);
  std::vector<StepResult> points;
  try {
    const std::vector<StepResult> before = plan.Run(last);
    if (static_cast<int>(before.size()) != last + 1 || !before.back().statics.converged) {
      ReportFailure(before.back(), err);
      return kExitNotConverged;
    }
    // A point that fails is marked and the sweep goes on from the last good point.
    for (double v : values) points.push_back(plan.SolveWith({controller, v}));
  } catch (const std::invalid_argument& e) {
    err << "liftplan: error: sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<size_t> failed;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].statics.converged) failed.push_back(i);
  }
  if (!o.out.empty() && failed.empty()) {
    const int code =
        WriteSweepReport(model, controller, model.plan[last].name, values, points, o.out, err, err);
    if (code != kExitOk) return code;
  }
  if (o.json) {
    out << SweepJson(model, controller, values, points);
  } else {
    for (size_t i = 0; i < points.size(); ++i) {
      out << model.controllers[controller].name << " = " << values[i] << " (SI)\n"
          << StepText(model, last, points[i]) << "\n";
    }
  }
  for (size_t i : failed) {
    err << "liftplan: error: sweep point " << i + 1 << " of " << points.size() << " ("
        << model.controllers[controller].name << " = " << values[i]
        << " SI): no equilibrium: " << points[i].statics.failure << "\n";
  }
  if (!failed.empty()) {
    err << "liftplan: error: sweep: " << failed.size() << " of " << points.size()
        << " points found no equilibrium" << (o.out.empty() ? "" : "; no report was written")
        << "\n";
    return kExitNotConverged;
  }
  return ReportFailedChecks(points, err) ? kExitCheckFailed : kExitOk;
}

int Simulate(const SceneModel& model, const Options& o, std::ostream& out, std::ostream& err) {
  SimulateOptions options;
  if (!o.dt.empty()) {
    const QuantityResult q = ParseQuantity(o.dt, Dimension::kTime);
    if (!q.ok || !(q.value > 0.0)) {
      err << "liftplan: error: --dt " << o.dt << ": "
          << (q.ok ? "expected a positive time step such as '0.01 s'" : q.error) << "\n";
      return kExitBadInput;
    }
    options.dt_sec = q.value;
  }
  if (o.json && IsStandardOutput(o.csv)) {
    err << "liftplan: error: simulate: --json and --csv " << o.csv
        << " would both write to standard output; give --csv a file\n";
    return kExitBadInput;
  }
  options.csv_path = o.csv;
  options.json = o.json;
  return RunSimulate(model, options, out, err);
}

}  // namespace

int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  // operability and merge parse their own options (planner/operability_cli.h).
  if (!args.empty() && (args[0] == "operability" || args[0] == "merge"))
    return RunOperabilityCommand(args, out, err);
  Options o;
  const int parsed = ParseArgs(args, o, out, err);
  if (parsed == -1) return kExitOk;
  if (parsed != 0) return parsed;
  std::optional<SceneModel> model = Compile(o, err);
  if (!model) return kExitBadInput;
  if (o.command == "solve") return Solve(*model, o, out, err);
  if (o.command == "sweep") return Sweep(*model, o, out, err);
  if (o.command == "simulate") return Simulate(*model, o, out, err);
  if (o.command == "gui") {
    GuiWindowOptions window;
    window.script = o.script;
    return RunGui(o.scene, o.overrides, window, out, err);
  }
  if (o.command == "report") {
    std::string results_json;
    const int code = WriteReport(*model, o.out, err, err, o.json ? &results_json : nullptr,
                                 ReportOptions{o.overrides, o.date});
    out << results_json;
    return code;
  }
  out << (o.json ? CheckSummaryJson(*model) : CheckSummaryText(*model));
  return kExitOk;
}

}  // namespace liftplan
