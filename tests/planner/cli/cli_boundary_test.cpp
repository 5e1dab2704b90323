// The runtime boundary of the command line: one Outcome turns what a run reports into its
// messages and its exit code; one command table gives the names, options and help; `check`
// refuses what any command would refuse.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planner/base/outcome.h"
#include "planner/cli/cli.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/";
const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";
const std::string kE4 = kScenes + "e4_simple_crane.yaml";

// How often `needle` occurs in `text`.
int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// --- The Outcome itself ------------------------------------------------------------------

TEST(Outcome, EachFaultGivesItsExitCode) {
  EXPECT_EQ(ExitCodeOf(Fault::kCheckFailed), kExitCheckFailed);
  EXPECT_EQ(ExitCodeOf(Fault::kBadInput), kExitBadInput);
  EXPECT_EQ(ExitCodeOf(Fault::kNoEquilibrium), kExitNotConverged);
  EXPECT_EQ(ExitCodeOf(Fault::kIo), kExitBadInput);
  for (Fault f : {Fault::kCheckFailed, Fault::kBadInput, Fault::kNoEquilibrium, Fault::kIo}) {
    std::ostringstream err;
    Outcome outcome(err);
    outcome.Error(f, "what happened");
    EXPECT_EQ(outcome.ExitCode(), ExitCodeOf(f));
    EXPECT_EQ(err.str(), "liftplan: error: what happened\n");
  }
}

TEST(Outcome, NothingReportedIsExit0AndWritesNothing) {
  std::ostringstream err;
  Outcome outcome(err);
  EXPECT_EQ(outcome.ExitCode(), kExitOk);
  EXPECT_FALSE(outcome.Failed());
  outcome.Record(kExitOk);
  EXPECT_EQ(outcome.ExitCode(), kExitOk);
  EXPECT_EQ(err.str(), "");
}

TEST(Outcome, TheFirstFaultThatStopsTheRunDecidesOverFailedChecks) {
  std::ostringstream err;
  Outcome outcome(err);
  outcome.CheckFailed("step 'lift': load_chart crane.hook: 120 %");
  outcome.Differs("expect.json", "step 'lift': hook crane.hook moved 5 mm");
  EXPECT_EQ(outcome.ExitCode(), kExitCheckFailed);
  EXPECT_FALSE(outcome.Stopped());
  outcome.Error(Fault::kIo, "report: disk full; nothing was written");
  outcome.Error(Fault::kNoEquilibrium, "a later fault");
  EXPECT_EQ(outcome.ExitCode(), kExitBadInput);
  EXPECT_TRUE(outcome.Stopped());
  EXPECT_EQ(err.str(),
            "liftplan: check failed: step 'lift': load_chart crane.hook: 120 %\n"
            "liftplan: differs from expect.json: step 'lift': hook crane.hook moved 5 mm\n"
            "liftplan: error: report: disk full; nothing was written\n"
            "liftplan: error: a later fault\n");
}

TEST(Outcome, ASubRunsExitCodeIsRecordedLikeItsFault) {
  for (int code : {kExitBadInput, kExitNotConverged}) {
    std::ostringstream err;
    Outcome outcome(err);
    outcome.Record(kExitCheckFailed);
    outcome.Record(code);
    outcome.Record(kExitCheckFailed);
    EXPECT_EQ(outcome.ExitCode(), code);
    EXPECT_EQ(err.str(), "");
  }
}

TEST(Outcome, ScenesDiagnosticsAreCountedAndRefused) {
  Diagnostics d;
  d.Error({"scene.yaml", 3, 7}, "mass: expected a positive mass, got '-3'");
  d.Error({"scene.yaml", 9, 1}, "hook 'h': parent: unknown body 'x'");
  std::ostringstream err;
  Outcome outcome(err);
  outcome.Refuse(d);
  EXPECT_EQ(outcome.ExitCode(), kExitBadInput);
  EXPECT_EQ(err.str(),
            "scene.yaml:3:7: error: mass: expected a positive mass, got '-3'\n"
            "scene.yaml:9:1: error: hook 'h': parent: unknown body 'x'\n"
            "2 errors; nothing was written\n");
  Diagnostics one;
  one.Error({"a.yaml", 1, 1}, "x");
  std::ostringstream err1;
  Outcome single(err1);
  single.Refuse(one);
  EXPECT_EQ(err1.str(), "a.yaml:1:1: error: x\n1 error; nothing was written\n");
}

