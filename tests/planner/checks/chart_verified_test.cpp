// A loaded hook without a load chart: its capacity is not verified, and the plan is NOT
// VERIFIED (exit 1) unless the crane's load_chart_waiver says why none is needed; a check that
// fails governs over one that could not be made (planner/checks/checks.h CheckResult::verified).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/model/kinematics.h"
#include "planner/checks/checks.h"
#include "planner/report/report_data.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

// The E4 scene as shipped, and a copy of it without the crane's waiver (in a temporary folder,
// its mesh paths made absolute): a 160 t lift on a hook that has no load chart.
class ChartVerified : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string text = ReadFile(kScenes + "/e4_simple_crane.yaml");
    const size_t at = text.find("    load_chart_waiver:");
    ASSERT_NE(at, std::string::npos);
    const size_t end = text.find('\n', at);
    text = text.substr(0, at) + text.substr(end + 1);
    for (size_t p = text.find("../assets/"); p != std::string::npos;
         p = text.find("../assets/", p)) {
      text.replace(p, 3, std::string(LIFTPLAN_SOURCE_DIR) + "/");
    }
    unwaived_ = tmp_.path() / "e4_unwaived.yaml";
    std::ofstream(unwaived_) << text;
  }
  TempFolder tmp_{"liftplan_chart_verified"};
  fs::path unwaived_;
};

const CheckResult* Find(const std::vector<CheckResult>& checks, const std::string& kind,
                        const std::string& subject) {
  for (const CheckResult& c : checks) {
    if (c.kind == kind && c.subject == subject) return &c;
  }
  return nullptr;
}

// The last step's load_chart check of crane.main_hook in `solve --json`'s output.
YAML::Node ChartJson(const std::string& json) {
  const YAML::Node root = YAML::Load(json);
  const YAML::Node steps = root["steps"];
  for (const YAML::Node& c : steps[steps.size() - 1]["checks"]) {
    if (c["kind"].as<std::string>() == "load_chart" &&
        c["subject"].as<std::string>() == "crane.main_hook")
      return c;
  }
  return YAML::Node();
}

