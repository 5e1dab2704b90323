// Active heave compensation in `simulate` (planner/run/simulate_compensation.h) and the FEDEM cases
// as scenes (scenes/fpso_lift_in_waves.yaml, scenes/fpso_boom_swing.yaml). Steps of 2 ms keep
// them affordable under the sanitizers; the controller's 0.2 s delay is 100 steps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/run/simulate.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using ::testing::HasSubstr;

const std::string kData = std::string(LIFTPLAN_SOURCE_DIR) + "/tests/data/";
const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/";

SceneModel CompileWith(const std::string& path, const std::vector<Override>& overrides) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

std::vector<SimulatedStep> RunScene(const SceneModel& m, double dt, int expected_code = kExitOk) {
  SimulateOptions o;
  o.dt_sec = dt;
  std::vector<SimulatedStep> steps;
  std::ostringstream err;
  const int code = SimulatePlan(m, o, steps, nullptr, err);
  // -1: a complete run, whether or not a limit check fails.
  if (expected_code < 0) {
    EXPECT_TRUE(code == kExitOk || code == kExitCheckFailed) << err.str();
  } else {
    EXPECT_EQ(code, expected_code) << err.str();
  }
  return steps;
}

const MotionResult& MotionOf(const SimulatedStep& s, const std::string& name) {
  for (const MotionResult& mr : s.dynamics.motions) {
    if (mr.name == name) return mr;
  }
  ADD_FAILURE() << "no motion of " << name;
  return s.dynamics.motions.front();
}

// Regular wave 1 m, 10 s on a unit heave RAO: the load heaves 0.5 m without compensation; the
// winch takes out at least 90 % of it, within its limits (no saturation).
TEST(HeaveCompensation, AWinchTakesOutNinetyPercentOfTheHeave) {
  const std::string scene = kData + "waves/waves_compensation.yaml";
  const SceneModel on = CompileWith(scene, {});
  const SceneModel off = CompileWith(scene, {{"cranes.crane.controllers.ahc.active=false"}});
  ASSERT_EQ(on.heave_compensators.size(), 1u);
  EXPECT_DOUBLE_EQ(on.heave_compensators[0].conversion, -1.0);  // one part of line
  const std::vector<SimulatedStep> a = RunScene(on, 2e-3), b = RunScene(off, 2e-3);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  // After the build-up (one period): the whole step includes it, so compare the largest
  // residuals; the uncompensated load rides the 0.5 m heave.
  const MotionResult& with = MotionOf(a[0], "payload");
  const MotionResult& without = MotionOf(b[0], "payload");
  std::printf(
      "[measured] heave compensation, 1 m 10 s: residual heave of the load %.4f m with, "
      "%.4f m without (%.1f %% taken out)\n",
      with.residual_max, without.residual_max,
      100.0 * (1.0 - with.residual_max / without.residual_max));
  EXPECT_NEAR(without.residual_max, 0.5, 0.02);
  EXPECT_LT(with.residual_max, 0.1 * without.residual_max);
  EXPECT_TRUE(a[0].dynamics.saturation.empty());
}

// The same with a winch slower than the 0.31 m/s the heave needs: it saturates, and the results
// say when and by how much.
TEST(HeaveCompensation, ASlowWinchSaturatesAndSaysSo) {
  const SceneModel slow = CompileWith(kData + "waves/waves_compensation.yaml",
                                      {{"cranes.crane.actuators.winch.speed=0.2 m/s"}});
  const std::vector<SimulatedStep> s = RunScene(slow, 2e-3, -1);
  ASSERT_EQ(s.size(), 1u);
  const std::vector<CompensationSaturation>& sat = s[0].dynamics.saturation;
  ASSERT_FALSE(sat.empty());
  bool speed = false;
  double shortfall = 0.0;
  for (const CompensationSaturation& c : sat) {
    EXPECT_EQ(c.controller, "crane.ahc");
    EXPECT_LE(c.span.start, c.span.end);
    speed = speed || c.span.speed;
    shortfall = std::max(shortfall, c.span.max_shortfall);
  }
  EXPECT_TRUE(speed);
  EXPECT_GT(shortfall, 0.01);
  std::printf(
      "[measured] winch at 0.2 m/s: %zu saturation spans, first at %.2f s, largest "
      "shortfall %.3f m\n",
      sat.size(), sat.front().span.start, shortfall);
  // The residual heave is then larger than with the fast winch.
  EXPECT_GT(MotionOf(s[0], "payload").residual_max, 0.05);
}

