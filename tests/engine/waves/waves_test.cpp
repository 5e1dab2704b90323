// Sea states, their synthesis and the vessel's response through RAOs (engine/waves/).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/waves/box_barge.h"
#include "engine/waves/rao.h"
#include "engine/waves/sea_state.h"
#include "engine/waves/spectrum.h"
#include "engine/waves/statistics.h"
#include "engine/waves/vessel_motion.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// integral of f over [a, b] by Simpson's rule on n panels (n even).
template <class F>
double Simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// Forward DFT X_j = sum_k x_k e^(-2 pi i j k / N), N a power of two: recursive radix 2.
void Fft(std::vector<std::complex<double>>& x) {
  const size_t n = x.size();
  if (n == 1) return;
  std::vector<std::complex<double>> even(n / 2), odd(n / 2);
  for (size_t k = 0; k < n / 2; ++k) {
    even[k] = x[2 * k];
    odd[k] = x[2 * k + 1];
  }
  Fft(even);
  Fft(odd);
  for (size_t k = 0; k < n / 2; ++k) {
    const std::complex<double> t = std::polar(1.0, -2 * kPi * static_cast<double>(k) / n) * odd[k];
    x[k] = even[k] + t;
    x[k + n / 2] = even[k] - t;
  }
}

double Variance(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  return var / static_cast<double>(x.size());
}

TEST(WaveSpectrum, PiersonMoskowitzHoldsHsSquaredOverSixteen) {
  const WaveSpectrum pm{4.0, 10.0, 1.0};
  // Above 200 rad/s the spectrum holds 5/16 Hs^2 wp^4 / (4 200^4), about 1e-10 m^2.
  const double m0 = Simpson([&](double w) { return pm.Density(w); }, 1e-3, 200.0, 2000000);
  EXPECT_NEAR(m0, 4.0 * 4.0 / 16.0, 1e-8);  // analytic: Hs^2 / 16
}

// DNV's A_g = 1 - 0.287 ln g keeps m0 within about 1 % of Hs^2 / 16 (DNV-RP-C205 3.5.5.3).
TEST(WaveSpectrum, JonswapNormalisationKeepsHs) {
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    const WaveSpectrum s{5.0, 10.5, gamma};
    const double m0 = Simpson([&](double w) { return s.Density(w); }, 1e-3, 20.0, 200000);
    EXPECT_NEAR(4.0 * std::sqrt(m0) / 5.0, 1.0, 0.01) << "gamma " << gamma;
  }
  // The peak is at wp.
  const WaveSpectrum s{5.0, 10.5, 3.3};
  const double wp = 2 * kPi / 10.5;
  EXPECT_GT(s.Density(wp), s.Density(wp * 0.99));
  EXPECT_GT(s.Density(wp), s.Density(wp * 1.01));
}

TEST(WaveSpectrum, DnvDefaultGamma) {
  EXPECT_EQ(DnvDefaultGamma(4.0, 7.2), 5.0);   // Tp / sqrt(Hs) = 3.6
  EXPECT_EQ(DnvDefaultGamma(4.0, 10.0), 1.0);  // = 5
  EXPECT_NEAR(DnvDefaultGamma(4.0, 8.6), std::exp(5.75 - 1.15 * 4.3), 1e-12);
  EXPECT_NEAR(DnvDefaultGamma(5.0, 10.5), std::exp(5.75 - 1.15 * 10.5 / std::sqrt(5.0)), 1e-12);
}

TEST(WaveSpreading, Cos2sIntegratesToOneAndIsSampledSymmetrically) {
  for (double s : {1.0, 4.0, 15.0}) {
    EXPECT_NEAR(Simpson([&](double t) { return Cos2sSpreading(s, t); }, -kPi, kPi, 20000), 1.0,
                1e-9);
    const Cos2sSampler sampler(s);
    EXPECT_NEAR(sampler.Quantile(0.5), 0.0, 1e-9);
    EXPECT_NEAR(sampler.Quantile(0.2), -sampler.Quantile(0.8), 1e-9);
    // The quantile inverts the distribution: the energy below Quantile(0.9) is 0.9.
    const double t90 = sampler.Quantile(0.9);
    EXPECT_NEAR(Simpson([&](double t) { return Cos2sSpreading(s, t); }, -kPi, t90, 20000), 0.9,
                1e-6);
  }
}

