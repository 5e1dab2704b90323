// A target vessel's RAOs read from a file (a WAMIT .4 or a CSV table, as BEM tools write them)
// instead of the box barge of its hull: the compiler's keys and refusals, and the target's deck
// point heave (engine/waves/environment.h TargetPointHeave) against the table's response written
// out by hand. The scene: tests/data/waves/waves_target.yaml with its target's lines replaced.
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
#include "engine/waves/environment.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kData = fs::path(LIFTPLAN_SOURCE_DIR) / "tests/data/waves";

std::string FileText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// waves_target.yaml in `dir` with lines 18-22 (the target's deck height, hull, at, heading and
// rao) replaced by `target` (one or more lines), beside the crane vessel's RAO file.
std::string WriteScene(const fs::path& dir, const std::string& target) {
  std::string text = FileText(kData / "waves_target.yaml");
  for (int line = 22; line > 18; --line) text = WithLine(text, line, "#");
  text = WithLine(text, 18, target);
  fs::copy_file(kData / "waves_unit_heave.csv", dir / "waves_unit_heave.csv",
                fs::copy_options::overwrite_existing);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << text;
  return scene.string();
}

// The table below, amplitude `amp` and phase `phase_deg` of heave and roll (deg/m) at every
// period and heading, as CSV and as WAMIT's .4 (ULEN 2 m: its rotations are written times ULEN).
const double kHeave = 0.8, kHeavePhaseDeg = -30.0, kRollDegPerM = 1.5, kRollPhaseDeg = 60.0;
const double kUlen = 2.0;

void WriteTables(const fs::path& dir) {
  std::ofstream csv(dir / "supply.csv");
  csv << "period_s,heading_deg,surge,surge_phase_deg,sway,sway_phase_deg,heave,heave_phase_deg,"
         "roll_deg,roll_phase_deg,pitch_deg,pitch_phase_deg,yaw_deg,yaw_phase_deg\n";
  std::ofstream wamit(dir / "supply.4");
  for (double heading : {0.0, 90.0, 180.0}) {
    for (double period : {4.0, 10.0, 20.0}) {
      csv << period << "," << heading << ",0,0,0,0," << kHeave << "," << kHeavePhaseDeg << ","
          << kRollDegPerM << "," << kRollPhaseDeg << ",0,0,0,0\n";
      const auto line = [&](int dof, double mod, double pha) {
        const double re = mod * std::cos(pha * kPi / 180.0), im = mod * std::sin(pha * kPi / 180.0);
        wamit << period << " " << heading << " " << dof << " " << mod << " " << pha << " " << re
              << " " << im << "\n";
      };
      line(1, 0.0, 0.0);
      line(2, 0.0, 0.0);
      line(3, kHeave, kHeavePhaseDeg);
      // Roll in rad/m, non-dimensional: times ULEN.
      line(4, kRollDegPerM * kPi / 180.0 * kUlen, kRollPhaseDeg);
      line(5, 0.0, 0.0);
      line(6, 0.0, 0.0);
    }
  }
}

SceneModel Compile(const std::string& scene, Diagnostics& diag) {
  std::optional<SceneModel> m = CompileScene(scene, {}, diag);
  if (m) CheckEnvironment(*m, diag);
  return m ? *m : SceneModel{};
}

// In the regular head sea (1 m, 10 s) the target, heading 0 deg at (20 m, 40 m), takes the
// waves at 180 deg from its bow. A point (x, y, z) of its deck, its RAOs about `reference`
// (rx, ry, 0), heaves a (H3 + H4 (y - ry)) e^(i (w t - k (X cos b + Y sin b))) with (X, Y) the
// reference point in the crane vessel's frame: the table's heave and roll, whose values are
// the same at every heading and period. Amplitude and phase from a projection over whole
// periods after the build-up, and every sample.
TEST(TargetRaoFile, TheDeckPointHeavesAsTheFilesRaosAtTheirReferencePoint) {
  for (const char* file : {"supply.csv", "supply.4"}) {
    TempFolder tmp("target_rao");
    WriteTables(tmp.path());
    const std::string ulen = std::string(file) == "supply.4" ? ", ulen: 2 m" : "";
    const std::string scene = WriteScene(
        tmp.path(), std::string("      at: [20 m, 40 m, 0 m]\n      reference: [4 m, -2 m, 0 m]\n"
                                "      rao: {file: ") +
                        file + ulen + "}");
    Diagnostics diag;
    const SceneModel m = Compile(scene, diag);
    ASSERT_FALSE(diag.HasErrors()) << diag.Format();
    ASSERT_EQ(m.environment.targets.size(), 1u);
    const TargetVessel& v = m.environment.targets[0];
    EXPECT_EQ(v.rao, std::string(file) == "supply.4" ? RaoSource::kWamit4 : RaoSource::kCsv);
    EXPECT_EQ(v.hull_size, Eigen::Vector3d::Zero());

    const Eigen::Vector3d point(10.0, 5.0, 3.0);
    SampledSeries heave;
    ASSERT_TRUE(TargetPointHeave(m, 0, point, 0.05, heave, diag)) << diag.Format();

    const std::complex<double> h3 = std::polar(kHeave, kHeavePhaseDeg * kPi / 180.0);
    const std::complex<double> h4 =
        std::polar(kRollDegPerM * kPi / 180.0, kRollPhaseDeg * kPi / 180.0);
    const double w = 2.0 * kPi / 10.0, k = w * w / 9.80665, beta = kPi;
    const double X = 20.0 + 4.0, Y = 40.0 - 2.0;
    const double shift = -k * (X * std::cos(beta) + Y * std::sin(beta));
    const std::complex<double> expected =
        0.5 * (h3 + h4 * (point.y() - (-2.0))) * std::polar(1.0, shift);

    const HarmonicFit fit = FitHarmonic(heave.values, heave.dt, w, 20.0, 40.0, expected);
    const int n = fit.samples;
    const double worst = fit.worst;
    ASSERT_EQ(n, 400);
    const std::complex<double> fitted = fit.amplitude;
    std::printf(
        "[measured] %s: deck point heave %.4f m at %.2f deg (by hand %.4f m at %.2f deg); "
        "largest sample difference %.2e m\n",
        file, std::abs(fitted), std::arg(fitted) * 180.0 / kPi, std::abs(expected),
        std::arg(expected) * 180.0 / kPi, worst);
    EXPECT_GT(std::abs(expected), 0.3);
    EXPECT_NEAR(std::abs(fitted), std::abs(expected), 2e-3 * std::abs(expected));
    EXPECT_NEAR(std::remainder(std::arg(fitted) - std::arg(expected), 2.0 * kPi), 0.0, 3e-3);
    // The motion turns the point by the sampled roll; the sum above is its linearisation.
    EXPECT_LT(worst, 5e-3 * std::abs(expected));
    EXPECT_EQ(heave.values.front(), 0.0);  // the build-up starts from rest
  }
}