TEST_F(ChartVerified, ALoadedHookWithoutAChartIsNotVerifiedAndThePlanIsNotGo) {
  const CliRun r = Cli({"solve", unwaived_.string()});
  EXPECT_EQ(r.code, kExitCheckFailed) << r.err;
  EXPECT_NE(r.err.find("liftplan: not verified: step 'lift': load_chart crane.main_hook: dynamic "
                       "hook load 210 t (160 t x 1.050 contingency x DAF 1.25)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("check failed"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("  N/V   load_chart     crane.main_hook"), std::string::npos) << r.out;

  const YAML::Node chart = ChartJson(Cli({"solve", unwaived_.string(), "--json"}).out);
  ASSERT_TRUE(chart.IsMap());
  EXPECT_FALSE(chart["ok"].as<bool>());
  EXPECT_FALSE(chart["verified"].as<bool>());

  // The report says NOT VERIFIED, not GO and not NO-GO.
  const CliRun rep = Cli({"report", unwaived_.string(), "--out", (tmp_.path() / "r").string()});
  EXPECT_EQ(rep.code, kExitCheckFailed) << rep.err;
  const std::string html = ReadFile(tmp_.path() / "r" / "index.html");
  EXPECT_NE(html.find("<div id=\"banner\" class=\"banner unverified\"><span class=\"verdict\">NOT "
                      "VERIFIED</span> unverified check load_chart of crane.main_hook"),
            std::string::npos);
}

TEST_F(ChartVerified, TheCranesWaiverAcceptsItAndTheReportStatesTheReason) {
  const CliRun r = Cli({"solve", kScenes + "/e4_simple_crane.yaml", "--json"});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  const YAML::Node chart = ChartJson(r.out);
  ASSERT_TRUE(chart.IsMap());
  EXPECT_TRUE(chart["ok"].as<bool>());
  EXPECT_FALSE(chart["verified"].as<bool>());
  EXPECT_NE(chart["text"].as<std::string>().find(
                "capacity accepted by the crane's load_chart_waiver: E4 paper case"),
            std::string::npos);

  const SceneModel m = Compile(kScenes + "/e4_simple_crane.yaml");
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
  EXPECT_TRUE(FindGoverning(steps).go);
  const std::vector<BasisRow> basis = DesignBasis(m, steps);
  bool listed = false;
  for (const BasisRow& row : basis) {
    if (row.item != "Capacity without a load chart, crane crane") continue;
    listed = true;
    EXPECT_EQ(row.value,
              "waived for crane.main_hook: E4 paper case (OMAE2014-23499 Annex A): no "
              "chart given; rope MBL only");
  }
  EXPECT_TRUE(listed);
}

// A failed check makes it NO-GO whatever could not be checked beside it.
TEST_F(ChartVerified, AFailedCheckGovernsOverOneThatCouldNotBeMade) {
  const CliRun r = Cli({"solve", unwaived_.string(), "--set", "cranes.crane.ropes.hoist.mbl=5 MN"});
  EXPECT_EQ(r.code, kExitCheckFailed);
  EXPECT_NE(r.err.find("liftplan: check failed: step 'lift': rope_mbl crane.hoist"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("liftplan: not verified: step 'lift': load_chart crane.main_hook"),
            std::string::npos);

  const SceneModel m = Compile(unwaived_.string(), {"cranes.crane.ropes.hoist.mbl=5 MN"});
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
  const Governing g = FindGoverning(steps);
  EXPECT_FALSE(g.go);
  EXPECT_FALSE(g.not_verified);
  EXPECT_EQ(g.kind, "rope_mbl");
  EXPECT_EQ(GoverningSentence(steps, g).rfind("NO-GO: failed check rope_mbl of crane.hoist", 0),
            0u);
}

// The verdict of checks that passed, failed and could not be made, one step each.
TEST(ChartVerdict, NotVerifiedOnlyWhenEveryCheckThatIsNotOkCouldNotBeMade) {
  const auto step = [](std::vector<CheckResult> checks) {
    StepResult s;
    s.name = "s";
    s.statics.converged = true;
    s.checks = std::move(checks);
    return s;
  };
  const auto check = [](const std::string& kind, const std::string& subject) {
    CheckResult c;
    c.kind = kind;
    c.subject = subject;
    return c;
  };
  CheckResult pass = check("rope_mbl", "hoist");
  pass.utilisation = 0.9;
  CheckResult unverified = check("load_chart", "hook");
  unverified.ok = false;
  unverified.verified = false;
  CheckResult failed = check("clearance", "load");
  failed.ok = false;
  failed.value = 0.5;
  failed.limit = 3.0;

  const Governing a = FindGoverning({step({pass, unverified})});
  EXPECT_FALSE(a.go);
  EXPECT_TRUE(a.not_verified);
  EXPECT_EQ(a.kind, "load_chart");
  const Governing b = FindGoverning({step({unverified}), step({pass, failed})});
  EXPECT_FALSE(b.go);
  EXPECT_FALSE(b.not_verified);
  EXPECT_EQ(b.kind, "clearance");
  EXPECT_EQ(b.step, 1);
  const Governing c = FindGoverning({step({pass})});
  EXPECT_TRUE(c.go);
  EXPECT_FALSE(c.not_verified);
}

// The hook of a crane without charts is checked for what it carries: nothing on it, nothing to
// verify; and the waiver cannot be empty or waive what every chart already covers.
TEST(ChartWaiver, IsRefusedWhenEmptyOrWhenEveryHookHasAChart) {
  Diagnostics diag;
  const std::string e4 = kScenes + "/e4_simple_crane.yaml";
  EXPECT_FALSE(CompileScene(e4, {Override{"cranes.crane.load_chart_waiver=\" \""}}, diag));
  EXPECT_NE(diag.Format().find("crane 'crane': load_chart_waiver: expected the reason the "
                               "crane's capacity is accepted without a load chart, found an "
                               "empty text"),
            std::string::npos)
      << diag.Format();
  Diagnostics charted;
  EXPECT_FALSE(CompileScene(kScenes + "/fpso_crane.yaml",
                            {Override{"cranes.crane.load_chart_waiver=no chart needed"}}, charted));
  EXPECT_NE(charted.Format().find("crane 'crane': load_chart_waiver: every hook of the crane has "
                                  "a load chart: nothing to waive; remove the waiver"),
            std::string::npos)
      << charted.Format();
}

TEST(ChartWaiver, AHookThatCarriesNothingNeedsNoChart) {
  const SceneModel m = Compile(std::string(LIFTPLAN_TEST_DATA_DIR) + "/engine/engine_reeving.yaml");
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
  ASSERT_FALSE(steps.empty());
  const CheckResult* c = Find(steps.back().checks, "load_chart", "gantry.hook");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->verified);
  EXPECT_TRUE(c->ok);
  EXPECT_NE(c->text.find("no load chart for this hook, and no load on it"), std::string::npos)
      << c->text;
}

// On a heeled vessel the hook hangs plumb: the chart is read at its earth-horizontal outreach
// from the crane's base point, |d x up|, not at its distance in the deck plane.
TEST(ChartRadius, IsTheEarthHorizontalOutreachOnAHeeledVessel) {
  for (const char* heel : {"0 deg", "3 deg"}) {
    const SceneModel m =
        Compile(kScenes + "/fpso_crane.yaml", {std::string("vessel.heel=") + heel});
    StaticPlan plan(m);
    const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
    ASSERT_EQ(steps.size(), m.plan.size());
    const LoadChart& chart = m.load_charts.at(0);
    const Eigen::Vector3d up = -GravityInVessel(m).normalized();
    for (const StepResult& s : steps) {
      const Eigen::Vector3d d =
          s.statics.poses[chart.hook].p - m.cranes[m.bodies[chart.hook].crane].base;
      const double outreach = d.cross(up).norm();
      const double deck = std::hypot(d.x(), d.y());
      EXPECT_NEAR(HookRadius(m, s.statics.poses, chart.hook), outreach, 1e-12 * outreach);
      if (std::string(heel) == "0 deg") {
        EXPECT_EQ(HookRadius(m, s.statics.poses, chart.hook), deck);
      } else {
        // 3 deg of heel moves the outreach by the hook's height over the base times sin 3 deg
        // across the ship, some decimetres here.
        EXPECT_GT(std::abs(outreach - deck), 0.05) << s.name;
      }
      const CheckResult* c = Find(s.checks, "load_chart", m.bodies[chart.hook].name);
      ASSERT_NE(c, nullptr);
      bool inside = false;
      EXPECT_EQ(c->limit, ChartSwl(chart, HookRadius(m, s.statics.poses, chart.hook), 0.0, inside));
    }
  }
}

// A chart read on an inclined vessel holds only within the list and trim it states: without
// them it is for a level crane (not verified), beyond them its check fails, within them it is
// read as on a level vessel. A check that fails on the chart as it is stays a failure.
TEST(ChartValidity, TheChartHoldsOnlyWithinTheHeelAndTrimItStates) {
  const auto run = [](const std::vector<std::string>& sets) {
    const SceneModel m = Compile(kScenes + "/fpso_crane.yaml", sets);
    StaticPlan plan(m);
    std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
    EXPECT_EQ(steps.size(), m.plan.size());
    return steps;
  };
  const std::string chart = "cranes.crane.load_charts.hook.";
  const std::vector<StepResult> level = run({});
  ASSERT_GE(level.size(), 2u);
  const CheckResult* at_level = Find(level[1].checks, "load_chart", "crane.hook");
  ASSERT_NE(at_level, nullptr);
  EXPECT_TRUE(at_level->ok && at_level->verified);
  EXPECT_EQ(at_level->text.find("heel"), std::string::npos);

  const std::vector<StepResult> unstated = run({"vessel.heel=1 deg"});
  const CheckResult* c = Find(unstated[1].checks, "load_chart", "crane.hook");
  ASSERT_NE(c, nullptr);
  EXPECT_LT(c->utilisation, 1.0);
  EXPECT_FALSE(c->ok);
  EXPECT_FALSE(c->verified);
  EXPECT_NE(c->text.find("; the vessel's heel 1.0 deg, trim 0.0 deg: the chart states no list and "
                         "trim it holds for (max_heel, max_trim), so it is NOT VERIFIED"),
            std::string::npos)
      << c->text;
  // At the chart's last radius (45 m) the first step's hook leaves the chart when the vessel
  // heels 1 deg: a failure, whatever the chart's validity.
  const CheckResult* edge = Find(unstated[0].checks, "load_chart", "crane.hook");
  ASSERT_NE(edge, nullptr);
  EXPECT_FALSE(edge->ok);
  EXPECT_TRUE(edge->verified) << edge->text;

  const std::vector<StepResult> within =
      run({"vessel.heel=1 deg", chart + "max_heel=2 deg", chart + "max_trim=1 deg"});
  c = Find(within[1].checks, "load_chart", "crane.hook");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->ok && c->verified) << c->text;
  EXPECT_NE(c->text.find("within the chart's heel 2.0 deg, trim 1.0 deg"), std::string::npos);

  const std::vector<StepResult> beyond =
      run({"vessel.heel=1 deg", chart + "max_heel=0.5 deg", chart + "max_trim=1 deg"});
  c = Find(beyond[1].checks, "load_chart", "crane.hook");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->ok);
  EXPECT_TRUE(c->verified);
  EXPECT_NE(c->text.find("is beyond the chart's heel 0.5 deg, trim 1.0 deg"), std::string::npos);

  const CliRun refused =
      Cli({"check", kScenes + "/fpso_crane.yaml", "--set", chart + "max_trim=-1 deg"});
  EXPECT_EQ(refused.code, kExitBadInput);
  EXPECT_NE(refused.err.find("crane 'crane', load chart 'hook': max_trim: expected an "
                             "inclination of zero or more such as '2 deg', got '-1 deg'"),
            std::string::npos)
      << refused.err;
}

}  // namespace
}  // namespace liftplan