// Acceptance: a 3-hour JONSWAP record has Hs = 4 sqrt(m0) within 2 % and its spectral peak
// within one frequency bin of Tp; the same seed gives the same record bit for bit.
TEST(WaveRecord, ThreeHourJonswapHasItsHsAndPeak) {
  const double hs = 5.0, tp = 10.5, duration = 3 * 3600.0;
  const IrregularSea sea{{hs, tp, DnvDefaultGamma(hs, tp)}, 180 * kDeg, 0.0};
  const WaveRecord record = Irregular(sea, duration, 2026);
  const std::vector<std::complex<double>> one(record.components.size(), 1.0);
  const SampledSeries eta = SampleResponse(record, one, 0.1);
  ASSERT_EQ(eta.values.size(), 131072u);
  EXPECT_NEAR(eta.dt, duration / 131072.0, 1e-12);
  const double hs_record = 4.0 * std::sqrt(Variance(eta.values));
  std::printf(
      "[measured] 3 h JONSWAP Hs %.2f m Tp %.1f s: record Hs %.4f m (%+.2f %%), %zu components\n",
      hs, tp, hs_record, 100 * (hs_record / hs - 1), record.components.size());
  EXPECT_NEAR(hs_record / hs, 1.0, 0.02);
  // The FFT sum is the direct sum.
  for (size_t k : {0ul, 777ul, 65536ul, 131071ul}) {
    EXPECT_NEAR(eta.values[k], Elevation(record, static_cast<double>(k) * eta.dt), 1e-9) << k;
  }
  // Spectral peak of the record: its periodogram (an FFT written here, apart from the
  // library's) in bands of 8 bins of 2 pi / T (4.65e-3 rad/s each); the band with the most
  // energy holds wp or is next to the one that does.
  const double dw = 2 * kPi / duration;
  std::vector<std::complex<double>> x(eta.values.begin(), eta.values.end());
  Fft(x);
  const size_t band = 8;
  std::vector<double> energy(x.size() / 2 / band, 0.0);
  for (size_t j = 1; j < x.size() / 2; ++j) energy[j / band] += std::norm(x[j]);
  size_t peak = 0;
  for (size_t b = 0; b < energy.size(); ++b) {
    if (energy[b] > energy[peak]) peak = b;
  }
  const double wp = 2 * kPi / tp;
  const double peak_centre = (static_cast<double>(peak * band) + 0.5 * band) * dw;
  std::printf("[measured] record peak band at %.4f rad/s, wp %.4f rad/s, band %.4f rad/s\n",
              peak_centre, wp, band * dw);
  EXPECT_LE(std::abs(peak_centre - wp), 1.5 * band * dw);
  // Same seed, same record; another seed, another record.
  const SampledSeries again = SampleResponse(Irregular(sea, duration, 2026), one, 0.1);
  EXPECT_EQ(again.values, eta.values);
  const SampledSeries other = SampleResponse(Irregular(sea, duration, 2027), one, 0.1);
  EXPECT_NE(other.values, eta.values);
}

// A table of heave RAOs (unit below 6 s ... rising to 1 in long waves) and the others zero.
RaoTable HeaveTable() {
  RaoTable t;
  t.periods = {4, 6, 8, 10, 12, 14, 20, 30};
  t.headings = {0, 90 * kDeg, 180 * kDeg};
  const double heave[8] = {0.05, 0.2, 0.45, 0.7, 0.85, 0.95, 1.0, 1.0};
  const double phase[8] = {-80, -60, -40, -20, -10, -5, 0, 0};
  for (auto& v : t.values) v.assign(t.periods.size() * t.headings.size(), 0.0);
  for (size_t h = 0; h < 3; ++h) {
    for (size_t p = 0; p < 8; ++p) t.values[2][h * 8 + p] = std::polar(heave[p], phase[p] * kDeg);
  }
  return t;
}