TEST(Outcome, AWarningIsWrittenOnceInTheOneFormatAndChangesNoExitCode) {
  std::ostringstream err;
  Outcome outcome(err);
  outcome.Warning("the scene has no plan steps");
  outcome.Warning("the scene has no plan steps");
  outcome.Warning("another");
  EXPECT_EQ(outcome.ExitCode(), kExitOk);
  EXPECT_FALSE(outcome.Failed());
  EXPECT_EQ(err.str(),
            "liftplan: warning: the scene has no plan steps\nliftplan: warning: another\n");
}

TEST(Outcome, ALineWithItsOwnPlaceIsWrittenAsItIs) {
  std::ostringstream err;
  Outcome outcome(err);
  outcome.ErrorLine(Fault::kBadInput, "script.txt:4: error: click: no such button");
  EXPECT_EQ(err.str(), "script.txt:4: error: click: no such button\n");
  EXPECT_EQ(outcome.ExitCode(), kExitBadInput);
}

// --- Every exit code of the command line, through the one Outcome -------------------------

TEST(CliBoundary, Exit0WritesNoMessage) {
  const CliRun r = Cli({"solve", kE4});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(CliBoundary, Exit1IsAFailedCheckAndTheResultsStillPrint) {
  const CliRun r = Cli({"solve", kScenes + "fpso_crane.yaml", "--set", "loads.payload.mass=40t"});
  EXPECT_EQ(r.code, kExitCheckFailed) << r.err;
  EXPECT_NE(r.out, "");
  // Every line of stderr is a failed check: no error line decides the code.
  std::istringstream lines(r.err);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n)
    EXPECT_THAT(line, StartsWith("liftplan: check failed: step '")) << line;
  EXPECT_GE(n, 1);
}

TEST(CliBoundary, Exit2IsBadInputWithOneErrorLine) {
  const CliRun r = Cli({"solve", kE4, "--expect", "a.json", "--write-expect", "b.json"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err, "liftplan: error: solve: expected --expect or --write-expect, not both\n");
  EXPECT_EQ(r.out, "");
}

TEST(CliBoundary, Exit3IsNoEquilibriumNamedOnce) {
  const CliRun r = Cli({"solve", kData + "statics/statics_unheld_until_attached.yaml"});
  EXPECT_EQ(r.code, kExitNotConverged) << r.err;
  EXPECT_EQ(Count(r.err, "liftplan: error: "), 1) << r.err;
  EXPECT_THAT(r.err, StartsWith("liftplan: error: "));
  EXPECT_THAT(r.err, HasSubstr("step 'before-slinging'"));
}

TEST(CliBoundary, AnOutputThatCannotBeWrittenIsExit2AndNamesTheFile) {
  TempFolder tmp("liftplan_boundary");
  const std::string file = (tmp.path() / "no_such_folder" / "expect.json").string();
  const CliRun r = Cli({"solve", kE4, "--write-expect", file});
  EXPECT_EQ(r.code, kExitBadInput) << r.err;
  EXPECT_THAT(r.err, StartsWith("liftplan: error: solve: --write-expect " + file + ": "));
  EXPECT_EQ(Count(r.err, "\n"), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file));

  const std::string csv = (tmp.path() / "no_such_folder" / "run.csv").string();
  const CliRun s = Cli({"simulate", kE4, "--csv", csv});
  EXPECT_EQ(s.code, kExitBadInput) << s.err;
  EXPECT_THAT(s.err, StartsWith("liftplan: error: simulate: --csv " + csv + ": "));
  EXPECT_EQ(s.out, "");
}

// --- The command table ---------------------------------------------------------------------

const std::vector<std::string> kAllCommands = {"check",  "solve", "sweep",       "simulate",
                                               "report", "gui",   "operability", "merge"};

TEST(CliBoundary, EveryCommandHasItsHelpAndIsListedInTheHelp) {
  const CliRun all = Cli({"--help"});
  EXPECT_EQ(all.code, kExitOk);
  EXPECT_EQ(all.err, "");
  size_t last = 0;
  for (const std::string& c : kAllCommands) {
    const CliRun r = Cli({c, "--help"});
    EXPECT_EQ(r.code, kExitOk) << c;
    EXPECT_EQ(r.err, "") << c;
    EXPECT_THAT(r.out, StartsWith("usage: liftplan " + c + " ")) << c;
    // Listed in the order of the table.
    const size_t at = all.out.find("\n  " + c + " ");
    EXPECT_NE(at, std::string::npos) << c;
    EXPECT_GT(at, last) << c;
    last = at;
  }
  // With no arguments the same help goes to stderr, and that is bad input.
  const CliRun none = Cli({});
  EXPECT_EQ(none.code, kExitBadInput);
  EXPECT_EQ(none.err, all.out);
  EXPECT_EQ(none.out, "");
}

