// Statics speed: one four-hook equilibrium from a warm start, the sheer leg re-solved after a
// 0.1 deg luff change (what a dragged slider does), the cold solve of every shipped scene's
// plan, and the E4 slew sweep. Counters: Newton iterations per solve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/run/static_plan.h"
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

// The sheer leg after luff-back (topside hanging on four hooks): one luff controller moved by
// 0.1 deg and back, each statics solve warm-started from the one before (the solver alone: a
// dragged slider's frame, without the checks and skew-load cases a plan step adds).
void SheerLegLuffReSolve(benchmark::State& state, const char* controller, double degrees) {
  const SceneModel m = LoadShippedScene("sheer_leg_platform.yaml");
  StaticPlan plan(m);
  int hanging = -1;
  for (size_t i = 0; i < m.plan.size(); ++i) {
    if (m.plan[i].name == "luff-back") hanging = static_cast<int>(i);
  }
  const std::vector<StepResult> steps = hanging < 0 ? std::vector<StepResult>{} : plan.Run(hanging);
  if (steps.empty() || !steps.back().statics.converged) {
    state.SkipWithError("plan did not converge");
    return;
  }
  // The plan's attachments, tugger tensions and supports in force at luff-back.
  std::vector<bool> active;
  std::vector<double> tension, support;
  for (const Rope& r : m.ropes) {
    active.push_back(r.initially_active);
    tension.push_back(r.tension);
  }
  for (const Body& b : m.bodies) {
    support.push_back(b.supports.vertices.empty() ? std::nan("") : b.supports.height);
  }
  for (int i = 0; i <= hanging; ++i) {
    const PlanStep& step = m.plan[i];
    for (int r : step.attach) active[r] = true;
    for (int r : step.detach) active[r] = false;
    for (const PlanStep::TuggerTension& t : step.tuggers) tension[t.rope] = t.tension;
    for (const PlanStep::SupportHeight& h : step.supports) {
      support[h.body] = h.remove ? std::nan("") : h.height;
    }
  }
  StaticsSolver solver(m);
  Configuration config = plan.configuration();
  std::vector<double> forces = steps.back().statics.constraint_forces;
  std::vector<StaticsTarget> targets = steps.back().targets;
  const int luff = m.FindController(controller);
  StaticsTarget* target = nullptr;
  for (StaticsTarget& t : targets) {
    if (t.controller == luff) target = &t;
  }
  if (target == nullptr) {
    targets.push_back({luff, degrees * kPi / 180.0});
    target = &targets.back();
  }
  int64_t iterations = 0, solves = 0;
  for (auto _ : state) {
    target->value = (solves % 2 == 0 ? degrees + 0.1 : degrees) * kPi / 180.0;
    const StaticsResult r = solver.Solve(config, targets, active, tension, forces, support);
    if (!r.converged) state.SkipWithError("did not converge");
    forces = r.constraint_forces;
    iterations += r.iterations;
    ++solves;
  }
  state.counters["newton_iterations"] =
      benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(solves));
}
void BM_SheerLegAFrameLuff01Deg(benchmark::State& state) {
  SheerLegLuffReSolve(state, "sheer_leg.aframe_luff", 76.0);
}
BENCHMARK(BM_SheerLegAFrameLuff01Deg)->Unit(benchmark::kMillisecond);
void BM_SheerLegJibLuff01Deg(benchmark::State& state) {
  SheerLegLuffReSolve(state, "sheer_leg.jib_luff", 40.0);
}
BENCHMARK(BM_SheerLegJibLuff01Deg)->Unit(benchmark::kMillisecond);

// Every shipped scene's whole plan from the scene as written (statics of every step and of
// the instants checked along each move), as `liftplan solve` does it.
void BM_ColdPlan(benchmark::State& state, const char* scene) {
  const SceneModel m = LoadShippedScene(scene);
  int64_t iterations = 0, steps = 0;
  for (auto _ : state) {
    StaticPlan plan(m);
    const std::vector<StepResult> r = plan.Run(static_cast<int>(m.plan.size()) - 1);
    if (r.size() != m.plan.size() || !r.back().statics.converged) {
      state.SkipWithError("plan did not converge");
    }
    for (const StepResult& s : r) iterations += s.statics.iterations;
    steps += static_cast<int64_t>(r.size());
  }
  state.counters["newton_iterations_per_step"] =
      benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(steps));
}
BENCHMARK_CAPTURE(BM_ColdPlan, e4_simple_crane, "e4_simple_crane.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, fpso_crane, "fpso_crane.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, knuckle_boom, "knuckle_boom.yaml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, sheer_leg_platform, "sheer_leg_platform.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, spreader_yaw_tuggers, "spreader_yaw_tuggers.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, tandem_heavy_lift, "tandem_heavy_lift.yaml")
    ->Unit(benchmark::kMillisecond);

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
