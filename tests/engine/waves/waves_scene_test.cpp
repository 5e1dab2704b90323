// Waves in a scene: the `environment:` section (compile/environment.cpp), the RAO file read for
// every command (waves/environment.h, planner/cli/cli.cpp), and `simulate` in a sea state
// (planner/run/simulate.cpp, planner/run/simulate_dynamics.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/base/numbers.h"
#include "engine/compile/compiler.h"
#include "engine/compile/document.h"
#include "engine/waves/environment.h"
#include "engine/waves/spectrum.h"
#include "planner/run/simulate.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
const std::string kData = std::string(LIFTPLAN_SOURCE_DIR) + "/tests/data/waves/";

// A hook on a vessel winch over a post, as engine/compile/refusals_test.cpp, with a hull and an
// environment from line 4 on. Line numbers matter.
const char* kScene = R"(liftplan: 1
vessel:
  vertices: {winch: [0 m, 0 m, 0 m]}
  hull: {length: 100 m, beam: 30 m, depth: 10 m, center: [0 m, 0 m, 0 m]}
environment:
  waves: {type: jonswap, hs: 4 m, tp: 10 s, heading: 150 deg}
  seed: 7
  duration: 20 min
  rao: {method: box_barge, kg: 8 m}
cranes:
  c:
    base: [0 m, 0 m, 0 m]
    bodies:
      post:
        mass: 10 t
        shape: {box: [1 m, 1 m, 10 m]}
        sheaves: {top: {position: [0 m, 0 m, 10 m], axis: [0, 1, 0], diameter: 1 m}}
    hooks:
      hook:
        parent: vessel
        offset: [0.5 m, 0 m, 5 m]
        mass: 1 t
        shape: {sphere: 0.3 m}
        vertices: {top: [0 m, 0 m, 0 m]}
    actuators:
      winch: {type: winch, body: vessel, vertex: winch, speed: 1 m/s}
    ropes:
      hoist:
        path: [{winch: winch}, {sheave: top, on: post}, {thimble: top, on: hook}]
        ea: 1e8 N
plan:
  - name: hang
)";

std::string WithLine(int line, const std::string& text) {
  return liftplan::WithLine(kScene, line, text);
}

// The compiler's and the environment's messages for a scene text at tests/data/waves/scene.yaml (so
// that a relative RAO file name finds the fixtures); "" when it compiles.
std::string Errors(const std::string& text, SceneModel* out = nullptr) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(text, kData + "scene.yaml", {}, diag);
  std::optional<SceneModel> m;
  if (doc) m = CompileDocument(*doc, diag);
  if (m) CheckEnvironment(*m, diag);
  if (m && out) *out = *m;
  std::string s = diag.Format();
  // Messages name the file by its full path: keep only the name.
  for (size_t at; (at = s.find(kData)) != std::string::npos;) s.erase(at, kData.size());
  return s;
}

