// The command line: help, refusals, exit codes, JSON.
#include "planner/cli.h"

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
  const CliRun bad = Cli({"check", kE4, "--set", "loads.payload.mass=-3"});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("--set:1:20: error: load 'payload': mass: expected a positive mass such "
                         "as '75 t', got '-3'"),
            std::string::npos)
      << bad.err;
}

TEST(Cli, MissingSceneFileIsBadInput) {
  const CliRun r = Cli({"check", "no/such/scene.yaml"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("no/such/scene.yaml: error: cannot read scene file"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace liftplan