// Acceptance: through a table RAO the response spectrum's m0 matches the integral of
// |RAO|^2 S(w) within 2 %.
TEST(VesselResponse, ResponseVarianceIsTheIntegralOfRaoSquaredTimesTheSpectrum) {
  const RaoTable table = HeaveTable();
  const IrregularSea sea{{3.0, 9.0, 3.3}, 150 * kDeg, 0.0};
  const double duration = 3 * 3600.0;
  const WaveRecord record = Irregular(sea, duration, 7);
  const MotionSeries motion = VesselMotion(table, record, 0.1);
  std::vector<double> heave;
  for (const auto& q : motion.q) heave.push_back(q[2]);
  const double expected = Simpson(
      [&](double w) {
        return std::norm(table.At(2, 2 * kPi / w, sea.heading)) * sea.spectrum.Density(w);
      },
      0.5 * sea.spectrum.PeakFrequency(), 6 * sea.spectrum.PeakFrequency(), 20000);
  const double measured = Variance(heave);
  std::printf("[measured] heave m0 %.5f m^2, integral |RAO|^2 S %.5f m^2 (%+.2f %%)\n", measured,
              expected, 100 * (measured / expected - 1));
  EXPECT_NEAR(measured / expected, 1.0, 0.02);
  for (const auto& q : motion.q) {
    EXPECT_EQ(q[0], 0.0);
    EXPECT_EQ(q[3], 0.0);
  }
}

// A regular wave through a table RAO: the response is A |H| cos(w t + arg H), H interpolated
// between the table's periods on modulus and phase.
TEST(VesselResponse, RegularWaveThroughATableRao) {
  const RaoTable table = HeaveTable();
  const WaveRecord record = Regular({2.0, 9.0, 180 * kDeg}, 60.0);
  const MotionSeries m = VesselMotion(table, record, 0.05);
  const std::complex<double> h = table.At(2, 9.0, 180 * kDeg);
  EXPECT_NEAR(std::abs(h), 0.5 * (0.45 + 0.7), 1e-12);
  EXPECT_NEAR(std::arg(h), -30 * kDeg, 1e-12);
  const double w = 2 * kPi / 9.0;
  for (size_t k = 0; k < m.time.size(); k += 97) {
    EXPECT_NEAR(m.q[k][2], 1.0 * std::abs(h) * std::cos(w * m.time[k] + std::arg(h)), 1e-12);
  }
}

// The RAOs of a point off the origin: the origin moves by r + xi - R r.
TEST(VesselResponse, RollAboutAReferencePointMovesTheOrigin) {
  RaoTable t;
  t.periods = {10};
  t.headings = {90 * kDeg};
  for (auto& v : t.values) v.assign(1, 0.0);
  t.values[3][0] = 2 * kDeg;  // roll 2 deg per m
  t.reference = Eigen::Vector3d(0, 0, 5);
  const MotionSeries m = VesselMotion(t, Regular({2.0, 10.0, 90 * kDeg}, 10.0), 0.5);
  // At t = 0 the roll is 2 deg (A = 1 m): the origin, 5 m below the reference, swings out.
  const double roll = 2 * kDeg;
  EXPECT_NEAR(m.q[0][3], roll, 1e-15);
  EXPECT_NEAR(m.q[0][1], 5 * std::sin(roll), 1e-12);
  EXPECT_NEAR(m.q[0][2], 5 - 5 * std::cos(roll), 1e-12);
}

TEST(RaoTable, HalfCircleTablesAreMirroredForASymmetricVessel) {
  RaoTable t;
  t.periods = {10};
  t.headings = {0, 90 * kDeg, 180 * kDeg};
  for (auto& v : t.values) v.assign(3, 0.0);
  for (size_t h = 0; h < 3; ++h) {
    t.values[1][h] = 0.1 * (h + 1);  // sway
    t.values[2][h] = 0.5 + 0.1 * h;  // heave
  }
  EXPECT_TRUE(t.CoversHeading(270 * kDeg));
  EXPECT_NEAR(t.At(2, 10, 270 * kDeg).real(), 0.6, 1e-12);   // heave at -90 deg = at +90
  EXPECT_NEAR(t.At(1, 10, 270 * kDeg).real(), -0.2, 1e-12);  // sway negated
  EXPECT_NEAR(t.At(1, 10, 45 * kDeg).real(), 0.15, 1e-12);
  RaoTable partial = t;
  partial.headings = {0, 45 * kDeg, 90 * kDeg};
  EXPECT_FALSE(partial.CoversHeading(120 * kDeg));
  EXPECT_TRUE(partial.CoversHeading(60 * kDeg));
}

