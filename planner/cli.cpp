#include "cli.h"

#include <optional>

#include "compile/compiler.h"
#include "summary.h"

namespace liftplan {
namespace {

constexpr const char* kUsage =
    "usage: liftplan COMMAND SCENE [options]\n"
    "\n"
    "liftplan plans lifts with ship and offshore cranes from a YAML scene file.\n"
    "\n"
    "commands:\n"
    "  check SCENE     validate the scene and print a summary of the model\n"
    "\n"
    "Planned, refused until they work: solve, simulate, sweep, report, gui.\n"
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

struct Options {
  std::string command;
  std::string scene;
  std::vector<Override> overrides;
  bool json = false;
  bool help = false;
};

bool IsPlanned(const std::string& c) {
  return c == "solve" || c == "simulate" || c == "sweep" || c == "report" || c == "gui";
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
    out << "liftplan 0.1.0 (scene format " << kSceneFormatVersion << ")\n";
    return -1;
  }
  o.command = args[0];
  if (o.command != "check") {
    if (IsPlanned(o.command)) {
      err << "liftplan: error: '" << o.command
          << "' is not available in this build yet; available: check\n";
    } else {
      err << "liftplan: error: unknown command '" << o.command
          << "'; expected check (see 'liftplan --help')\n";
    }
    return kExitBadInput;
  }
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--set" || a.rfind("--set=", 0) == 0) {
      if (a == "--set") {
        if (i + 1 >= args.size()) {
          err << "liftplan: error: --set: expected PATH=VALUE after it, found the end of the "
                 "command line\n";
          return kExitBadInput;
        }
        o.overrides.push_back(Override{args[++i]});
      } else {
        o.overrides.push_back(Override{a.substr(6)});
      }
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
    out << kCheckUsage;
    return -1;
  }
  if (o.scene.empty()) {
    err << "liftplan: error: " << o.command << ": expected a scene file (see 'liftplan "
        << o.command << " --help')\n";
    return kExitBadInput;
  }
  return 0;
}

}  // namespace

int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Options o;
  const int parsed = ParseArgs(args, o, out, err);
  if (parsed == -1) return kExitOk;
  if (parsed != 0) return parsed;

  Diagnostics diagnostics;
  std::optional<SceneModel> model = CompileScene(o.scene, o.overrides, diagnostics);
  if (!model) {
    err << diagnostics.Format();
    const size_t n = diagnostics.errors().size();
    err << n << (n == 1 ? " error" : " errors") << "; nothing was written\n";
    return kExitBadInput;
  }
  out << (o.json ? CheckSummaryJson(*model) : CheckSummaryText(*model));
  return kExitOk;
}

}  // namespace liftplan