TEST(WavesScene, AnEnvironmentCompilesWithItsDefaults) {
  SceneModel m;
  ASSERT_EQ(Errors(kScene, &m), "");
  const Environment& e = m.environment;
  ASSERT_TRUE(e.present);
  EXPECT_EQ(e.waves, Environment::Waves::kJonswap);
  EXPECT_EQ(e.hs, 4.0);
  EXPECT_EQ(e.tp, 10.0);
  // DNV-RP-C205: Tp / sqrt(Hs) = 5 gives gamma 1, exactly as the waves layer's rule.
  EXPECT_EQ(e.gamma, DnvDefaultGamma(4.0, 10.0));
  EXPECT_EQ(e.gamma, 1.0);
  EXPECT_NEAR(e.heading, 150.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(e.seed, 7u);
  EXPECT_EQ(e.duration, 1200.0);
  EXPECT_EQ(e.build_up, 10.0);  // one peak period
  EXPECT_EQ(e.rao, Environment::RaoSource::kBoxBarge);
  EXPECT_EQ(e.kg, 8.0);
  // The box barge's RAOs are about its waterplane centre.
  EXPECT_EQ(e.reference.z(), 0.0);
}

TEST(WavesScene, TheDefaultGammaFollowsTheWavesLayerRule) {
  for (double tp : {6.0, 7.5, 8.5, 9.0, 12.0}) {
    SceneModel m;
    ASSERT_EQ(
        Errors(WithLine(6, "  waves: {type: jonswap, hs: 4 m, tp: " + std::to_string(tp) + " s}"),
               &m),
        "");
    EXPECT_EQ(m.environment.gamma, DnvDefaultGamma(4.0, tp)) << tp;
  }
}

TEST(WavesScene, BadValuesAreRefusedWhereTheyWereWritten) {
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: jonswap, hs: 4 m, tp: 10 s, gamma: 9}")),
            "scene.yaml:6:52: error: environment: waves: gamma: expected a peak enhancement "
            "factor from 1 (Pierson-Moskowitz) to 7, got '9'\n");
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: jonswap, hs: 4 m, tp: 10 s, spreading: 0.5}")),
            "scene.yaml:6:56: error: environment: waves: spreading: expected a cos-2s exponent s "
            "from 1 to 100 (leave it out for a long-crested sea), got '0.5'\n");
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: regulr, height: 2 m, period: 8 s}")),
            "scene.yaml:6:17: error: environment: waves: type: expected 'regular' or 'jonswap', "
            "got 'regulr'; did you mean 'regular'?\n");
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: regular, height: 2 m}")),
            "scene.yaml:6:10: error: environment: waves: missing key 'period' (expected the wave "
            "period such as '10 s')\n");
  EXPECT_EQ(Errors(WithLine(8, "  duration: 2 d")).substr(0, 40),
            "scene.yaml:8:13: error: environment: dur");
  EXPECT_EQ(Errors(WithLine(8, "  duration: 25 h")),
            "scene.yaml:8:13: error: environment: duration: expected at most 24 h, got '25 h'\n");
  EXPECT_EQ(Errors(WithLine(9, "  rao: {method: strip_theory, kg: 8 m}")),
            "scene.yaml:9:17: error: environment: rao: method: expected 'box_barge' (the "
            "simplified RAOs of a box hull), got 'strip_theory'\n");
  EXPECT_EQ(Errors(WithLine(9, "  rao: {method: box_barge, kg: 8 m, roll_damping: 120 %}")),
            "scene.yaml:9:51: error: environment: rao: roll_damping: expected a fraction of "
            "critical damping below 1 (such as '15 %'), got '120 %'\n");
  EXPECT_EQ(Errors(WithLine(9, "  rao: {file: hull.rao}")),
            "scene.yaml:9:15: error: environment: rao: file: expected a WAMIT '.4' file or a "
            "'.csv' RAO table, got 'hull.rao'\n");
  EXPECT_EQ(Errors(WithLine(9, "  rao: {file: missing.4}")),
            "scene.yaml:9:15: error: environment: rao: file: cannot read 'missing.4'\n");
}

TEST(WavesScene, UnknownAndUnhonouredKeysAreRefused) {
  EXPECT_EQ(Errors(WithLine(7, "  seed: 7\n  current: 1 m/s")),
            "scene.yaml:8:3: error: environment: unknown key 'current' (known keys: build_up, "
            "duration, rao, reference, seed, targets, waves)\n");
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: regular, height: 2 m, period: 8 s, hs: 3 m}")),
            "scene.yaml:6:52: error: environment: waves: unknown key 'hs' (known keys: heading, "
            "height, period, type)\n");
  // A reference point belongs to an RAO file; the box barge has its own.
  EXPECT_EQ(Errors(WithLine(9, "  rao: {method: box_barge, kg: 8 m}\n  reference: [0, 0, 0]")),
            "scene.yaml:10:14: error: environment: reference: the box barge's RAOs are about its "
            "waterplane centre; a reference point is given only with an RAO file\n");
}

TEST(WavesScene, OneMotionSourceOnly) {
  const std::string text = WithLine(3,
                                    "  vertices: {winch: [0 m, 0 m, 0 m]}\n"
                                    "  motion: {file: ../engine/engine_heave_10s.csv}");
  EXPECT_EQ(Errors(text),
            "scene.yaml:7:3: error: environment: the vessel already moves as its motion file "
            "prescribes; give either vessel.motion or an environment, not both\n");
}

TEST(WavesScene, TheBoxBargeNeedsAStableHullThroughTheWaterline) {
  EXPECT_EQ(Errors(WithLine(4,
                            "  hull: {length: 100 m, beam: 30 m, depth: 10 m, center: [0 m, "
                            "0 m, 6 m]}")),
            "scene.yaml:9:17: error: environment: rao: method: box_barge needs the hull to cross "
            "the waterline (z = 0 of the vessel frame), but vessel.hull spans z = 1.000000 m to "
            "11.000000 m\n");
  // Draft 5 m, beam 30 m: KB 2.5 m + BM 15 m = 17.5 m; KG 20 m leaves GM -2.5 m.
  EXPECT_EQ(Errors(WithLine(9, "  rao: {method: box_barge, kg: 20 m}")),
            "scene.yaml:9:8: error: environment: rao: kg: the box barge (beam 30.0 m, draft "
            "5.00 m) has a metacentric height GM = KB + BM - KG = -2.50 m with kg 20.00 m: "
            "expected a stable hull (GM > 0)\n");
}

