// Steps per second of elastic ropes in SceneWorld on the physics fixtures
// (tests/data/physics/), at a 1 ms step (items_per_second = simulated steps per
// wall second): one point mass swinging on one sling, and a box rocking on four
// slings.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

SceneModel LoadFixture(const std::string& name) {
  Diagnostics diag;
  std::optional<SceneModel> m =
      CompileScene(std::string(LIFTPLAN_SOURCE_DIR) + "/tests/data/physics/" + name, {}, diag);
  if (!m) throw std::runtime_error(diag.Format());
  return *m;
}

void Run(benchmark::State& state, SceneWorld& world, int body) {
  for (auto _ : state) world.Step();
  const Eigen::Vector3d p = world.BodyPose(body).p;
  benchmark::DoNotOptimize(p);
  if (!world.Failure().empty() || !p.allFinite()) state.SkipWithError("the state is not finite");
  state.SetItemsProcessed(state.iterations());
}

// 6 t point mass on a 20 m sling, EA 5e8 N, swinging 20 degrees.
void BM_SinglePendulum(benchmark::State& state) {
  const SceneModel model = LoadFixture("hanging_load.yaml");
  const Kinematics kin(model);
  const int load = model.FindBody("load");
  const double l0 = model.ropes[model.FindRope("sling")].length, theta = 20.0 * kPi / 180.0;
  Configuration c = kin.Initial();
  c.translation[load] =
      model.vessel.vertices.at(0).p_B + l0 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
  SceneWorld world(model, c, WorldSettings{1e-3});
  Run(state, world, load);
}
BENCHMARK(BM_SinglePendulum);

// 100 t box (10 x 4 x 2 m) on four 10 m slings of EA 2e8 N (5 % damping) from
// four points 10 m above its top corners, slightly off level so it rocks.
void BM_FourRopeLoad(benchmark::State& state) {
  SceneModel model = LoadFixture("four_rope_box.yaml");
  const int box = model.FindBody("box");
  for (Vertex& v : model.bodies[box].vertices) v.p_B.z() = 1.0;  // the top corners
  for (Rope& r : model.ropes) {
    r.ea = 2e8;
    r.damping = 0.05;
  }
  const Kinematics kin(model);
  Configuration c = kin.Initial();
  c.translation[box] = Eigen::Vector3d(0.2, 0, -1.0);
  SceneWorld world(model, c, WorldSettings{1e-3});
  Run(state, world, box);
}
BENCHMARK(BM_FourRopeLoad);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
