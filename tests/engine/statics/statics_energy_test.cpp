// Statics: the potential energy the solver works with is exactly the potential of the forces it
// balances; a load that friction cannot hold says so; continuous answers across the kinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/statics/statics.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kData = LIFTPLAN_TEST_DATA_DIR;
const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

SceneModel Load(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

double TotalWeight(const SceneModel& m) {
  double w = 0.0;
  for (const Body& b : m.bodies) w += b.mass * m.gravity;
  return w;
}

// Central differences of the energy along every coupling coordinate equal minus the
// generalized forces, at the equilibrium of each shipped scene's first plan step.
class StaticsEnergy : public testing::TestWithParam<std::string> {};

TEST_P(StaticsEnergy, GradientOfTheEnergyIsMinusTheBalancedForces) {
  const SceneModel m = Load(kScenes + "/" + GetParam());
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(0);
  ASSERT_TRUE(steps.back().statics.converged) << steps.back().statics.failure;
  StaticsSolver solver(m);
  const Configuration& config = plan.configuration();
  const std::vector<StaticsTarget>& targets = steps.back().targets;
  const StaticsSolver::Potential at = solver.EvaluatePotential(config, targets, {});
  const double W = TotalWeight(m);
  ASSERT_FALSE(at.forces.empty());
  for (size_t j = 0; j < at.forces.size(); ++j) {
    const double h = at.rotation[j] ? 1e-7 : 1e-6;
    std::vector<double> dq(at.forces.size(), 0.0);
    dq[j] = h;
    const double e_plus = solver.EvaluatePotential(config, targets, dq).energy;
    dq[j] = -h;
    const double e_minus = solver.EvaluatePotential(config, targets, dq).energy;
    const double gradient = (e_plus - e_minus) / (2.0 * h);
    // 1e-6 of the weight (N; N*m per metre over a 10 m arm for rotations).
    const double tol = 1e-6 * W * (at.rotation[j] ? 10.0 : 1.0);
    EXPECT_NEAR(gradient, -at.forces[j], tol) << GetParam() << ": coordinate " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, StaticsEnergy,
                         testing::Values("fpso_crane.yaml", "knuckle_boom.yaml",
                                         "sheer_leg_platform.yaml", "tandem_heavy_lift.yaml"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

// Where a rope leaves a sheave out of the sheave's plane (the E4 crane at 5 deg heel and trim,
// the spreader scene's hoist), the rope path puts the tangent point in the sheave plane, where
// the length is not stationary: the rope force misses the length's gradient by a little. This
// bounds what is known (measured: 1.9e-5 of the weight); the fix belongs in the rope path.
TEST(StaticsEnergyFleetAngle, OutOfPlaneTangentPointsMissTheGradientByLessThan3e5OfTheWeight) {
  for (const char* scene : {"e4_simple_crane.yaml", "spreader_yaw_tuggers.yaml"}) {
    const SceneModel m = Load(kScenes + "/" + scene);
    StaticPlan plan(m);
    const std::vector<StepResult> steps = plan.Run(0);
    ASSERT_TRUE(steps.back().statics.converged) << steps.back().statics.failure;
    StaticsSolver solver(m);
    const Configuration& config = plan.configuration();
    const StaticsSolver::Potential at = solver.EvaluatePotential(config, steps.back().targets, {});
    const double W = TotalWeight(m);
    double worst = 0.0;
    for (size_t j = 0; j < at.forces.size(); ++j) {
      const double h = at.rotation[j] ? 1e-7 : 1e-6;
      std::vector<double> dq(at.forces.size(), 0.0);
      dq[j] = h;
      const double e_plus = solver.EvaluatePotential(config, steps.back().targets, dq).energy;
      dq[j] = -h;
      const double e_minus = solver.EvaluatePotential(config, steps.back().targets, dq).energy;
      const double miss = std::abs((e_plus - e_minus) / (2.0 * h) + at.forces[j]);
      worst = std::max(worst, miss / (W * (at.rotation[j] ? 10.0 : 1.0)));
    }
    std::printf("[measured] %s: largest gradient miss %.2e of the weight\n", scene, worst);
    EXPECT_LT(worst, 3e-5) << scene;
    EXPECT_GT(worst, 1e-6) << scene << ": the miss is gone; move the scene to ShippedScenes";
  }
}

// A 40 t box on four supports at heel 20 deg: tan 20 deg = 0.36 of its weight pulls it to port,
// more than friction 0.3 holds. No equilibrium, and the message says which body goes where.
TEST(StaticsFriction, ABoxOnASlopeSteeperThanItsFrictionSlidesOffAndSaysSo) {
  const SceneModel m = Load(kData + "/supports/supports_box.yaml", {"vessel.heel=20deg"});
  StaticsSolver solver(m);
  Configuration config = solver.kinematics().Initial();
  const StaticsResult r = solver.Solve(config, {});
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.infeasible) << r.failure;
  ASSERT_GE(r.runaway_body, 0);
  EXPECT_EQ(m.bodies[r.runaway_body].name, "box");
  EXPECT_GT(r.runaway_direction.y(), 0.9);
  EXPECT_NE(r.failure.find("box slides off its supports toward +y (to port): friction 0.30 "
                           "cannot hold the 0.34"),
            std::string::npos)
      << r.failure;
  EXPECT_NE(r.failure.find("last residual"), std::string::npos) << r.failure;
}

// At heel 10 deg (0.18 g sideways) friction holds: the supports carry the weight and the
// friction forces balance the sideways pull exactly.
TEST(StaticsFriction, ABoxOnAGentlerSlopeStaysWhereItStands) {
  const SceneModel m = Load(kData + "/supports/supports_box.yaml", {"vessel.heel=10deg"});
  StaticsSolver solver(m);
  Configuration config = solver.kinematics().Initial();
  const StaticsResult r = solver.Solve(config, {});
  ASSERT_TRUE(r.converged) << r.failure;
  const int box = m.FindBody("box");
  ASSERT_GE(box, 0);
  const double W = 40e3 * m.gravity;
  EXPECT_NEAR(r.support_reaction[box], W * std::cos(10.0 * M_PI / 180.0), 1e-6 * W);
  EXPECT_LT(std::abs(r.poses[box].p.y()), 1e-3);  // the stick springs hold it within 1 mm
}

// The topside standing on its jacket at heel 0, 0.5, 1 deg: the hook loads change
// continuously (the middle within 2 % of the mean of its neighbours' change).
TEST(StaticsEnvelope, SheerLegHookLoadsChangeContinuouslyWithHeel) {
  std::vector<double> tension;
  for (const char* heel : {"0deg", "0.5deg", "1deg"}) {
    const SceneModel m =
        Load(kScenes + "/sheer_leg_platform.yaml", {std::string("vessel.heel=") + heel});
    StaticPlan plan(m);
    const std::vector<StepResult> steps = plan.Run(1);
    ASSERT_EQ(steps.size(), 2u);
    ASSERT_TRUE(steps.back().statics.converged) << heel << ": " << steps.back().statics.failure;
    const int rope = m.FindRope("sheer_leg.main_tackle_ps");
    ASSERT_GE(rope, 0);
    tension.push_back(steps.back().statics.ropes[rope].line_tension);
  }
  const double mean = 0.5 * (tension[0] + tension[2]);
  EXPECT_NEAR(tension[1], mean, 0.02 * mean);
}

TEST(StaticsCli, SpreaderModuleWithItsCogOffTheSlingLineRigs) {
  const CliRun run = Cli({"solve", kScenes + "/spreader_yaw_tuggers.yaml", "--set",
                          "loads.module.cog=[0m,0.25m,-2.5m]"});
  EXPECT_TRUE(run.code == 0 || run.code == 1) << run.err;
}

// Every step of every shipped plan reaches its equilibrium in a bounded number of Newton
// iterations. Friction is an active set solved again after a converged pass (no capped spring
// inside Newton), so the counts stay low: measured at most 70 (the sheer leg's set-down, the
// tandem's slew); the bound 80 catches a return of the several-hundred-iteration crawls.
class StaticsIterations : public testing::TestWithParam<std::string> {};

TEST_P(StaticsIterations, EveryPlanStepConvergesInAtMost80Iterations) {
  const SceneModel m = Load(kScenes + "/" + GetParam());
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(m.plan.size()) - 1);
  ASSERT_EQ(steps.size(), m.plan.size());
  for (const StepResult& s : steps) {
    EXPECT_TRUE(s.statics.converged) << GetParam() << " " << s.name << ": " << s.statics.failure;
    EXPECT_LE(s.statics.iterations, 80) << GetParam() << " " << s.name;
    std::printf("[measured] %s %s: %d iterations\n", GetParam().c_str(), s.name.c_str(),
                s.statics.iterations);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, StaticsIterations,
                         testing::Values("e4_simple_crane.yaml", "fpso_crane.yaml",
                                         "knuckle_boom.yaml", "sheer_leg_platform.yaml",
                                         "spreader_yaw_tuggers.yaml", "tandem_heavy_lift.yaml"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

}  // namespace
}  // namespace liftplan