TEST(WavesScene, TheRaoFileIsReadByEveryCommand) {
  // A malformed `.4` file: every command refuses it at its line and column, check included.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "liftplan_waves_rao";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "bad.4");
    f << "10.0 180.0 3 1.0 0.0 1.0 0.0\n10.0 180.0 x 1.0 0.0 1.0 0.0\n";
  }
  std::string scene = WithLine(9, "  rao: {file: bad.4}");
  {
    std::ofstream f(dir / "scene.yaml");
    f << scene;
  }
  const std::string path = (dir / "scene.yaml").string();
  for (const char* command : {"check", "solve", "simulate"}) {
    const CliRun run = Cli({command, path});
    EXPECT_EQ(run.code, kExitBadInput) << command;
    EXPECT_THAT(run.err, HasSubstr((dir / "bad.4").string() + ":2:")) << command << run.err;
    EXPECT_EQ(run.out, "") << command;
  }
  std::filesystem::remove_all(dir);
}

TEST(WavesScene, ThePeakPeriodAndHeadingMustLieInTheRaoTable) {
  EXPECT_EQ(Errors(WithLine(6, "  waves: {type: regular, height: 1 m, period: 45 s}")),
            "scene.yaml:6:10: error: environment: waves: the period 45.00 s lies outside the RAO "
            "table's periods (1.00 s to 40.00 s of box_barge)\n");
  const std::string file = WithLine(9, "  rao: {file: waves_unit_heave.csv}");
  EXPECT_EQ(Errors(file), "");
  // A table of 0 to 180 deg covers every heading (mirrored); one of 0 to 90 deg does not.
  std::string text = file;
  text.replace(text.find("waves_unit_heave.csv"), 20, "waves_quarter.csv");
  EXPECT_EQ(Errors(text),
            "scene.yaml:6:10: error: environment: waves: the RAO table waves_quarter.csv does "
            "not cover the heading 150.0 deg (it holds 0.0 to 90.0 deg)\n");
}

}  // namespace
}  // namespace liftplan

namespace liftplan {
namespace {

// The RAOs' phases are those of the wave at the point they are given about: the vessel of
// waves_compensation.yaml heaves on a unit heave RAO given about (X, 0, 0), in the regular head
// sea (1 m, 10 s, heading 180 deg), so its heave is 0.5 cos(w t - k X cos 180 deg): the crest
// reaches a point forward of the origin first. Amplitude and phase from a projection over two
// whole periods after the build-up.
TEST(WavesMotion, TheRaosPhaseIsThatOfTheWaveAtTheirReferencePoint) {
  const std::string scene = std::string(LIFTPLAN_TEST_DATA_DIR) + "/waves/waves_compensation.yaml";
  for (const double x : {0.0, -20.0, 35.0}) {
    Diagnostics diag;
    const std::optional<SceneModel> m = CompileScene(
        scene, {Override{"environment.reference=[" + std::to_string(x) + " m, 0 m, 0 m]"}}, diag);
    ASSERT_TRUE(m) << diag.Format();
    RaoTable table;
    ASSERT_TRUE(EnvironmentRaos(*m, table, diag)) << diag.Format();
    const MotionSeries motion = EnvironmentMotion(*m, table, 0.05);
    const double w = 2.0 * kPi / 10.0, k = w * w / 9.80665;
    double c = 0.0, s = 0.0;
    int n = 0;
    for (size_t i = 0; i < motion.time.size(); ++i) {
      const double t = motion.time[i];
      if (t < 20.0 - 1e-9 || t > 40.0 - 1e-9) continue;
      c += motion.q[i][2] * std::cos(w * t);
      s += motion.q[i][2] * std::sin(w * t);
      ++n;
    }
    ASSERT_GT(n, 100);
    const std::complex<double> fitted = 2.0 / n * std::complex<double>(c, -s);
    const double phase = k * x;  // -k x cos(180 deg)
    std::printf(
        "[measured] RAO reference x = %.0f m: heave %.4f m at %.2f deg (expected 0.5 m at "
        "%.2f deg)\n",
        x, std::abs(fitted), std::arg(fitted) * 180.0 / kPi,
        std::remainder(phase, 2.0 * kPi) * 180.0 / kPi);
    EXPECT_NEAR(std::abs(fitted), 0.5, 2e-3) << x;
    EXPECT_NEAR(std::remainder(std::arg(fitted) - phase, 2.0 * kPi), 0.0, 5e-3) << x;
  }
}

}  // namespace
}  // namespace liftplan
