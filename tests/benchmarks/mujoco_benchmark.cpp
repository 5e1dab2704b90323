// liftplan's SceneWorld against MuJoCo 2.2 on the same four-hook tension-only system, side by
// side in one run: the sheer leg's topside hanging after the plan's luff-back step (jacket
// supports left out), 1 ms step, every winch hoisting 0.5 m of payout at its speed limit and
// lowering again, alternately every 20,000 steps (as scene_world_benchmark).
//
// The MuJoCo model is written from the compiled scene and that step's equilibrium
// (tests/benchmarks/mujoco_lift.h): the same hooks, spreader bars and topside (masses, COGs,
// inertias, the spreaders' pins as ball joints), each tackle and sling a tension-only tendon
// with the rope's EA / L0, parts of line and damping ratio, rope weight and tuggers as passive
// forces, the crane fixed where it stands. tests/engine/statics/mujoco_equivalence_test.cpp shows
// that it settles where liftplan's statics put it.
//
// BM_SheerLegAgainstMuJoCo runs 1,000 steps of each in turn per iteration, so both see the same
// load of a shared machine, and times only the stepping loops (liftplan's Step(), mj_step), by
// the CPU time of the thread (time spent waiting for a core on a busy machine is not counted).
// Counters: liftplan and MuJoCo steps per CPU second and their ratio (liftplan / MuJoCo).
#include <benchmark/benchmark.h>
#include <time.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/physics/scene_world.h"
#include "planner/run/static_plan.h"
#include "tests/benchmarks/bench_support.h"
#include "tests/benchmarks/mujoco_lift.h"

namespace liftplan {
namespace {

struct SideBySide {
  SceneModel model;
  std::unique_ptr<SceneWorld> world;
  std::unique_ptr<MujocoLift> mujoco;
  std::vector<int> winches;
  std::vector<double> payout;
};

// The luff-back equilibrium in both engines; nullptr (with the reason in `error`) if it fails.
std::unique_ptr<SideBySide> Build(std::string& error) {
  auto s = std::make_unique<SideBySide>();
  s->model = LoadShippedScene("sheer_leg_platform.yaml");
  for (Body& b : s->model.bodies) b.supports.vertices.clear();
  int step = -1;
  for (size_t i = 0; i < s->model.plan.size(); ++i) {
    if (s->model.plan[i].name == "luff-back") step = static_cast<int>(i);
  }
  StaticPlan plan(s->model);
  const std::vector<StepResult> steps = plan.Run(step);
  if (step < 0 || !steps.back().statics.converged) {
    error = "the luff-back step did not converge";
    return nullptr;
  }
  const StaticsResult& statics = steps.back().statics;
  s->world = std::make_unique<SceneWorld>(s->model, plan.configuration(), WorldSettings{1e-3});
  // The tuggers at the step's tension, as in statics and in the MuJoCo model.
  for (size_t r = 0; r < s->model.ropes.size(); ++r) {
    if (s->model.ropes[r].kind != Rope::Kind::kTugger) continue;
    s->world->SetTuggerTension(static_cast<int>(r), statics.ropes[r].line_tension);
  }
  s->mujoco = std::make_unique<MujocoLift>(s->model, MujocoLiftStateOf(statics), 1e-3);
  for (size_t a = 0; a < s->model.actuators.size(); ++a) {
    if (s->model.actuators[a].kind != Actuator::Kind::kWinch) continue;
    s->winches.push_back(static_cast<int>(a));
    s->payout.push_back(s->world->ActuatorValue(static_cast<int>(a)));
  }
  return s;
}

// Hoist by 0.5 m of payout and lower again, alternately every 20,000 steps.
template <typename SetTarget>
void Excite(const SideBySide& s, int64_t n, SetTarget set_target) {
  if (n % 20000 != 0) return;
  const double delta = (n / 20000) % 2 == 0 ? -0.5 : 0.0;
  for (size_t i = 0; i < s.winches.size(); ++i) set_target(s.winches[i], s.payout[i] + delta);
}

// CPU time of this thread, s.
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_SheerLegAgainstMuJoCo(benchmark::State& state) {
  std::string error;
  std::unique_ptr<SideBySide> s = Build(error);
  if (!s) {
    state.SkipWithError(error.c_str());
    return;
  }
  constexpr int kChunk = 1000;
  int64_t n_liftplan = 0, n_mujoco = 0;
  double t_liftplan = 0, t_mujoco = 0;
  for (auto _ : state) {
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kChunk; ++i, ++n_liftplan) {
      Excite(*s, n_liftplan, [&](int a, double v) { s->world->SetActuatorTarget(a, v); });
      s->world->Step();
    }
    const double t1 = ThreadSeconds();
    for (int i = 0; i < kChunk; ++i, ++n_mujoco) {
      Excite(*s, n_mujoco, [&](int a, double v) { s->mujoco->SetWinchTarget(a, v); });
      s->mujoco->Step();
    }
    const double t2 = ThreadSeconds();
    t_liftplan += t1 - t0;
    t_mujoco += t2 - t1;
    state.SetIterationTime(t2 - t0);
  }
  if (!s->world->Failure().empty()) state.SkipWithError(s->world->Failure().c_str());
  int load = 0;
  while (s->model.bodies[load].role != BodyRole::kLoad) ++load;
  const Eigen::Vector3d a = s->world->BodyPose(load).p;
  const Eigen::Vector3d b = s->mujoco->BodyPosition(load);
  if (!a.allFinite() || !b.allFinite()) state.SkipWithError("the state is not finite");
  const double liftplan_rate = static_cast<double>(n_liftplan) / t_liftplan;
  const double mujoco_rate = static_cast<double>(n_mujoco) / t_mujoco;
  state.counters["liftplan_steps_per_s"] = liftplan_rate;
  state.counters["mujoco_steps_per_s"] = mujoco_rate;
  state.counters["ratio"] = liftplan_rate / mujoco_rate;
  // Where the load (the topside) ended up in each, m apart: both ran the same motion.
  state.counters["topside_apart_m"] = (a - b).norm();
}
BENCHMARK(BM_SheerLegAgainstMuJoCo)->UseManualTime()->MinTime(3.0)->Unit(benchmark::kMillisecond);

// MuJoCo alone (for profiling it): items_per_second = mj_step calls per CPU second.
void BM_MuJoCoSheerLeg(benchmark::State& state) {
  std::string error;
  std::unique_ptr<SideBySide> s = Build(error);
  if (!s) {
    state.SkipWithError(error.c_str());
    return;
  }
  int64_t n = 0;
  for (auto _ : state) {
    Excite(*s, n, [&](int a, double v) { s->mujoco->SetWinchTarget(a, v); });
    s->mujoco->Step();
    ++n;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MuJoCoSheerLeg);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
