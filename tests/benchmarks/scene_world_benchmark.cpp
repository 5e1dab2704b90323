// Steps per second of SceneWorld on shipped scenes at a 1 ms step (items_per_second = simulated
// steps per wall second). liftplan against MuJoCo 2.2 on the same four-hook lift, side by side in
// one run: mujoco_benchmark.cpp.
//
// Each scene starts from the equilibrium of a plan step (statics), the state a simulated lift is
// in, and every winch then hoists at its speed limit and lowers again, so the ropes, sheave
// contacts and hooks are in motion throughout the run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "planner/run/static_plan.h"
#include "tests/benchmarks/bench_support.h"

namespace liftplan {
namespace {

void RunScene(benchmark::State& state, const std::string& name, const std::string& step_name) {
  SceneModel model = LoadShippedScene(name);
  // Supports left out: the loads hang from their hooks only, the state this benchmark measures.
  for (Body& b : model.bodies) b.supports.vertices.clear();
  int step = -1;
  for (size_t i = 0; i < model.plan.size(); ++i) {
    if (model.plan[i].name == step_name) step = static_cast<int>(i);
  }
  StaticPlan plan(model);
  if (step < 0 || !plan.Run(step).back().statics.converged) {
    state.SkipWithError("the plan step did not converge");
    return;
  }
  SceneWorld world(model, plan.configuration(), WorldSettings{1e-3});
  std::vector<int> winches;
  std::vector<double> payout;
  for (size_t a = 0; a < model.actuators.size(); ++a) {
    if (model.actuators[a].kind != Actuator::Kind::kWinch) continue;
    winches.push_back(static_cast<int>(a));
    payout.push_back(world.ActuatorValue(static_cast<int>(a)));
  }
  // Hoist by 0.5 m of payout and lower again, alternately.
  int64_t n = 0, sweeps = 0;
  for (auto _ : state) {
    if (n % 20000 == 0) {
      const double delta = (n / 20000) % 2 == 0 ? -0.5 : 0.0;
      for (size_t i = 0; i < winches.size(); ++i) {
        world.SetActuatorTarget(winches[i], payout[i] + delta);
      }
    }
    world.Step();
    sweeps += world.SolverSweeps();
    ++n;
  }
  const Pose X = world.BodyPose(static_cast<int>(model.bodies.size()) - 1);
  benchmark::DoNotOptimize(X.p);
  if (!X.p.allFinite()) state.SkipWithError("the state is not finite");
  state.SetItemsProcessed(state.iterations());
  state.counters["bodies"] = static_cast<double>(model.bodies.size());
  state.counters["ropes"] = static_cast<double>(model.ropes.size());
  state.counters["sweeps"] =
      static_cast<double>(sweeps) / static_cast<double>(std::max<int64_t>(n, 1));
}

// One crane multibody (3 links, slew motor, luffing cylinder row), hook and load, hoist rope.
void BM_FpsoCrane(benchmark::State& state) {
  RunScene(state, "fpso_crane.yaml", "boom-45deg-hook-55_29m");
}
BENCHMARK(BM_FpsoCrane);

// Sheer leg: crane multibody (A-frame, jib, two motors), four hooks on 8- and 6-part tackles
// over sheaves, two spreader bars on four pins, four slings to the 900 t topside, two tuggers,
// rope weight on every span: the topside hanging after the plan's luff-back step (its jacket
// supports left out).
void BM_SheerLegPlatform(benchmark::State& state) {
  RunScene(state, "sheer_leg_platform.yaml", "luff-back");
}
BENCHMARK(BM_SheerLegPlatform);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
