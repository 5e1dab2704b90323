// Steps per second of the rope world (items_per_second = simulated steps per wall second).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>

#include "engine/physics/rope_world.h"

namespace liftplan {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

// 6 t point mass on a 20 m rope, EA 5e8 N, swinging 20 degrees.
void BM_SinglePendulum(benchmark::State& state) {
  RopeWorld world;
  world.SetGravity({0, 0, -kG});
  const double l0 = 20.0, theta = 20.0 * kPi / 180.0;
  RopeWorld::BodySpec load;
  load.mass = 6000;
  load.inertia_B = Eigen::Matrix3d::Identity();
  load.p_WB = {l0 * std::sin(theta), 0, -l0 * std::cos(theta)};
  const auto body = world.AddBody(load);
  const auto anchor = world.AddAnchor(Eigen::Vector3d::Zero());
  RopeWorld::RopeSpec rope;
  rope.end_a = RopeWorld::Attachment::OnAnchor(anchor);
  rope.end_b = RopeWorld::Attachment::OnBody(body, Eigen::Vector3d::Zero());
  rope.ea = 5e8;
  rope.unstretched_length = l0;
  world.AddRope(rope);
  for (auto _ : state) world.Step();
  benchmark::DoNotOptimize(world.BodyPosition(body));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SinglePendulum);

// 100 t box (10 x 4 x 2 m) on four ropes from four hooks, slightly off level so it rocks.
void BM_FourRopeLoad(benchmark::State& state) {
  RopeWorld world;
  world.SetGravity({0, 0, -kG});
  const double m = 1e5, a = 5, b = 2, c = 1, l0 = 10;
  RopeWorld::BodySpec load;
  load.mass = m;
  load.inertia_B =
      (m / 12.0 * Eigen::Vector3d(4 * (b * b + c * c), 4 * (a * a + c * c), 4 * (a * a + b * b)))
          .asDiagonal();
  load.p_WB = {0.2, 0, -l0 - c};
  const auto body = world.AddBody(load);
  const double x[4] = {a, -a, -a, a}, y[4] = {b, b, -b, -b};
  for (int i = 0; i < 4; ++i) {
    const auto hook = world.AddAnchor(Eigen::Vector3d(x[i], y[i], 0));
    RopeWorld::RopeSpec rope;
    rope.end_a = RopeWorld::Attachment::OnAnchor(hook);
    rope.end_b = RopeWorld::Attachment::OnBody(body, Eigen::Vector3d(x[i], y[i], c));
    rope.ea = 2e8;
    rope.unstretched_length = l0;
    rope.damping_ratio = 0.05;
    world.AddRope(rope);
  }
  for (auto _ : state) world.Step();
  benchmark::DoNotOptimize(world.BodyPosition(body));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FourRopeLoad);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
