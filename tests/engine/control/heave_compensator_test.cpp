// Active heave compensation (engine/control/heave_compensator.h) on a plain plant: a crane tip
// heaving in a regular wave, a hoist winch, a rigid rope: the hook height is tip - payout.
#include "engine/control/heave_compensator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct AhcRun {
  double residual = 0.0;  // largest |z - z_ref| after the transient, m
  HeaveCompensator comp;
};

// The tip heaves 1 m at 10 s; the hook starts at z_ref = -20 m (payout 20 m). Residual over
// 30..90 s.
AhcRun Simulate(const HeaveCompensatorSettings& s, double load = 0.0) {
  const double h = 1e-3, amplitude = 1.0, w = 2 * kPi / 10.0, payout0 = 20.0;
  AhcRun r{0.0, HeaveCompensator(s, h, payout0, 0.0)};
  double x = payout0;
  for (int k = 0; k < 90000; ++k) {
    const double t = k * h;
    const double tip = amplitude * std::sin(w * t);
    const double z = tip - x;
    if (t >= 30.0) r.residual = std::max(r.residual, std::abs(z - (-payout0)));
    x = r.comp.Step(z, -payout0, tip, load);
  }
  return r;
}

HeaveCompensatorSettings Stable() {
  HeaveCompensatorSettings s;
  s.kp = 0.8;
  s.ti = 1.0;
  s.td = 0.0;
  s.delay = 0.2;
  return s;
}

// Acceptance: heave compensation in a regular wave (1 m, 10 s) reduces the residual heave of
// the load by at least 90 % within the winch's limits.
TEST(HeaveCompensator, ReducesTheResidualHeaveByMoreThanNinetyPercent) {
  HeaveCompensatorSettings s = Stable();
  s.max_speed = 1.0;  // above the 0.63 m/s the wave needs
  s.max_accel = 1.0;  // above the 0.39 m/s^2
  const AhcRun r = Simulate(s);
  std::printf("[measured] AHC 1 m / 10 s, 0.2 s delay: residual heave %.4f m (%.1f %% less)\n",
              r.residual, 100 * (1 - r.residual / 1.0));
  EXPECT_LT(r.residual, 0.1);
  // Switched on with the tip already moving, the command jumps by the led feed-forward: the
  // winch catches up within its acceleration limit in the first seconds, then never saturates.
  ASSERT_FALSE(r.comp.saturation().empty());
  EXPECT_LT(r.comp.saturation().back().end, 10.0);
  // Without feed-forward the feedback alone leaves more.
  s.kff = 0.0;
  EXPECT_GT(Simulate(s).residual, r.residual);
}

// With a winch speed limit below the needed one it saturates and says when and by how much.
TEST(HeaveCompensator, ASpeedLimitBelowTheNeededOneSaturatesAndIsReported) {
  HeaveCompensatorSettings s = Stable();
  s.max_speed = 0.3;  // m/s; the wave needs 0.63
  const AhcRun r = Simulate(s);
  const auto& spans = r.comp.saturation();
  ASSERT_FALSE(spans.empty());
  double saturated = 0.0, shortfall = 0.0;
  for (const SaturationSpan& span : spans) {
    EXPECT_TRUE(span.speed);
    EXPECT_FALSE(span.power);
    saturated += span.end - span.start;
    shortfall = std::max(shortfall, span.max_shortfall);
  }
  std::printf(
      "[measured] AHC at 0.3 m/s: %zu spans, %.1f s of 90 s saturated, shortfall up to %.3f m, "
      "residual %.3f m\n",
      spans.size(), saturated, shortfall, r.residual);
  // The winch lags the command for most of every wave period.
  EXPECT_GT(saturated, 45.0);
  EXPECT_GT(spans.back().end, 89.0);
  EXPECT_GT(shortfall, 0.05);
  EXPECT_GT(r.residual, 0.1);
}

// The power limit: a 100 kN line at 20 kW moves at most 0.2 m/s.
TEST(HeaveCompensator, APowerLimitHoldsTheSpeedAtPowerOverLoad) {
  HeaveCompensatorSettings s = Stable();
  s.max_power = 20e3;
  HeaveCompensator c(s, 1e-3, 0.0, 0.0);
  double fastest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    c.Step(-5.0, 0.0, 0.0, 1e5);  // the hook 5 m low: pay in as fast as allowed
    fastest = std::max(fastest, std::abs(c.speed()));
  }
  EXPECT_NEAR(fastest, 0.2, 1e-12);
  ASSERT_FALSE(c.saturation().empty());
  EXPECT_TRUE(c.saturation().front().power);
}

// The delay: an error at t = 0 moves the actuator only after 0.2 s.
TEST(HeaveCompensator, TheCommandWaitsOutTheDelay) {
  HeaveCompensatorSettings s = Stable();
  HeaveCompensator c(s, 1e-3, 10.0, 0.0);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(c.Step(-1.0, 0.0, 0.0, 0.0), 10.0) << k;
  EXPECT_LT(c.Step(-1.0, 0.0, 0.0, 0.0), 10.0);  // pays in: the hook is low
}

}  // namespace
}  // namespace liftplan
