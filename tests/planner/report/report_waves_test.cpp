// The report of a scene in a sea state: the time domain's tables, plots and verdict.
#include "planner/report/report_waves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "engine/io/format.h"
#include "planner/cli/cli.h"
#include "planner/report/report.h"
#include "planner/report/report_data.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";
const std::string kData = LIFTPLAN_TEST_DATA_DIR;

// The text of the banner <div>.
std::string Banner(const std::string& html) {
  const size_t a = html.find("<div id=\"banner\"");
  if (a == std::string::npos) return {};
  return html.substr(a, html.find("</div>", a) - a);
}

TEST(ReportWaves, ReductionKeepsEveryIntervalsExtremesInTimeOrder) {
  // Two series of 50,000 samples with spikes at random instants, cut into 600 intervals.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const size_t n = 50000, buckets = 600;
  std::vector<double> t(n);
  std::vector<std::vector<double>> y(2, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i) {
    t[i] = 0.02 * static_cast<double>(i);
    y[0][i] = std::sin(0.6 * t[i]) + 0.01 * u(rng);
    y[1][i] = 3.0 * std::cos(0.1 * t[i]);
  }
  for (int k = 0; k < 40; ++k) y[0][static_cast<size_t>(rng() % n)] += 25.0 * u(rng);
  const ReducedSeries r = ReduceForPlot(t, y, buckets);
  ASSERT_EQ(r.y.size(), 2u);
  ASSERT_EQ(r.y[0].size(), r.x.size());
  EXPECT_LE(r.x.size(), 2 * 2 * buckets);
  EXPECT_GE(r.x.size(), 2 * buckets);
  EXPECT_TRUE(std::is_sorted(r.x.begin(), r.x.end()));
  EXPECT_EQ(std::adjacent_find(r.x.begin(), r.x.end()), r.x.end());  // no instant twice
  // Per interval and series: the reduced extremes are the raw ones, bit for bit.
  const double width = (t.back() - t.front()) / static_cast<double>(buckets);
  const auto bucket = [&](double x) {
    return std::min(buckets - 1, static_cast<size_t>((x - t.front()) / width));
  };
  for (size_t s = 0; s < 2; ++s) {
    std::vector<double> raw_lo(buckets, INFINITY), raw_hi(buckets, -INFINITY);
    std::vector<double> red_lo(buckets, INFINITY), red_hi(buckets, -INFINITY);
    for (size_t i = 0; i < n; ++i) {
      raw_lo[bucket(t[i])] = std::min(raw_lo[bucket(t[i])], y[s][i]);
      raw_hi[bucket(t[i])] = std::max(raw_hi[bucket(t[i])], y[s][i]);
    }
    for (size_t i = 0; i < r.x.size(); ++i) {
      red_lo[bucket(r.x[i])] = std::min(red_lo[bucket(r.x[i])], r.y[s][i]);
      red_hi[bucket(r.x[i])] = std::max(red_hi[bucket(r.x[i])], r.y[s][i]);
    }
    EXPECT_EQ(raw_lo, red_lo) << "series " << s;
    EXPECT_EQ(raw_hi, red_hi) << "series " << s;
  }
  // Every kept sample is a raw sample (its value at its instant).
  for (size_t i = 0; i < r.x.size(); ++i) {
    const size_t k = static_cast<size_t>(std::llround(r.x[i] / 0.02));
    ASSERT_EQ(t[k], r.x[i]);
    EXPECT_EQ(y[0][k], r.y[0][i]);
    EXPECT_EQ(y[1][k], r.y[1][i]);
  }
}