// FEDEM's lift: 2 t lifted 15 m in 25 s by the luffing cylinder in Hs 5 m, Tp 10.5 s. With the
// controller the load follows its planned height; without, it rides the waves.
TEST(FedemScenes, TheCompensatedLoadFollowsTheReference) {
  const std::string scene = kScenes + "fpso_lift_in_waves.yaml";
  const SceneModel on = CompileWith(scene, {});
  const SceneModel off =
      CompileWith(scene, {{"cranes.crane.controllers.heave_compensation.active=false"}});
  const std::vector<SimulatedStep> a = RunScene(on, 2e-3, kExitCheckFailed);
  const std::vector<SimulatedStep> b = RunScene(off, 2e-3, kExitCheckFailed);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (int i : {1, 2}) {
    const MotionResult& with = MotionOf(a[static_cast<size_t>(i)], "payload");
    const MotionResult& without = MotionOf(b[static_cast<size_t>(i)], "payload");
    std::printf(
        "[measured] FEDEM lift, step '%s': residual heave of the load max %.3f m "
        "(sigma %.3f m) with the controller, %.3f m (sigma %.3f m) without: ratio %.3f\n",
        a[static_cast<size_t>(i)].name.c_str(), with.residual_max, with.residual_sigma,
        without.residual_max, without.residual_sigma, with.residual_max / without.residual_max);
    EXPECT_LT(with.residual_max, 0.25 * without.residual_max) << a[static_cast<size_t>(i)].name;
  }
}

// FEDEM's boom swing: 90 deg with a fast start gives larger slew-gear loads and a larger swing
// of the load than with a slow one.
TEST(FedemScenes, AFastSwingLoadsTheSlewGearAndSwingsTheLoadMore) {
  const std::string scene = kScenes + "fpso_boom_swing.yaml";
  const SceneModel slow = CompileWith(scene, {});
  const SceneModel fast =
      CompileWith(scene, {{"cranes.crane.actuators.slew_gear.acceleration=1.5 deg/s^2"}});
  const std::vector<SimulatedStep> a = RunScene(slow, 2e-3);
  const std::vector<SimulatedStep> b = RunScene(fast, 2e-3, kExitCheckFailed);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  const int gear = slow.FindActuator("crane.slew_gear");
  ASSERT_GE(gear, 0);
  const double torque_slow = a[1].dynamics.actuators[static_cast<size_t>(gear)].max_abs_load;
  const double torque_fast = b[1].dynamics.actuators[static_cast<size_t>(gear)].max_abs_load;
  const double swing_slow = MotionOf(a[1], "payload").swing;
  const double swing_fast = MotionOf(b[1], "payload").swing;
  std::printf(
      "[measured] FEDEM swing 90 deg: slew gear %.0f kN*m slow, %.0f kN*m fast; load "
      "swing %.2f m slow, %.2f m fast\n",
      torque_slow / 1e3, torque_fast / 1e3, swing_slow, swing_fast);
  EXPECT_GT(torque_fast, 2.0 * torque_slow);
  EXPECT_GT(swing_fast, 2.0 * swing_slow);
}

TEST(HeaveCompensation, IsRefusedWhereItCannotAct) {
  Diagnostics diag;
  const std::optional<SceneModel> m = CompileScene(
      kData + "waves/waves_compensation.yaml",
      {{"environment.rao.file=missing.csv"}, {"cranes.crane.controllers.ahc.kp=-1"}}, diag);
  EXPECT_FALSE(m);
  EXPECT_THAT(diag.Format(), HasSubstr("environment: rao: file: cannot read"));
  EXPECT_THAT(diag.Format(), HasSubstr("crane 'crane', controller 'ahc': kp: expected a number of "
                                       "zero or more, got '-1'"));
}

}  // namespace
}  // namespace liftplan