TEST(TargetRaoFile, KeysThatGoOnlyWithTheBoxBargeOrOnlyWithAFileAreRefused) {
  TempFolder tmp("target_rao_refused");
  WriteTables(tmp.path());
  const struct {
    std::string target;
    std::string message;
  } cases[] = {
      {"      at: [20 m, 40 m, 0 m]\n      hull: {length: 60 m, beam: 16 m, depth: 7 m}\n"
       "      rao: {file: supply.csv}",
       ":19:13: error: environment: target 'supply': hull: only the box-barge method reads the "
       "hull; RAOs from a file need none"},
      {"      deck_height: 3 m\n      at: [20 m, 40 m, 0 m]\n      rao: {file: supply.csv}",
       ":18:20: error: environment: target 'supply': deck_height: only the box-barge method "
       "reads the hull; RAOs from a file need none"},
      {"      at: [20 m, 40 m, 0 m]\n      hull: {length: 60 m, beam: 16 m, depth: 7 m}\n"
       "      reference: [0 m, 0 m, 0 m]\n      rao: {method: box_barge, kg: 4 m}",
       ":20:18: error: environment: target 'supply': reference: the box barge's RAOs are about "
       "its waterplane centre; a reference point goes with RAOs from a file"},
      {"      at: [20 m, 40 m, 0 m]\n      rao: {file: supply.csv, method: box_barge}",
       ":19:12: error: environment: target 'supply': rao: expected either 'file' (a WAMIT .4 or "
       "CSV RAO table) or 'method: box_barge', found both"},
      {"      at: [20 m, 40 m, 0 m]\n      rao: {file: supply.csv, ulen: 2 m}",
       ":19:37: error: environment: target 'supply': rao: ulen: only a WAMIT '.4' file has a "
       "length scale"},
      {"      at: [20 m, 40 m, 0 m]\n      rao: {file: missing.4}",
       ":19:19: error: environment: target 'supply': rao: file: cannot read"},
  };
  for (const auto& c : cases) {
    const std::string scene = WriteScene(tmp.path(), c.target);
    Diagnostics diag;
    Compile(scene, diag);
    EXPECT_THAT(diag.Format(), HasSubstr(scene + c.message)) << c.target;
  }
  // A table that does not reach the heading the target takes the waves at: a head sea on
  // the crane vessel comes from 180 deg - 90 deg = 90 deg off the bow of a target heading
  // 90 deg, which a table of 0 deg alone does not hold.
  std::ofstream(tmp.path() / "bow_only.csv")
      << "period_s,heading_deg,surge,surge_phase_deg,sway,sway_phase_deg,heave,heave_phase_deg,"
         "roll_deg,roll_phase_deg,pitch_deg,pitch_phase_deg,yaw_deg,yaw_phase_deg\n"
         "4,0,0,0,0,0,1,0,0,0,0,0,0,0\n20,0,0,0,0,0,1,0,0,0,0,0,0,0\n";
  const std::string scene = WriteScene(
      tmp.path(),
      "      at: [20 m, 40 m, 0 m]\n      heading: 90 deg\n      rao: {file: bow_only.csv}");
  Diagnostics diag;
  Compile(scene, diag);
  EXPECT_THAT(diag.Format(), HasSubstr("does not cover the heading 90.0 deg")) << diag.Format();
  EXPECT_THAT(diag.Format(), HasSubstr("bow_only.csv")) << diag.Format();
}

TEST(TargetRaoFile, ATargetNoCompensatorHoldsToIsRefused) {
  // Read and then doing nothing would be worse than refused: it only moves a compensator's
  // reference.
  Diagnostics diag;
  const std::string scene = (kData / "waves_target.yaml").string();
  EXPECT_FALSE(CompileScene(scene, {{"cranes.crane.controllers.ahc.reference=earth"}}, diag));
  EXPECT_EQ(diag.Format(), scene +
                               ":17:5: error: environment: target 'supply': no heave_compensation "
                               "controller holds to it; a target is the reference of one, "
                               "'reference: {target: supply, point: [x, y, z]}'\n");
}

}  // namespace
}  // namespace liftplan
