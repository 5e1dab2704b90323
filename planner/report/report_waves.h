// The report of a scene in a sea state (an `environment` section): statics give every step's
// equilibrium in calm water, the time domain (simulate.h) gives what the waves do to it. The
// report runs the plan in time too and shows, per step, the hook loads' extremes, most probable
// maxima and DAF, the motions (earth heave of hooks, loads and crane tips, residual heave, swing),
// slack and snap events, heave-compensation saturation, and every check over the time series;
// plots of the hook loads and the heights against time; and the verdict counts the time domain's
// checks: a check that fails at any instant in the waves makes the plan NO-GO.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/run/simulate.h"

namespace liftplan {

struct WavesRun {
  bool ran = false;  // the scene has an environment and the plan was run in time
  int code = 0;      // SimulatePlan's exit code
  std::vector<SimulatedStep> steps;
};

// Runs the plan in the scene's sea state with simulate's defaults (1 ms step) when the scene has
// an environment, from the report's own statics of every step (`statics`, StaticPlan::Run of
// the whole plan: no step is solved twice); its errors and failed checks go to `err` as
// `simulate` prints them. Returns SimulatePlan's exit code (0 without an environment).
int RunReportWaves(const SceneModel& model, const std::vector<StepResult>& statics, WavesRun& run,
                   std::ostream& err);

// The worst failed check of the time domain (the highest utilisation), as the banner says it:
// "failed check KIND of SUBJECT in the sea state (...): TEXT; step N 'NAME', at t = T s into the
// step". False when every check passed at every instant.
bool WavesFailure(const SceneModel& model, const WavesRun& run, std::string& detail);

// "JONSWAP Hs 5.00 m, Tp 10.50 s, gamma 1.41, heading 135.0 deg, seed 1, 90.0 s; RAOs: box
// barge" (or the regular wave's height and period, the RAO file).
std::string SeaStateText(const Environment& e);

// The section "In waves (time domain)": what it is, the sea state, per step its tables, and the
// plots. Empty when the run did not happen.
std::string WavesHtml(const SceneModel& model, const WavesRun& run);

// Hook loads (kN) against the time of the run, with each step's static hook load dashed, and
// the earth heights (m) of the loads and crane tips: the samples of every step, reduced to the
// smallest and largest of each of about 600 intervals so that no peak is lost.
std::string WavesCharts(const SceneModel& model, const WavesRun& run);

// The reduction the plots use: samples (t ascending, one y per series and sample) cut into
// `buckets` intervals of equal time; in each interval every series keeps the samples at which it
// is smallest and largest, and all series are kept at the union of those instants in time order.
struct ReducedSeries {
  std::vector<double> x;
  std::vector<std::vector<double>> y;
};
ReducedSeries ReduceForPlot(const std::vector<double>& t, const std::vector<std::vector<double>>& y,
                            size_t buckets);

}  // namespace liftplan
