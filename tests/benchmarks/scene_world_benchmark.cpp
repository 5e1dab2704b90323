// Steps per second of SceneWorld on shipped scenes at a 1 ms step (items_per_second = simulated
// steps per wall second). The bar: MuJoCo 2.2 runs an equivalent four-hook lift at about 86,000
// steps per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "compile/compiler.h"
#include "model/kinematics.h"
#include "physics/scene_world.h"

namespace liftplan {
namespace {

SceneModel Load(const std::string& name) {
  Diagnostics diag;
  std::optional<SceneModel> m =
      CompileScene(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/" + name, {}, diag);
  if (!m) throw std::runtime_error(diag.Format());
  return *m;
}

void RunScene(benchmark::State& state, const std::string& name) {
  SceneModel model = Load(name);
  // The time domain does not model supports yet: the loads hang from their hooks only.
  for (Body& b : model.bodies) b.supports.vertices.clear();
  const Kinematics kin(model);
  SceneWorld world(model, kin.Initial(), 1e-3);
  for (auto _ : state) world.Step();
  const Pose X = world.BodyPose(static_cast<int>(model.bodies.size()) - 1);
  benchmark::DoNotOptimize(X.p);
  if (!X.p.allFinite()) state.SkipWithError("the state is not finite");
  state.SetItemsProcessed(state.iterations());
  state.counters["bodies"] = static_cast<double>(model.bodies.size());
  state.counters["ropes"] = static_cast<double>(model.ropes.size());
}

// One crane multibody (3 links, slew motor, luffing cylinder row), hook and load, hoist rope.
void BM_FpsoCrane(benchmark::State& state) { RunScene(state, "fpso_crane.yaml"); }
BENCHMARK(BM_FpsoCrane);

// Sheer leg: crane multibody (A-frame, jib, two motors), four hooks on 8- and 6-part tackles
// over sheaves, two spreader bars on four pins, four slings to the 900 t topside, two tuggers,
// rope weight on every span (the topside hanging: its jacket supports left out).
void BM_SheerLegPlatform(benchmark::State& state) { RunScene(state, "sheer_leg_platform.yaml"); }
BENCHMARK(BM_SheerLegPlatform);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
