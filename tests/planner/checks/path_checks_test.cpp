// Checks along every move of a plan step, and the design basis of each lift (GL Noble Denton
// 0027/ND rev. 11.2): DAF per lift, weight contingency, skew load factor, load-chart basis,
// rigging SWLs, the guideline's defaults.
#include "planner/checks/path_checks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "planner/checks/checks.h"
#include "planner/checks/lifts.h"
#include "planner/output/results.h"
#include "planner/report/report_data.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

SceneModel CompileWith(const std::string& path, const std::vector<std::string>& sets) {
  Diagnostics diag;
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back({s});
  std::optional<SceneModel> m = CompileScene(path, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

const CheckResult* FindCheck(const StepResult& step, const std::string& kind,
                             const std::string& subject) {
  for (const CheckResult& c : step.checks) {
    if (c.kind == kind && c.subject == subject) return &c;
  }
  return nullptr;
}

// Slewing both cranes from 120 to 220 deg in one step ends 3.4 m clear of the aft jib, but on
// the way the module swings through it: the move is checked, and the worst instant named.
TEST(PathChecks, ATandemSlewThroughTheAftJibFailsAlongTheMove) {
  const std::string scene = kScenes + "/tandem_heavy_lift.yaml";
  const CliRun r = Cli({"solve", scene, "--set", "plan.3.set.aft.slew=220deg", "--set",
                        "plan.3.set.fwd.slew=220deg"});
  EXPECT_EQ(r.code, kExitCheckFailed) << r.err;
  EXPECT_NE(r.err.find("check failed: step 'slew-inboard': clearance module: at "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("% of the move): clashes with aft.jib ("), std::string::npos) << r.err;

  const SceneModel m =
      CompileWith(scene, {"plan.3.set.aft.slew=220deg", "plan.3.set.fwd.slew=220deg"});
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(3);
  ASSERT_EQ(steps.size(), 4u);
  const StepResult& slew = steps[3];
  const CheckResult* c = FindCheck(slew, "clearance", "module");
  ASSERT_NE(c, nullptr);
  EXPECT_GT(c->value, 1.5);  // clear at the end of the step
  ASSERT_TRUE(c->along_move);
  EXPECT_FALSE(c->ok);
  EXPECT_FALSE(c->worst.ok);
  EXPECT_EQ(c->worst.other, "aft.jib");
  EXPECT_LT(c->worst.value, -1.24);    // deeper than the 1.24 m at 165 deg
  EXPECT_GT(c->worst.fraction, 0.45);  // beyond 165 deg, before 220 deg
  EXPECT_LT(c->worst.fraction, 1.0);
  // Time into the step: the ramp fraction times the move's duration (no wait in this step).
  EXPECT_NEAR(c->worst.time, c->worst.fraction * slew.duration, 1e-9);
  // Sub-steps: 100 deg of slew moves points of the module and jibs about 45 m each; with a
  // 1.5 m bound that is more than 60 instants.
  EXPECT_GT(slew.move_instants, 60);

  // The shipped slew to 150 deg passes all along, and the end of each step is the step's own
  // equilibrium (the goldens hold it); the first step, the set-up, has no move.
  const SceneModel shipped = Compile(scene);
  StaticPlan ok_plan(shipped);
  const std::vector<StepResult> ok_steps = ok_plan.Run(4);
  ASSERT_EQ(ok_steps.size(), 5u);
  EXPECT_EQ(ok_steps[0].move_instants, 0);
  for (const StepResult& s : ok_steps) {
    for (const CheckResult& check : s.checks) {
      EXPECT_TRUE(check.ok) << s.name << " " << check.kind << " " << check.subject << ": "
                            << check.worst.text;
    }
  }
}

// The same scene, the same build: every instant and its time come out bit-identical.
TEST(PathChecks, TwoRunsGiveTheSameWorstInstants) {
  const CliRun a = Cli({"solve", kScenes + "/tandem_heavy_lift.yaml", "--json"});
  const CliRun b = Cli({"solve", kScenes + "/tandem_heavy_lift.yaml", "--json"});
  ASSERT_EQ(a.code, kExitOk) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("\"worst\": {"), std::string::npos);
  // The module's worst instant of 'lower-to-the-hatch' is as close to either crane's jib (1.69 m
  // to 1e-15 m: the lift is symmetric); which one is named falls to the last bit.
  EXPECT_TRUE(a.out.find("\"other\": \"fwd.jib\"") != std::string::npos ||
              a.out.find("\"other\": \"aft.jib\"") != std::string::npos);
}

// The bound between two sub-steps: |dp| + |dtheta| r_max for the hanging bodies plus the same
// for the crane parts.
TEST(PathChecks, TheSubStepBoundIsTheLargestMoveOfAnyPoint) {
  Shape box;
  box.kind = Shape::Kind::kBox;
  box.size = {6.0, 2.0, 3.0};
  box.center = {4.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(ShapeReach(box), 4.0 + 0.5 * std::sqrt(36.0 + 4.0 + 9.0));
  SceneModel m;
  m.bodies.resize(2);
  m.bodies[0].role = BodyRole::kLoad;
  m.bodies[1].role = BodyRole::kCranePart;
  const std::vector<double> reach{10.0, 20.0};
  std::vector<Pose> from(2), to(2);
  to[0].p = {0.3, 0.4, 0.0};                                                       // 0.5 m
  to[1].R = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // 0.2 m
  EXPECT_NEAR(MoveBound(m, reach, from, to), 0.5 + 0.01 * 20.0, 1e-12);
}

// One 900 t topside on four hooks: one DAF for the whole lift, chosen from its static hook load
// (design weight of the topside plus the rigging), whether a hook carries much or little.
TEST(LiftBasis, TheDafFollowsTheWholeLiftOnEveryHook) {
  const SceneModel m = Compile(kScenes + "/sheer_leg_platform.yaml");
  const std::vector<LiftBasis> lifts = FindLifts(m);
  ASSERT_EQ(lifts.size(), 1u);
  const LiftBasis& lift = lifts[0];
  EXPECT_EQ(lift.hooks.size(), 4u);
  EXPECT_EQ(lift.slings.size(), 4u);
  EXPECT_TRUE(lift.indeterminate);
  const double slings = 2 * 45.0 * 11.0 + 2 * 30.0 * 12.3;  // kg
  EXPECT_DOUBLE_EQ(lift.rigging_mass, 60e3 + 35e3 + slings);
  EXPECT_DOUBLE_EQ(lift.static_hook_load, 900e3 * 1.05 + 95e3 + slings);
  EXPECT_DOUBLE_EQ(lift.daf, 1.15);  // above 1000 t
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
  ASSERT_EQ(steps.size(), m.plan.size());
  for (const StepResult& s : steps) {
    for (const CheckResult& c : s.checks) {
      if (c.kind != "load_chart") continue;
      EXPECT_NE(c.text.find("x DAF 1.15"), std::string::npos) << s.name << ": " << c.text;
    }
  }
  // Landed on the barge the hooks carry little, and the DAF is still the lift's.
  EXPECT_DOUBLE_EQ(steps.back().lifts[0].daf, 1.15);
  // Hoist tackles and slings are checked at their dynamic tension: contingency x DAF, and the
  // slings of this indeterminate four-sling lift also x the skew load factor (at least 1.25).
  // The main tackle hoists through 8 parts and one lead sheave at 0.98 each: its line at the
  // winch carries 8 (1 - 0.98) / (1 - 0.98^8) / 0.98 = 1.0940 times one part's share.
  const StepResult& hoist = steps[2];
  ASSERT_EQ(hoist.name, "hoist-to-clearance");
  const double ratio = lift.contingency_ratio;
  const double sheaves = 8 * 0.02 / (1 - std::pow(0.98, 8)) / 0.98;
  EXPECT_NEAR(sheaves, 1.0940, 1e-4);
  for (const char* rope : {"sheer_leg.main_tackle_ps", "sling_main_ps"}) {
    const CheckResult* c = FindCheck(hoist, "rope_mbl", rope);
    ASSERT_NE(c, nullptr) << rope;
    const bool sling = std::string(rope).rfind("sling", 0) == 0;
    const double skew = sling ? hoist.lifts[0].skew : 1.0;
    EXPECT_NEAR(c->value,
                hoist.statics.ropes[m.FindRope(rope)].line_tension * ratio * 1.15 * skew *
                    (sling ? 1.0 : sheaves),
                1e-6 * c->value)
        << rope;
  }
  EXPECT_GE(hoist.lifts[0].skew, 1.25);
}

// A stated skew load factor is used as it is; a computed one follows from the slings'
// stiffness: shortening one sling of the four by 5 mm loads it more.
TEST(LiftBasis, TheSkewLoadFactorIsComputedFromTheSlingsStiffness) {
  const SceneModel m = CompileWith(kScenes + "/sheer_leg_platform.yaml",
                                   {"checks={clearance: 1 m, sling_length_tolerance: 5 mm}"});
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(2);
  ASSERT_EQ(steps.size(), 3u);
  const LiftBasis& lift = steps[2].lifts[0];
  EXPECT_GT(lift.skew_computed, 1.0);
  EXPECT_DOUBLE_EQ(lift.skew, std::max(1.25, lift.skew_computed));
  const SceneModel stated = CompileWith(kScenes + "/sheer_leg_platform.yaml",
                                        {"checks={clearance: 1 m, skew_load_factor: 1.1}"});
  StaticPlan stated_plan(stated);
  EXPECT_DOUBLE_EQ(stated_plan.Run(2).back().lifts[0].skew, 1.1);
}

// A sea-state chart already holds the dynamics: no DAF. A chart whose SWL includes the hook
// block compares the hook load plus the block.
TEST(LoadChartBasis, ASeaStateChartTakesNoDafAndAHookBlockChartAddsTheBlock) {
  const std::string scene = kScenes + "/fpso_crane.yaml";
  const auto value = [&](const std::vector<std::string>& sets) {
    const SceneModel m = CompileWith(scene, sets);
    StaticPlan plan(m);
    const std::vector<StepResult> steps = plan.Run(0);
    const CheckResult* c = FindCheck(steps[0], "load_chart", "crane.hook");
    EXPECT_NE(c, nullptr);
    return std::make_pair(c ? c->value : 0.0, steps[0].lifts);
  };
  const auto [in_air, lifts] = value({});
  const auto [sea, unused] = value({"cranes.crane.load_charts.hook.basis=sea_state"});
  EXPECT_NEAR(in_air / sea, lifts[0].daf, 1e-12);
  const SceneModel m = Compile(scene);
  const double hook = m.bodies[m.FindBody("crane.hook")].mass;
  const auto [with_block, unused2] =
      value({"cranes.crane.load_charts.hook.includes_hook_block=true"});
  EXPECT_NEAR(with_block - in_air, hook, 1e-9);
  const CliRun bad = Cli({"check", scene, "--set", "cranes.crane.load_charts.hook.basis=wet"});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_NE(bad.err.find("basis: expected 'in_air' or 'sea_state', found 'wet'"), std::string::npos)
      << bad.err;
}

// Spreader bars carry what hangs from them; their SWL is checked at the dynamic load.
TEST(RiggingSwl, ASpreaderBarAboveItsSwlFails) {
  const std::string scene = kScenes + "/sheer_leg_platform.yaml";
  const SceneModel m = Compile(scene);
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(2);
  const CheckResult* bar = FindCheck(steps[2], "rigging_swl", "spreader_main");
  ASSERT_NE(bar, nullptr);
  // Hanging: the main bar carries the two main slings' pull along gravity.
  double below = 0.0;
  for (const char* sling : {"sling_main_ps", "sling_main_sb"}) {
    const int r = m.FindRope(sling);
    const Rope& rope = m.ropes[r];
    const Eigen::Vector3d top = steps[2].statics.poses[rope.path[0].body].Apply(
        m.bodies[rope.path[0].body].vertices[rope.path[0].index].p_B);
    const Eigen::Vector3d bottom = steps[2].statics.poses[rope.path[1].body].Apply(
        m.bodies[rope.path[1].body].vertices[rope.path[1].index].p_B);
    below += steps[2].statics.ropes[r].line_tension * (top - bottom).normalized().z();
  }
  EXPECT_NEAR(bar->value, below / m.gravity * steps[2].lifts[0].contingency_ratio * 1.15,
              1e-6 * bar->value);
  EXPECT_DOUBLE_EQ(bar->limit, 1400e3);
  const CliRun r = Cli({"solve", scene, "--set", "rigging.spreader_main.swl=300t"});
  EXPECT_EQ(r.code, kExitCheckFailed);
  EXPECT_NE(r.err.find("rigging_swl spreader_main: dynamic load "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("against SWL 300 t"), std::string::npos) << r.err;
}

// Grommets are checked against their capacity reduced for bending: 1 - 0.5 / sqrt(D / d).
TEST(RiggingSwl, AGrommetNeedsThePinItBendsOver) {
  EXPECT_DOUBLE_EQ(BendingEfficiency(0.4, 0.1), 0.75);
  const std::string scene = kScenes + "/spreader_yaw_tuggers.yaml";
  const CliRun bad = Cli({"check", scene, "--set", "rigging.sling_fwd.type=grommet", "--set",
                          "rigging.sling_fwd.swl=100t"});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_NE(bad.err.find("swl: expected 'pin_diameter' (the smallest pin the grommet bends "
                         "over) and 'diameter' beside it"),
            std::string::npos)
      << bad.err;
  const CliRun ok =
      Cli({"solve", scene, "--set", "rigging.sling_fwd.type=grommet", "--set",
           "rigging.sling_fwd.swl=100t", "--set", "rigging.sling_fwd.pin_diameter=0.4 m", "--set",
           "rigging.sling_fwd.diameter=0.1 m"});
  EXPECT_NE(ok.out.find("x bending 0.750 over a 0.40 m pin = 75.0 t"), std::string::npos)
      << ok.out << ok.err;
}

// Defaults follow the guideline, and the results say so.
TEST(DesignBasis, DefaultsFollowTheGuidelineAndAreStated) {
  const SceneModel m = CompileWith(kScenes + "/fpso_crane.yaml", {});
  EXPECT_DOUBLE_EQ(m.checks.clearance, 3.0);
  EXPECT_NEAR(m.checks.max_tilt, 2.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.checks.weight_contingency, 1.05);
  const CliRun r = Cli({"solve", kScenes + "/fpso_crane.yaml"});
  EXPECT_NE(r.out.find("design basis: clearance 3.00 m (0027/ND 16.2.1), load tilt 2.0 deg "
                       "(0027/ND 5.3.2), weight contingency 1.050 (0027/ND 6.2.1)"),
            std::string::npos)
      << r.out;
  const CliRun e4 = Cli({"solve", kScenes + "/e4_simple_crane.yaml", "--json"});
  EXPECT_NE(e4.out.find("\"clearance_basis\": \"stated\""), std::string::npos) << e4.out;
}

// The design basis says which sea state the load charts are read at, and keeps it apart from
// the sea the time domain runs in.
TEST(DesignBasis, SaysWhichSeaStateTheLoadChartsAreReadAt) {
  const auto row = [](const std::string& scene) {
    const SceneModel m = CompileWith(kScenes + "/" + scene, {});
    for (const BasisRow& r : DesignBasis(m, {})) {
      if (r.item == "Sea state the load charts are read at") return r;
    }
    return BasisRow{};
  };
  const BasisRow fpso = row("fpso_crane.yaml");
  EXPECT_EQ(fpso.value, "in air (one curve per chart)");
  EXPECT_EQ(fpso.basis, "no chart has curves per wave height");
  const BasisRow waves = row("fpso_lift_in_waves.yaml");
  EXPECT_EQ(waves.value, "in air (one curve per chart)");
  EXPECT_EQ(waves.basis,
            "no chart has curves per wave height; the time domain runs in JONSWAP Hs 5.00 m, "
            "Tp 10.5 s");
  EXPECT_EQ(row("e4_simple_crane.yaml").value, "no load charts");
}

// Hook heights as the plan sets them: above the deck, not from the keel datum.
TEST(StepText, HookHeightsArePrintedAboveTheDeck) {
  const CliRun r = Cli({"solve", kScenes + "/tandem_heavy_lift.yaml"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("z [m]  above deck [m]"), std::string::npos) << r.out;
  // rig-at-the-quay sets both hook heights to 14 m; the deck is at 10 m, the hooks at z 24 m.
  EXPECT_NE(r.out.find("  aft.hook       -20.000    22.891    24.000          14.000\n"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace liftplan