TEST(ReportWaves, TheFpsoLiftInWavesIsNoGoByTheTimeDomainAlone) {
  // Statics (calm water) pass every check of the FEDEM lift; in Hs 5 m the 2 t load tilts 15 deg
  // while it is held at the top: the report must say NO-GO and why.
  const SceneModel model = Compile(kScenes + "/fpso_lift_in_waves.yaml");
  StaticPlan plan(model);
  const std::vector<StepResult> statics = plan.Run(static_cast<int>(model.plan.size()) - 1);
  ASSERT_TRUE(FindGoverning(statics).go);

  TempFolder tmp("liftplan_report_waves");
  const fs::path out = tmp.path() / "report";
  std::ostringstream progress, err;
  EXPECT_EQ(WriteReport(model, out.string(), progress, err), kExitCheckFailed) << err.str();
  EXPECT_NE(err.str().find("check failed: simulate: step 'hold': load_tilt payload"),
            std::string::npos)
      << err.str();
  const std::string html = ReadFile(out / "index.html");
  const std::string banner = Banner(html);
  EXPECT_NE(banner.find("NO-GO"), std::string::npos) << banner;
  EXPECT_NE(banner.find("failed check load_tilt of payload in the sea state (JONSWAP Hs 5.00 m, "
                        "Tp 10.50 s"),
            std::string::npos)
      << banner;
  EXPECT_NE(banner.find("step 3 'hold'"), std::string::npos) << banner;
  EXPECT_NE(html.find("<h2 id=\"waves\">In waves (time domain)</h2>"), std::string::npos);
  EXPECT_NE(html.find("Sea state (time domain)"), std::string::npos);
  EXPECT_NE(html.find("Hook loads in the sea state"), std::string::npos);
  EXPECT_NE(html.find("Heights in earth axes: loads and crane tips"), std::string::npos);

  // The tables hold what simulate computes for the same scene (the same run, bit for bit).
  std::vector<SimulatedStep> steps;
  std::ostringstream sim_err;
  ASSERT_EQ(SimulatePlan(model, SimulateOptions{}, steps, nullptr, sim_err), kExitCheckFailed);
  ASSERT_EQ(steps.size(), 3u);
  for (size_t i = 0; i < steps.size(); ++i) {
    ASSERT_EQ(steps[i].dynamics.hooks.size(), 1u);
    const HookLoadResult& h = steps[i].dynamics.hooks[0];
    const std::string row = "<td class=\"num\">" + FormatForce(h.static_load) +
                            "</td><td class=\"num\">" + FormatForce(h.min) +
                            "</td><td class=\"num\">" + FormatForce(h.max) +
                            "</td><td class=\"num\">" + FormatForce(h.stats.mpm) +
                            "</td><td class=\"num\">" + FormatFixed(h.daf, 3) + "</td>";
    EXPECT_NE(html.find(row), std::string::npos) << "step " << i + 1 << ": " << row;
    // The samples behind the plot: one per 0.02 s of the step, as many as the statistics used.
    EXPECT_EQ(steps[i].dynamics.sample_times.size(), h.stats.samples);
    EXPECT_EQ(steps[i].dynamics.hook_load_samples[0].size(), h.stats.samples);
    EXPECT_EQ(*std::max_element(steps[i].dynamics.hook_load_samples[0].begin(),
                                steps[i].dynamics.hook_load_samples[0].end()),
              h.stats.max);
  }
  // The compensator holds the load while the boom tip heaves: the tip's heave amplitude in the
  // hold is several times the load's residual heave.
  const StepDynamics& hold = steps[2].dynamics;
  double tip = 0.0, load = 0.0;
  for (const MotionResult& mr : hold.motions) {
    if (mr.name == "crane.boom.tip") tip = mr.heave_amplitude;
    if (mr.name == "payload") load = mr.residual_max;
  }
  EXPECT_GT(tip, 3.0 * load) << tip << " " << load;
}

// The statics of each step is solved once, for the report's tables and views and the time
// domain alike (StaticPlan::StepsSolved counts every RunStep of this process).
TEST(ReportWaves, APassingSeaStateIsGoAndNamesTheSeaState) {
  const SceneModel model = Compile(kData + "/waves/waves_regular_heave.yaml");
  TempFolder tmp("liftplan_report_waves");
  const fs::path out = tmp.path() / "report";
  std::ostringstream progress, err;
  const int64_t solved_before = StaticPlan::StepsSolved();
  ASSERT_EQ(WriteReport(model, out.string(), progress, err), kExitOk) << err.str();
  ASSERT_FALSE(model.plan.empty());  // solved twice, once for the report and once in time, before
  EXPECT_EQ(StaticPlan::StepsSolved() - solved_before, static_cast<int64_t>(model.plan.size()));
  const std::string html = ReadFile(out / "index.html");
  EXPECT_NE(Banner(html).find(">GO<"), std::string::npos) << Banner(html);
  EXPECT_NE(html.find("<td>Sea state (time domain)</td><td>regular wave H "), std::string::npos);
  EXPECT_NE(html.find("the plan in time in the sea state (1 ms step)"), std::string::npos);
  EXPECT_NE(html.find("id=\"waves-checks\""), std::string::npos);
  EXPECT_EQ(html.find("<span class=\"fail\">FAIL</span>"), std::string::npos);
}

TEST(ReportWaves, ACalmSceneHasNoTimeDomain) {
  WavesRun run;
  std::ostringstream err;
  const SceneModel model = Compile(kScenes + "/e4_simple_crane.yaml");
  EXPECT_EQ(RunReportWaves(model, {}, run, err), 0);
  EXPECT_FALSE(run.ran);
  EXPECT_EQ(WavesHtml(model, run), "");
  EXPECT_EQ(WavesCharts(model, run), "");
  std::string detail;
  EXPECT_FALSE(WavesFailure(model, run, detail));
}

}  // namespace
}  // namespace liftplan
