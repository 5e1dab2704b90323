// Sheave friction on running ropes (CheckSettings::sheave_efficiency): hoisting through n parts
// and s lead sheaves at efficiency e each, the line at the winch carries
// n (1 - e) / (1 - e^n) / e^s times one part's frictionless share (docs/checks.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "engine/io/format.h"
#include "planner/checks/checks.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

const CheckResult* FindCheck(const StepResult& s, const std::string& kind,
                             const std::string& subject) {
  for (const CheckResult& c : s.checks) {
    if (c.kind == kind && c.subject == subject) return &c;
  }
  return nullptr;
}

TEST(SheaveFriction, TheLineAtTheWinchCarriesTheTacklesAndTheLeadSheavesFriction) {
  const SceneModel m = Compile(kScenes + "/sheer_leg_platform.yaml");
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(2);
  ASSERT_EQ(steps.size(), 3u);
  const StepResult& hoist = steps[2];
  // 8 parts and 6 parts, each tackle with one lead sheave on the A-frame.
  const double e = 0.98;
  const double main = 8 * (1 - e) / (1 - std::pow(e, 8)) / e;
  const double top = 6 * (1 - e) / (1 - std::pow(e, 6)) / e;
  for (const auto& [name, expected, parts] : std::vector<std::tuple<std::string, double, int>>{
           {"sheer_leg.main_tackle_ps", main, 8}, {"sheer_leg.top_tackle_sb", top, 6}}) {
    const int r = m.FindRope(name);
    const SheaveFriction f = SheaveFrictionOf(m, r, hoist.statics.ropes[r]);
    EXPECT_EQ(f.lead_sheaves, 1) << name;
    EXPECT_NEAR(f.factor, expected, 1e-15) << name;
    EXPECT_EQ(f.text, " x sheaves " + FormatFixed(expected, 3) + " (" + std::to_string(parts) +
                          " parts, 1 sheave at 0.98)");
    const CheckResult* c = FindCheck(hoist, "rope_mbl", name);
    ASSERT_NE(c, nullptr);
    EXPECT_NEAR(c->value,
                hoist.statics.ropes[r].line_tension * hoist.lifts[0].contingency_ratio *
                    hoist.lifts[0].daf * expected,
                1e-9 * c->value);
  }
  EXPECT_NEAR(main, 1.0940, 1e-4);  // 0.134 W against W / 8, then over the lead sheave
  // Slings do not run over sheaves.
  const int sling = m.FindRope("sling_main_ps");
  EXPECT_EQ(SheaveFrictionOf(m, sling, hoist.statics.ropes[sling]).factor, 1.0);
}

TEST(SheaveFriction, OneWithoutFrictionAndABadEfficiencyIsRefused) {
  const SceneModel m = Compile(kScenes + "/e4_simple_crane.yaml", {"checks.sheave_efficiency=1"});
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(0);
  const CheckResult* c = FindCheck(steps[0], "rope_mbl", "crane.hoist");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->text.find("sheaves"), std::string::npos) << c->text;
  EXPECT_NEAR(c->value,
              steps[0].statics.ropes[m.FindRope("crane.hoist")].line_tension * 1.05 * 1.25,
              1e-9 * c->value);
  const CliRun e4 = Cli({"solve", kScenes + "/e4_simple_crane.yaml"});
  EXPECT_NE(e4.out.find("(1.62 MN x 1.050 contingency x DAF 1.25 x sheaves 1.020 (1 part, 1 "
                        "sheave at 0.98))"),
            std::string::npos)
      << e4.out;
  for (const char* bad : {"0.3", "1.2"}) {
    const CliRun r = Cli({"check", kScenes + "/e4_simple_crane.yaml", "--set",
                          std::string("checks.sheave_efficiency=") + bad});
    EXPECT_EQ(r.code, kExitBadInput);
    EXPECT_NE(r.err.find("checks: sheave_efficiency: expected an efficiency per sheave from 0.5 "
                         "to 1 such as '0.98', got '" +
                         std::string(bad) + "'"),
              std::string::npos)
        << r.err;
  }
}

// The sheer leg's main tackles on the 3.2 MN rope they had: at SF 5 the lead line's 9 % of
// friction takes them over their MBL, a NO-GO the frictionless check passed.
TEST(SheaveFriction, TheSheerLegsFormerMainTackleRopeIsOverloaded) {
  const CliRun r = Cli({"solve", kScenes + "/sheer_leg_platform.yaml", "--set",
                        "cranes.sheer_leg.ropes.main_tackle_ps.mbl=3.2 MN"});
  EXPECT_EQ(r.code, kExitCheckFailed);
  EXPECT_NE(r.err.find("check failed: step 'lift-off': rope_mbl sheer_leg.main_tackle_ps"),
            std::string::npos)
      << r.err;
  const CliRun shipped = Cli({"solve", kScenes + "/sheer_leg_platform.yaml"});
  EXPECT_EQ(shipped.code, kExitOk) << shipped.err;
}

}  // namespace
}  // namespace liftplan
