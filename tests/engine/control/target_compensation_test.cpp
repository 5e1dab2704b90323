// Heave compensation relative to a target vessel's deck (a supply vessel alongside): the target's
// motion in the crane vessel's sea (engine/waves/environment.h TargetPointHeave) and the
// compensator holding the load above its deck point in `simulate` (planner/
// simulate_compensation.h). The scene: tests/data/waves/waves_target.yaml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/base/numbers.h"
#include "engine/compile/compiler.h"
#include "engine/waves/box_barge.h"
#include "engine/waves/environment.h"
#include "planner/run/simulate.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using ::testing::HasSubstr;

const std::string kScene = std::string(LIFTPLAN_SOURCE_DIR) + "/tests/data/waves/waves_target.yaml";

SceneModel CompileWith(const std::vector<Override>& overrides) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(kScene, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

std::string Errors(const std::vector<Override>& overrides) {
  Diagnostics diag;
  const std::optional<SceneModel> m = CompileScene(kScene, overrides, diag);
  if (m) CheckEnvironment(*m, diag);
  return diag.Format();
}

const MotionResult& MotionOf(const SimulatedStep& s, const std::string& name) {
  for (const MotionResult& mr : s.dynamics.motions) {
    if (mr.name == name) return mr;
  }
  ADD_FAILURE() << "no motion of " << name;
  return s.dynamics.motions.front();
}

std::vector<SimulatedStep> RunScene(const SceneModel& m, std::ostream* csv = nullptr) {
  SimulateOptions o;
  o.dt_sec = 2e-3;
  std::vector<SimulatedStep> steps;
  std::ostringstream err;
  EXPECT_EQ(SimulatePlan(m, o, steps, csv, err), kExitOk) << err.str();
  return steps;
}

// The deck point's heave in the regular wave (1 m, 10 s) against the RAO response written out by
// hand: a (H3 + H4 y - H5 x) e^(i (w t - k (X cos b + Y sin b))) with the box barge's RAOs of the
// target's hull at the heading relative to its bow, (x, y) the point from its waterplane centre
// and (X, Y) that centre in the crane vessel's frame; amplitude and phase from a projection over
// whole periods after the build-up, and every sample.
TEST(TargetCompensation, TheDeckPointHeavesAsItsRaoAtItsPosition) {
  // The target's heading, and its hull's centre forward of its origin (the waterplane centre
  // then lies at at + Rz(heading) (cx, 0) in the crane vessel's frame).
  for (const auto& [heading_deg, cx] : {std::pair{0.0, 0.0}, std::pair{30.0, 5.0}}) {
    const SceneModel m = CompileWith(
        {{"environment.targets.supply.heading=" + std::to_string(heading_deg) + " deg"},
         {"environment.targets.supply.hull.center=[" + std::to_string(cx) + " m, 0 m, -0.5 m]"}});
    ASSERT_EQ(m.environment.targets.size(), 1u);
    const TargetVessel& v = m.environment.targets[0];
    const Eigen::Vector3d point(10.0, 5.0, 3.0);
    SampledSeries heave;
    Diagnostics diag;
    ASSERT_TRUE(TargetPointHeave(m, 0, point, 0.05, heave, diag)) << diag.Format();

    BoxBarge b;
    b.length = 60.0;
    b.beam = 16.0;
    b.draft = 4.0;
    b.kg = 4.0;
    const double psi = heading_deg * kPi / 180.0, beta = kPi;
    const RaoTable t = BoxBargeRaos(b, {10.0}, {beta - psi});
    const std::complex<double> h = t.At(2, 10.0, beta - psi) + t.At(3, 10.0, beta - psi) * 5.0 -
                                   t.At(4, 10.0, beta - psi) * (10.0 - cx);
    const double w = 2.0 * kPi / 10.0, k = w * w / 9.80665;
    const double X = 20.0 + cx * std::cos(psi), Y = 40.0 + cx * std::sin(psi);
    const double shift = -k * (X * std::cos(beta) + Y * std::sin(beta));
    const std::complex<double> expected = 0.5 * h * std::polar(1.0, shift);

    const HarmonicFit fit = FitHarmonic(heave.values, heave.dt, w, 20.0, 40.0, expected);
    const int n = fit.samples;
    const double worst = fit.worst;
    ASSERT_EQ(n, 400);
    const std::complex<double> fitted = fit.amplitude;
    std::printf(
        "[measured] target heading %.0f deg, hull centre %.0f m forward: deck point heave %.4f m "
        "at %.2f deg (RAO %.4f m at "
        "%.2f deg, position shift %.2f deg); largest sample difference %.2e m\n",
        heading_deg, cx, std::abs(fitted), std::arg(fitted) * 180.0 / kPi, std::abs(expected),
        std::arg(expected) * 180.0 / kPi, shift * 180.0 / kPi, worst);
    EXPECT_GT(std::abs(expected), 0.1);
    EXPECT_NEAR(std::abs(fitted), std::abs(expected), 2e-3 * std::abs(expected) + 1e-4);
    EXPECT_NEAR(std::remainder(std::arg(fitted) - std::arg(expected), 2.0 * kPi), 0.0, 3e-3);
    // Sample by sample within 0.5 % of the amplitude: the motion rotates the point by the sampled
    // angles (VesselMotion), the RAO sum above is their linearisation.
    EXPECT_LT(worst, 5e-3 * std::abs(expected));
    // Before the build-up's end it ramps up from rest.
    EXPECT_EQ(heave.values.front(), 0.0);
    EXPECT_GT(v.hull_size.x(), 0.0);
  }
}

// With the compensator held to the deck point, the load's heave relative to the deck is cut by
// at least 90 % against the uncompensated run, within the winch's limits; in earth axes the load
// then moves with the deck.
TEST(TargetCompensation, TheLoadFollowsTheDeckPoint) {
  const SceneModel on = CompileWith({});
  const SceneModel off = CompileWith({{"cranes.crane.controllers.ahc.active=false"}});
  ASSERT_EQ(on.heave_compensators.size(), 1u);
  EXPECT_EQ(on.heave_compensators[0].target, 0);
  const std::vector<SimulatedStep> a = RunScene(on), b = RunScene(off);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  const MotionResult& with = MotionOf(a[0], "payload");
  const MotionResult& without = MotionOf(b[0], "payload");
  const MotionResult& deck = MotionOf(a[0], "crane.ahc.deck_point");
  EXPECT_EQ(with.relative_to, "crane.ahc");
  EXPECT_EQ(with.relative_target, "supply");
  EXPECT_EQ(without.relative_to, "crane.ahc");
  std::printf(
      "[measured] compensation relative to the supply deck, 1 m 10 s: relative heave of the load "
      "max %.4f m (sigma %.4f m) with, %.4f m (sigma %.4f m) without (%.1f %% taken out); "
      "deck point heave amplitude %.4f m, compensated load's earth heave amplitude %.4f m, "
      "uncompensated %.4f m\n",
      with.relative_max, with.relative_sigma, without.relative_max, without.relative_sigma,
      100.0 * (1.0 - with.relative_max / without.relative_max), deck.heave_amplitude,
      with.heave_amplitude, without.heave_amplitude);
  EXPECT_GT(without.relative_max, 0.2);
  EXPECT_LT(with.relative_max, 0.1 * without.relative_max);
  EXPECT_TRUE(a[0].dynamics.saturation.empty());
  // In earth axes: the compensated load heaves as the deck, not as the crane vessel (0.5 m).
  EXPECT_NEAR(with.heave_amplitude, deck.heave_amplitude, 0.1 * deck.heave_amplitude);
  EXPECT_NEAR(without.heave_amplitude, 0.5, 0.03);
  EXPECT_GT(std::abs(deck.heave_amplitude - 0.5), 0.05);
}

// The same scene gives the same records bit for bit; in an irregular sea the same seed gives the
// same deck heave, another seed another.
TEST(TargetCompensation, TheSameSeedGivesTheSameRecords) {
  const SceneModel m = CompileWith({});
  std::ostringstream csv1, csv2;
  RunScene(m, &csv1);
  RunScene(m, &csv2);
  EXPECT_GT(csv1.str().size(), 1000u);
  EXPECT_EQ(csv1.str(), csv2.str());
  EXPECT_THAT(csv1.str().substr(0, csv1.str().find('\n')),
              HasSubstr("crane.ahc.deck_point.earth_z[m],payload.relative_z[m]"));

  SceneModel irregular = m;
  Environment& e = irregular.environment;
  e.waves = Environment::Waves::kJonswap;
  e.hs = 2.0;
  e.tp = 9.0;
  e.gamma = 3.3;
  e.duration = 600.0;
  e.seed = 7;
  const Eigen::Vector3d point(10.0, 0.0, 3.0);
  SampledSeries x, y, z;
  Diagnostics diag;
  ASSERT_TRUE(TargetPointHeave(irregular, 0, point, 0.05, x, diag));
  ASSERT_TRUE(TargetPointHeave(irregular, 0, point, 0.05, y, diag));
  e.seed = 8;
  ASSERT_TRUE(TargetPointHeave(irregular, 0, point, 0.05, z, diag));
  ASSERT_EQ(x.values.size(), y.values.size());
  EXPECT_GT(x.values.size(), 10000u);
  EXPECT_EQ(x.values, y.values);
  EXPECT_NE(x.values, z.values);
}

TEST(TargetCompensation, IsRefusedWhereItCannotBeHonoured) {
  EXPECT_THAT(Errors({{"cranes.crane.controllers.ahc.reference.target=tug"}}),
              HasSubstr("--set:1:47: error: crane 'crane', controller 'ahc': "
                        "reference: target: expected a target of environment: targets, got 'tug'"));
  EXPECT_THAT(Errors({{"cranes.crane.controllers.ahc.reference=deck"}}),
              HasSubstr("reference: expected 'earth' or {target: NAME, point: [x, y, z]}, got "
                        "'deck'"));
  EXPECT_THAT(Errors({{"environment.targets.supply.rao.method=wamit"}}),
              HasSubstr("environment: target 'supply': rao: method: expected 'box_barge', got "
                        "'wamit'"));
  EXPECT_THAT(Errors({{"environment.targets.supply.rao.file=supply.4"}}),
              HasSubstr("environment: target 'supply': rao: expected either 'file' (a WAMIT .4 "
                        "or CSV RAO table) or 'method: box_barge', found both"));
  EXPECT_THAT(Errors({{"environment.targets.supply.rao.kg=12 m"}}),
              HasSubstr("environment: target 'supply': rao: kg: the box barge (beam 16.0 m, draft "
                        "4.00 m) has a metacentric height GM"));
  EXPECT_THAT(Errors({{"environment.targets.supply.deck_height=8 m"}}),
              HasSubstr("environment: target 'supply': hull: box_barge needs the hull to cross the "
                        "waterline"));
  EXPECT_THAT(Errors({{"environment.targets.supply.draft=4 m"}}),
              HasSubstr("--set:1:28: error: environment: target 'supply': unknown key 'draft'"));
}

}  // namespace
}  // namespace liftplan
