// The command line: help, refusals, exit codes, JSON.
#include "planner/cli/cli.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kE4 = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml";

TEST(Cli, HelpDescribesEveryOptionAndTheExitCodes) {
  const CliRun r = Cli({"--help"});
  EXPECT_EQ(r.code, kExitOk);
  for (const char* word : {"check", "solve", "sweep", "--vary", "--set", "--json", "exit codes"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
  const CliRun c = Cli({"check", "--help"});
  EXPECT_EQ(c.code, kExitOk);
  EXPECT_NE(c.out.find("usage: liftplan check SCENE"), std::string::npos);
}

TEST(Cli, UnknownCommandAndOptionAreBadInput) {
  EXPECT_EQ(Cli({"chek", kE4}).code, kExitBadInput);
  const CliRun r = Cli({"check", kE4, "--dt", "0.01"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("unknown option '--dt'"), std::string::npos) << r.err;
  EXPECT_EQ(Cli({"check"}).code, kExitBadInput);
  EXPECT_EQ(Cli({"check", kE4, "--set"}).code, kExitBadInput);
  EXPECT_EQ(Cli({}).code, kExitBadInput);
}

TEST(Cli, CheckPrintsTheModel) {
  const CliRun r = Cli({"check", kE4});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_TRUE(r.err.empty());
  EXPECT_NE(r.out.find("bodies 5 (3 crane parts, 1 hook, 1 load, 0 rigging)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("winch crane.hoist_winch -> sheave crane.jib.tip -> thimble "
                       "crane.main_hook.top"),
            std::string::npos);
  EXPECT_NE(r.out.find("1. lift: crane.luff = 45.0 deg"), std::string::npos);
}

TEST(Cli, CheckJsonCountsAndSetOverrides) {
  const CliRun r = Cli({"check", kE4, "--json", "--set", "loads.payload.mass=100t"});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("\"bodies\": 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"dof_free\": 9"), std::string::npos);
  const CliRun bad = Cli({"check", kE4, "--set", "loads.payload.mass=-3t"});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("--set:1:20: error: load 'payload': mass: expected a positive mass such "
                         "as '75 t', got '-3t'"),
            std::string::npos)
      << bad.err;
  // A mass without its unit would be kilograms: 60 kg instead of the 60 t meant.
  const CliRun bare = Cli({"solve", kE4, "--set", "loads.payload.mass=60"});
  EXPECT_EQ(bare.code, kExitBadInput);
  EXPECT_TRUE(bare.out.empty());
  EXPECT_NE(bare.err.find("--set:1:20: error: load 'payload': mass: expected a mass with its unit, "
                          "got '60' with none; did you mean '60 t' or '60 kg'?"),
            std::string::npos)
      << bare.err;
}

// A sweep's range and a time step are dimensional too: '0:90:15' for a slew would be radians.
TEST(Cli, SweepRangesAndTimeStepsNeedTheirUnits) {
  const CliRun sweep = Cli({"sweep", kE4, "--vary", "crane.slew=0:90:15"});
  EXPECT_EQ(sweep.code, kExitBadInput);
  EXPECT_TRUE(sweep.out.empty());
  EXPECT_NE(sweep.err.find("--vary crane.slew=0:90:15: expected an angle with its unit, got '90' "
                           "with none; did you mean '90 deg' or '90 rad'?"),
            std::string::npos)
      << sweep.err;
  const CliRun dt = Cli({"simulate", kE4, "--dt", "0.01"});
  EXPECT_EQ(dt.code, kExitBadInput);
  EXPECT_NE(dt.err.find("--dt 0.01: expected a time with its unit, got '0.01' with none; did you "
                        "mean '0.01 s'?"),
            std::string::npos)
      << dt.err;
}

// A load chart starts at a radius of zero or more: a negative radius is no radius at all.
TEST(Cli, ALoadChartWithANegativeRadiusIsRefused) {
  const std::string fpso = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/fpso_crane.yaml";
  const CliRun r =
      Cli({"check", fpso, "--set", "cranes.crane.load_charts.hook.radius=[-1 m, 17 m, 45 m]"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("--set:1:38: error: crane 'crane', load chart 'hook': radius: expected a "
                       "radius of zero or more, got '-1 m'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(
      Cli({"check", fpso, "--set", "cranes.crane.load_charts.hook.radius=[0 m, 17 m, 45 m]"}).code,
      kExitOk);
}

TEST(Cli, MissingSceneFileIsBadInput) {
  const CliRun r = Cli({"check", "no/such/scene.yaml"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("no/such/scene.yaml: error: cannot read scene file"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace liftplan