TEST(CliBoundary, AnUnknownCommandNamesEveryCommandOfTheTable) {
  const CliRun r = Cli({"solv", kE4});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err,
            "liftplan: error: unknown command 'solv'; expected check, solve, sweep, simulate, "
            "report, gui, operability or merge (see 'liftplan --help')\n");
  EXPECT_EQ(r.out, "");
}

TEST(CliBoundary, EveryCommandRefusesAnUnknownOptionAndPointsAtItsHelp) {
  for (const std::string& c : kAllCommands) {
    const CliRun r = Cli({c, kE4, "--frobnicate"});
    EXPECT_EQ(r.code, kExitBadInput) << c;
    EXPECT_EQ(r.err, "liftplan: error: " + c + ": unknown option '--frobnicate' (see 'liftplan " +
                         c + " --help')\n")
        << c;
    EXPECT_EQ(r.out, "") << c;
  }
}

TEST(CliBoundary, AnOptionOfOneCommandIsUnknownToAnother) {
  // Each row of the table carries its own options: --out is report's, --dt simulate's.
  const CliRun r = Cli({"solve", kE4, "--out", "dir"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err,
            "liftplan: error: solve: unknown option '--out' (see 'liftplan solve --help')\n");
  const CliRun g = Cli({"gui", kE4, "--json"});
  EXPECT_EQ(g.code, kExitBadInput);
  EXPECT_EQ(g.err, "liftplan: error: gui: unknown option '--json' (see 'liftplan gui --help')\n");
}

TEST(CliBoundary, ARequiredOptionAndAOnceOnlyOptionAreRefusedFromTheTable) {
  const CliRun report = Cli({"report", kE4});
  EXPECT_EQ(report.code, kExitBadInput);
  EXPECT_EQ(report.err, "liftplan: error: report: expected --out DIR\n");
  const CliRun sweep = Cli({"sweep", kE4});
  EXPECT_EQ(sweep.code, kExitBadInput);
  EXPECT_EQ(sweep.err, "liftplan: error: sweep: expected --vary CONTROLLER=START:STOP:STEP\n");
  const CliRun twice =
      Cli({"sweep", kE4, "--vary", "crane.slew=0deg:10deg:5deg", "--vary=crane.luff=1:2:1"});
  EXPECT_EQ(twice.code, kExitBadInput);
  EXPECT_EQ(twice.err,
            "liftplan: error: sweep: expected one --vary, got a second: 'crane.luff=1:2:1'\n");
  const CliRun dangling = Cli({"simulate", kE4, "--dt"});
  EXPECT_EQ(dangling.code, kExitBadInput);
  EXPECT_EQ(dangling.err,
            "liftplan: error: --dt: expected a value after it, found the end of the command "
            "line\n");
}

TEST(CliBoundary, OperabilityAndMergeTakeTheirOptionsFromTheTableToo) {
  const std::string fpso = kScenes + "fpso_lift_in_waves.yaml";
  TempFolder tmp("cli_table");
  const std::string out = (tmp.path() / "study").string();
  const std::vector<std::string> grid = {
      "operability", fpso,        "--hs",      "1m:2m:1m",
      "--tp",        "8s:10s:2s", "--heading", "0deg:90deg:90deg"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), extra.begin(), extra.end());
    return Cli(args);
  };
  // A required option, named by its row before the scene is compiled.
  const CliRun no_out = with({});
  EXPECT_EQ(no_out.code, kExitBadInput);
  EXPECT_EQ(no_out.err, "liftplan: error: operability: expected --out DIR\n");
  const CliRun no_tp = Cli({"operability", fpso, "--hs", "1m:2m:1m", "--out", out});
  EXPECT_EQ(no_tp.err, "liftplan: error: operability: expected --tp START:STOP:STEP\n");
  // A once-only option given twice, in the words every command uses.
  const CliRun twice = with({"--out", out, "--jobs", "2", "--jobs=3"});
  EXPECT_EQ(twice.code, kExitBadInput);
  EXPECT_EQ(twice.err, "liftplan: error: operability: expected one --jobs, got a second: '3'\n");
  // --step repeats: each one is kept, and each is checked against the plan.
  const CliRun steps = with({"--out", out, "--step", "hold", "--step=lower"});
  EXPECT_EQ(steps.code, kExitBadInput);
  EXPECT_EQ(steps.err,
            "liftplan: error: operability: --step: the plan has no step 'lower'; its steps: "
            "'hang-5deg', 'lift-15m', 'hold'\n");
  const CliRun again = with({"--out", out, "--step", "hold", "--step", "hold"});
  EXPECT_EQ(again.err, "liftplan: error: operability: --step 'hold' given twice\n");
  // merge: folders, not a scene, and its own --out once.
  const CliRun merge = Cli({"merge", "a", "b", "--out", "c", "--out", "d"});
  EXPECT_EQ(merge.code, kExitBadInput);
  EXPECT_EQ(merge.err, "liftplan: error: merge: expected one --out, got a second: 'd'\n");
  const CliRun merge_hs = Cli({"merge", "a", "--hs", "1m:2m:1m"});
  EXPECT_EQ(merge_hs.err,
            "liftplan: error: merge: unknown option '--hs' (see 'liftplan merge --help')\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBoundary, AnOptionWithAnEmptyValueIsRefusedNotTakenAsAbsent) {
  // `--jobs=` would otherwise leave the default in force, and `--step=` mean the last step.
  const CliRun sweep = Cli({"sweep", kE4, "--vary", "crane.slew=0deg:10deg:5deg", "--step="});
  EXPECT_EQ(sweep.code, kExitBadInput);
  EXPECT_EQ(sweep.err, "liftplan: error: --step: expected a value, found none\n");
  const CliRun set = Cli({"solve", kE4, "--set", ""});
  EXPECT_EQ(set.code, kExitBadInput);
  EXPECT_EQ(set.err, "liftplan: error: --set: expected a value, found none\n");
  const CliRun jobs = Cli({"operability", kE4, "--jobs="});
  EXPECT_EQ(jobs.err, "liftplan: error: --jobs: expected a value, found none\n");
}

