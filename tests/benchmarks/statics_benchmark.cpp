// Statics speed: one four-hook equilibrium from a warm start, and the E4 slew sweep.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "engine/compile/compiler.h"
#include "planner/static_plan.h"
#include "tests/benchmarks/bench_support.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The sheer leg's four hooks, two spreader bars and four slings, the topside hanging after the
// plan's luff-back step: hoisted by 10 mm and back, each solve warm-started from the one before.
void BM_FourHookEquilibriumWarmStart(benchmark::State& state) {
  const SceneModel m = LoadShippedScene("sheer_leg_platform.yaml");
  StaticPlan plan(m);
  int hanging = -1;
  for (size_t i = 0; i < m.plan.size(); ++i) {
    if (m.plan[i].name == "luff-back") hanging = static_cast<int>(i);
  }
  if (hanging < 0 || !plan.Run(hanging).back().statics.converged) {
    state.SkipWithError("plan did not converge");
    return;
  }
  const int hook = m.FindController("sheer_leg.main_ps_height");
  double height = 45.8;
  int iterations = 0;
  int64_t solves = 0;
  for (auto _ : state) {
    height = (solves % 2 == 0) ? 45.81 : 45.8;
    const StepResult r = plan.SolveWith({hook, height});
    if (!r.statics.converged) state.SkipWithError("did not converge");
    iterations += r.statics.iterations;
    ++solves;
  }
  state.counters["newton_iterations"] =
      benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(solves));
}
BENCHMARK(BM_FourHookEquilibriumWarmStart)->Unit(benchmark::kMillisecond);

// The 361 points of the E4 crane's slew from 0 to 360 deg in 1 deg steps.
void BM_E4SlewSweep361(benchmark::State& state) {
  const SceneModel m = LoadShippedScene("e4_simple_crane.yaml");
  const int slew = m.FindController("crane.slew");
  for (auto _ : state) {
    StaticPlan plan(m);
    if (!plan.Run(0).back().statics.converged) state.SkipWithError("plan did not converge");
    for (int k = 0; k <= 360; ++k) {
      const StepResult r = plan.SolveWith({slew, k * kPi / 180.0});
      if (!r.statics.converged) state.SkipWithError("did not converge");
      benchmark::DoNotOptimize(r.statics.bases[0].moment);
    }
  }
}
BENCHMARK(BM_E4SlewSweep361)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