// Acceptance: a `.4` file written with known values is read back exactly.
TEST(RaoFiles, Wamit4IsReadBackExactly) {
  std::string text;
  const double ulen = 10.0;
  char line[200];
  for (double per : {6.0, 10.0}) {
    for (double beta : {0.0, 180.0}) {
      for (int i = 1; i <= 6; ++i) {
        const double mod = 0.01 * i + per / 100 + beta / 1000;
        const double pha = -10.0 * i + beta / 10;
        std::snprintf(line, sizeof line, "  %.6E  %.6E %5d  %.6E  %.6E  %.6E  %.6E\n", per, beta, i,
                      mod, pha, mod * std::cos(pha * kDeg), mod * std::sin(pha * kDeg));
        text += line;
      }
    }
  }
  RaoTable t;
  Diagnostics diag;
  ASSERT_TRUE(ParseWamit4(text, "ship.4", ulen, t, diag)) << diag.Format();
  EXPECT_EQ(t.periods, (std::vector<double>{6.0, 10.0}));
  ASSERT_EQ(t.headings.size(), 2u);
  EXPECT_EQ(t.headings[1], 180.0 * kDeg);
  for (size_t h = 0; h < 2; ++h) {
    for (size_t p = 0; p < 2; ++p) {
      for (int i = 1; i <= 6; ++i) {
        const double per = t.periods[p], beta = h * 180.0;
        const double mod = 0.01 * i + per / 100 + beta / 1000, pha = -10.0 * i + beta / 10;
        const std::complex<double> v = t.values[i - 1][h * 2 + p];
        EXPECT_DOUBLE_EQ(std::abs(v), mod / (i >= 4 ? ulen : 1.0));
        EXPECT_NEAR(std::arg(v), pha * kDeg, 1e-12);
      }
    }
  }
}

std::string Error(const std::string& text, bool wamit) {
  RaoTable t;
  Diagnostics diag;
  const bool ok =
      wamit ? ParseWamit4(text, "f.4", 1.0, t, diag) : ParseRaoCsv(text, "f.csv", t, diag);
  EXPECT_FALSE(ok);
  return diag.HasErrors() ? FormatDiagnostic(diag.errors().front()) : "";
}

TEST(RaoFiles, MalformedFilesAreRefusedWithLineAndColumn) {
  const std::string row = "10.0 180.0 1 0.5 0.0 0.5 0.0\n";
  EXPECT_EQ(Error(row + "10.0 180.0 2 0.5 x 0.5 0.0\n", true),
            "f.4:2:18: error: expected a number, found 'x'");
  EXPECT_EQ(Error(row + "10.0 180.0 7 0.5 0.0 0.5 0.0\n", true),
            "f.4:2:12: error: expected a DOF number 1 to 6, found 7");
  EXPECT_EQ(Error("0.0 180.0 1 0.5 0.0 0.5 0.0\n", true),
            "f.4:1:1: error: expected a wave period > 0 s, found 0.0 (zero and infinite periods "
            "belong to WAMIT's added mass, not to RAOs)");
  EXPECT_EQ(Error(row + "10.0 180.0\n", true),
            "f.4:2:1: error: expected 7 numbers (PER BETA I MOD PHA RE IM), found 2 fields");
  EXPECT_EQ(Error(row + row, true),
            "f.4:2:1: error: expected one row per period, heading and DOF, found a second surge "
            "at period 10.0 s, heading 180.0 deg");
  EXPECT_EQ(Error("10.0 180.0 1 0.5 0.0 0.4 0.0\n", true),
            "f.4:1:22: error: expected RE and IM to agree with MOD and PHA, found |MOD e^(i PHA) "
            "- (RE + i IM)| = 0.1");
  EXPECT_EQ(Error(row, true),
            "f.4: error: expected every DOF at every period and heading (a full grid), found no "
            "sway at period 10 s, heading 180 deg");
  EXPECT_EQ(Error("period_s,heading,surge\n", false),
            "f.csv:1:10: error: expected the RAO header column 'heading_deg', found 'heading'");
  const std::string header =
      "period_s,heading_deg,surge,surge_phase_deg,sway,sway_phase_deg,heave,heave_phase_deg,"
      "roll_deg,roll_phase_deg,pitch_deg,pitch_phase_deg,yaw_deg,yaw_phase_deg\n";
  EXPECT_EQ(Error(header + "10,180,0,0,0,0,1,0,0,0,-1,0,0\n", false),
            "f.csv:2:1: error: expected 14 values, found 13");
  EXPECT_EQ(Error(header + "10,180,0,0,0,0,1,0,0,0,-1,0,0,nan\n", false),
            "f.csv:2:31: error: expected a number for yaw_phase_deg, found 'nan'");
  EXPECT_EQ(Error(header + "10,180,0,0,0,0,1,0,0,0,-1,0,0,0\n", false),
            "f.csv:2:24: error: expected an amplitude >= 0, found -1");
}

