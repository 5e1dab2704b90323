// Runs in a sea state: the FPSO crane of scenes/fpso_lift_in_waves.yaml in a 3-hour JONSWAP sea
// (Hs 5 m, Tp 10.5 s) at a 1 ms step. The target: the 3 hours in under 60 s of wall time.
// - BM_SeaStateSynthesis: the environment's motion for 3 hours (FFT synthesis through the box
//   barge's RAOs), what `simulate` does once before it runs.
// - BM_FpsoWorldThreeHours: SceneWorld alone, 10.8 million steps on that motion (one
//   iteration: its real time is the measured value).
// - BM_FpsoSimulateTenMinutes: `simulate` of the same crane holding its load for 10 minutes of
//   the sea state, every time step checked and recorded (SimulatePlan), to show what the checks
//   and the dynamics record add per step.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/physics/scene_world.h"
#include "engine/waves/environment.h"
#include "planner/run/simulate.h"
#include "planner/run/static_plan.h"
#include "tests/benchmarks/bench_support.h"

namespace liftplan {
namespace {

SceneModel ThreeHourScene() {
  SceneModel m = LoadShippedScene("fpso_lift_in_waves.yaml");
  m.environment.duration = 3 * 3600.0;
  for (HeaveCompensation& c : m.heave_compensators) c.active = false;
  return m;
}

void BM_SeaStateSynthesis(benchmark::State& state) {
  const SceneModel m = ThreeHourScene();
  for (auto _ : state) {
    SceneModel moving;
    Diagnostics diag;
    if (!WithEnvironmentMotion(m, kSeaMotionStep, moving, diag)) {
      state.SkipWithError(diag.Format().c_str());
      return;
    }
    benchmark::DoNotOptimize(moving.vessel.motion.q.back());
  }
}
BENCHMARK(BM_SeaStateSynthesis)->Unit(benchmark::kMillisecond);

void BM_FpsoWorldThreeHours(benchmark::State& state) {
  const SceneModel m = ThreeHourScene();
  SceneModel moving;
  Diagnostics diag;
  if (!WithEnvironmentMotion(m, kSeaMotionStep, moving, diag)) {
    state.SkipWithError(diag.Format().c_str());
    return;
  }
  StaticPlan plan(moving);
  if (!plan.RunStep(0).statics.converged) {
    state.SkipWithError("the first step did not converge");
    return;
  }
  const int64_t steps = static_cast<int64_t>(state.range(0));
  for (auto _ : state) {
    SceneWorld world(moving, plan.configuration(), WorldSettings{1e-3});
    for (int64_t n = 0; n < steps; ++n) world.Step();
    if (!world.Failure().empty()) state.SkipWithError(world.Failure().c_str());
    benchmark::DoNotOptimize(world.RopeLineTension(0));
  }
  state.SetItemsProcessed(state.iterations() * steps);
  state.counters["simulated_s"] = static_cast<double>(steps) * 1e-3;
}
// The first minute alone: a quick per-step figure (and a short run to profile).
BENCHMARK(BM_FpsoWorldThreeHours)
    ->Arg(60 * 1000)
    ->Arg(3 * 3600 * 1000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

void BM_FpsoSimulateTenMinutes(benchmark::State& state) {
  SceneModel m = ThreeHourScene();
  m.environment.duration = 660.0;
  // One step that holds the load for 10 minutes.
  m.plan.resize(1);
  m.plan[0].wait = 600.0;
  for (auto _ : state) {
    SimulateOptions o;
    std::vector<SimulatedStep> steps;
    std::ostringstream err;
    const int code = SimulatePlan(m, o, steps, nullptr, err);
    if (code != 0 && code != 1) state.SkipWithError(err.str().c_str());
    benchmark::DoNotOptimize(steps);
  }
  state.SetItemsProcessed(state.iterations() * 600000);
}
BENCHMARK(BM_FpsoSimulateTenMinutes)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
