// One 1280x720 snapshot of the sheer-leg lift with its PNG (target < 150 ms), and the whole
// sheer-leg report: statics of every step, a snapshot each, the page (target < 10 s).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/compile/compiler.h"
#include "planner/cli/cli.h"
#include "planner/report/report.h"
#include "planner/run/static_plan.h"
#include "render/png.h"
#include "render/renderer.h"

namespace liftplan {
namespace {

const std::string kScene = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml";

SceneModel Load() {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(kScene, {}, diag);
  if (!m) throw std::runtime_error(diag.Format());
  return *m;
}

void BM_SnapshotWithPng(benchmark::State& state) {
  const SceneModel model = Load();
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  const RenderState rs = MakeRenderState(model, steps.back().statics, "sheer leg: hold");
  Renderer renderer(model);
  RenderOptions o;
  Image image;
  std::string error;
  if (!renderer.Render(rs, o, image, error)) throw std::runtime_error(error);  // context, meshes
  const std::string path =
      (std::filesystem::temp_directory_path() / "liftplan_render_benchmark.png").string();
  for (auto _ : state) {
    if (!renderer.Render(rs, o, image, error)) throw std::runtime_error(error);
    if (!WritePng(path, image, error)) throw std::runtime_error(error);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_SnapshotWithPng)->Unit(benchmark::kMillisecond);

void BM_RenderOnly(benchmark::State& state) {
  const SceneModel model = Load();
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  const RenderState rs = MakeRenderState(model, steps.back().statics, "sheer leg: hold");
  Renderer renderer(model);
  RenderOptions o;
  o.samples = static_cast<int>(state.range(0));
  o.shadows = state.range(1) != 0;
  Image image;
  std::string error;
  for (auto _ : state) {
    if (!renderer.Render(rs, o, image, error)) throw std::runtime_error(error);
  }
}
// Arguments: multisampling, shadows.
BENCHMARK(BM_RenderOnly)
    ->Unit(benchmark::kMillisecond)
    ->Args({4, 1})
    ->Args({2, 1})
    ->Args({1, 1})
    ->Args({4, 0});

void BM_SheerLegReport(benchmark::State& state) {
  const SceneModel model = Load();
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "liftplan_report_benchmark";
  for (auto _ : state) {
    std::ostringstream progress, err;
    if (WriteReport(model, out.string(), progress, err) != kExitOk) {
      throw std::runtime_error(err.str());
    }
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_SheerLegReport)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