TEST(RaoFiles, CsvRotationsAreDegreesPerMetre) {
  const std::string text =
      "# a 10 s beam sea\n"
      "period_s,heading_deg,surge,surge_phase_deg,sway,sway_phase_deg,heave,heave_phase_deg,"
      "roll_deg,roll_phase_deg,pitch_deg,pitch_phase_deg,yaw_deg,yaw_phase_deg\n"
      "10,90,0,0,0.8,90,1,0,3,-90,0,0,0,0\n";
  RaoTable t;
  Diagnostics diag;
  ASSERT_TRUE(ParseRaoCsv(text, "f.csv", t, diag)) << diag.Format();
  EXPECT_NEAR(std::abs(t.values[3][0]), 3 * kDeg, 1e-15);
  EXPECT_NEAR(std::arg(t.values[3][0]), -90 * kDeg, 1e-15);
  EXPECT_NEAR(std::arg(t.values[1][0]), 90 * kDeg, 1e-15);
  EXPECT_EQ(t.headings, std::vector<double>{90 * kDeg});
}

// A sine of amplitude A about a mean: sigma = A / sqrt(2), one up-crossing per period; the MPM
// of its n cycles is mu + A sqrt(ln n).
TEST(SeriesStatistics, OfASine) {
  std::vector<double> x;
  const double a = 2.0, mu = 10.0, period = 10.0, dt = 0.01;
  for (int k = 0; k < 100000; ++k)
    x.push_back(mu + a * std::sin(2 * kPi * (k * dt) / period + 0.3));
  const SeriesStatistics s = Statistics(x);
  EXPECT_NEAR(s.mean, mu, 1e-6);
  EXPECT_NEAR(s.sigma, a / std::sqrt(2.0), 1e-6);
  EXPECT_EQ(s.upcrossings, 100u);  // 1000 s of a 10 s period
  EXPECT_NEAR(s.mpm, mu + a / std::sqrt(2.0) * std::sqrt(2 * std::log(100.0)), 1e-5);
  EXPECT_NEAR(s.max, mu + a, 1e-5);  // sampled at 0.01 s: within a (w dt)^2 / 8 of the crest
}

// Over 3-hour Gaussian seas the sample maxima scatter about the Rayleigh MPM as the largest of
// n maxima does (a Gumbel law): their mean is MPM (1 + 0.5772 / (2 ln n)), and over 20 records
// it lies within 5 % of that (one record scatters by about 9 %).
TEST(SeriesStatistics, MostProbableMaximumOfThreeHourSeas) {
  const IrregularSea sea{{4.0, 9.0, 3.3}, 180 * kDeg, 0.0};
  double ratio = 0.0, expected = 0.0;
  const int records = 20;
  for (int seed = 1; seed <= records; ++seed) {
    const WaveRecord record = Irregular(sea, 3 * 3600.0, static_cast<uint64_t>(seed));
    const std::vector<std::complex<double>> one(record.components.size(), 1.0);
    const SeriesStatistics s = Statistics(SampleResponse(record, one, 0.1).values);
    EXPECT_NEAR(s.sigma, 1.0, 0.02);  // Hs / 4
    // MPM = sigma sqrt(2 ln n), n the up-crossings (Tz of this sea is about 7 s: ~1500 in 3 h)
    EXPECT_NEAR(s.mpm, s.mean + s.sigma * std::sqrt(2 * std::log(double(s.upcrossings))), 1e-12);
    EXPECT_GT(s.upcrossings, 1300u);
    EXPECT_LT(s.upcrossings, 1700u);
    ratio += s.max / s.mpm / records;
    expected += (1 + 0.5772 / (2 * std::log(double(s.upcrossings)))) / records;
  }
  std::printf("[measured] 20 records of 3 h, Hs 4 m: mean max / MPM %.4f, Gumbel mean %.4f\n",
              ratio, expected);
  EXPECT_NEAR(ratio / expected, 1.0, 0.05);
}