// --- `check` refuses what any command would refuse -------------------------------------------

// A plan whose waits alone outlast the sea state's record: simulate (and report, which runs
// the plan in the sea state) stops there with exit 2, knowable from the scene, so check says so.
TEST(CliBoundary, CheckRefusesAPlanWhoseWaitsOutlastTheSeaState) {
  const std::string scene = kData + "waves/waves_regular_heave.yaml";  // wait 30 s
  const std::vector<std::string> shorter = {"--set", "environment.duration=20s"};
  std::vector<std::string> args = {"check", scene};
  args.insert(args.end(), shorter.begin(), shorter.end());
  const CliRun check = Cli(args);
  EXPECT_EQ(check.code, kExitBadInput) << check.err;
  EXPECT_EQ(check.out, "");
  EXPECT_THAT(check.err, StartsWith(scene + ":28:"));
  EXPECT_THAT(check.err,
              HasSubstr(": error: plan step 1 'hang': wait: the plan's waits add up to 30.000 s "
                        "by the end of this step, past the sea state's duration of 20.000 s "
                        "(environment.duration); simulate and report would stop there\n"
                        "1 error; nothing was written\n"));
  // What simulate says of the same scene (unchanged: it runs into the end of the record).
  args[0] = "simulate";
  const CliRun simulate = Cli(args);
  EXPECT_EQ(simulate.code, kExitBadInput) << simulate.err;
  EXPECT_THAT(simulate.err, HasSubstr("past the sea state's duration of 20.000 s"));
  // And report, which runs the plan in the sea state, writes nothing.
  TempFolder tmp("liftplan_boundary");
  const std::string dir = (tmp.path() / "report").string();
  args[0] = "report";
  args.insert(args.end(), {"--out", dir});
  const CliRun report = Cli(args);
  EXPECT_EQ(report.code, kExitBadInput) << report.err;
  EXPECT_THAT(report.err, HasSubstr("liftplan: error: report: the plan in the sea state "
                                    "(simulate) stopped; nothing was written\n"));
  EXPECT_FALSE(std::filesystem::exists(dir));
  // The record as the scene gives it (40 s) is long enough: check accepts it.
  const CliRun fine = Cli({"check", scene});
  EXPECT_EQ(fine.code, kExitOk) << fine.err;
  EXPECT_EQ(fine.err, "");
  // Without a sea state there is no record to outlast.
  const CliRun calm = Cli({"check", kE4, "--set", "plan.0.wait=100000s"});
  EXPECT_EQ(calm.code, kExitOk) << calm.err;
}

}  // namespace
}  // namespace liftplan