TEST(SlackEvents, SpansAndSnapsOfATensionOnlyLine) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<double> f = {5, 0, 0, 9, 12, 7, 0, 3, 0, 0};
  const std::vector<SlackEvent> e = SlackEvents(t, f);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].start, 1);
  EXPECT_EQ(e[0].end, 3);
  EXPECT_TRUE(e[0].retensioned);
  EXPECT_EQ(e[0].snap_tension, 12);
  EXPECT_EQ(e[0].snap_time, 4);
  EXPECT_EQ(e[1].start, 6);
  EXPECT_EQ(e[1].snap_tension, 3);
  EXPECT_EQ(e[2].start, 8);
  EXPECT_FALSE(e[2].retensioned);
  EXPECT_EQ(e[2].end, 9);
}

// The simplified box-barge method (waves/box_barge.h): in long waves heave tends to 1 and
// roll and pitch to the wave slope (KG = KB, so that GM is BM); at its natural period the heave
// response is the excitation over 2 z there; short waves are filtered by the hull's length.
TEST(BoxBarge, LongWavesResonanceAndShortWaves) {
  BoxBarge b;
  b.length = 100;
  b.beam = 30;
  b.draft = 5;
  b.kg = 2.5;
  const double g = 9.80665;
  const Eigen::Vector3d tn = BoxBargeNaturalPeriods(b);
  // Heave: mass 1025 * 100 * 30 * 5 plus rho pi B^2 L / 8, over rho g L B.
  const double m33 = 1025 * 15000.0 + 1025 * kPi * 900 / 8 * 100;
  EXPECT_NEAR(tn[0], 2 * kPi * std::sqrt(m33 / (1025 * g * 3000)), 1e-9);
  std::printf(
      "[measured] box 100 x 30 x 5 m: natural periods heave %.2f s, roll %.2f s, pitch %.2f s\n",
      tn[0], tn[1], tn[2]);
  const double period_long = 400.0, k = std::pow(2 * kPi / period_long, 2) / g;
  const RaoTable t = BoxBargeRaos(b, {period_long, tn[0]}, {90 * kDeg, 180 * kDeg});
  const auto at = [&](int dof, size_t h, size_t p) { return t.values[dof][h * 2 + p]; };
  EXPECT_NEAR(std::abs(at(2, 1, 0)), 1.0, 1e-3);
  EXPECT_NEAR(at(4, 1, 0).imag(), -k, 2e-3 * k);             // head sea: bow down = -d eta / dx
  EXPECT_NEAR(std::abs(at(4, 1, 0).real()), 0.0, 1e-2 * k);  // the damping term 2 z w / wn
  EXPECT_NEAR(at(3, 0, 0).imag(), -k, 2e-3 * k);             // beam sea: roll = d eta / dy
  EXPECT_NEAR(std::abs(at(0, 1, 0)), 1.0, 1e-3);             // surge follows the particles
  EXPECT_NEAR(std::abs(at(1, 1, 0)), 0.0, 1e-12);
  // At resonance, beam sea (no length filter along x): |H3| = e^(-kT) sinc(k B / 2) / (2 z).
  const double kn = std::pow(2 * kPi / tn[0], 2) / g;
  const double excitation = std::exp(-kn * 5) * std::sin(kn * 15) / (kn * 15);
  EXPECT_NEAR(std::abs(at(2, 0, 1)), excitation / (2 * 0.15), 1e-9);
  EXPECT_NEAR(std::arg(at(2, 0, 1)), -kPi / 2, 1e-9);
  // A wave as long as the hull in head seas excites no heave (sinc(pi) = 0).
  const double period_l = std::sqrt(2 * kPi * 100 / g);
  const RaoTable s = BoxBargeRaos(b, {period_l}, {180 * kDeg});
  EXPECT_NEAR(std::abs(s.values[2][0]), 0.0, 1e-9);
}

}  // namespace
}  // namespace liftplan
