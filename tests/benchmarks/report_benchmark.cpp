// The sheer-leg report (target: the whole report < 3 s) and its parts apart: the statics of the
// plan (another part of the code base), the rendering of the three views of every step, their
// PNG encoding (target: a 1280x720 snapshot in well under 20 ms) and the page.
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

// The views the report draws of a step: isometric 1280x720 with labels, side and plan 960x540.
std::vector<RenderOptions> ReportViews() {
  std::vector<RenderOptions> out(3);
  out[0].preset = CameraPreset::kIsometric;
  out[1].preset = CameraPreset::kSide;
  out[2].preset = CameraPreset::kPlan;
  for (size_t i = 1; i < 3; ++i) {
    out[i].width = 960;
    out[i].height = 540;
    out[i].labels = false;
  }
  return out;
}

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

void BM_SheerLegStatics(benchmark::State& state) {
  const SceneModel model = Load();
  for (auto _ : state) {
    StaticPlan plan(model);
    benchmark::DoNotOptimize(plan.Run(static_cast<int>(model.plan.size()) - 1));
  }
}
BENCHMARK(BM_SheerLegStatics)->Unit(benchmark::kMillisecond)->Iterations(3);

// Every view of every step rendered (argument 0) or rendered and encoded (1).
void BM_SheerLegViews(benchmark::State& state) {
  const SceneModel model = Load();
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  std::vector<RenderState> states;
  for (const StepResult& s : steps) states.push_back(MakeRenderState(model, s.statics, s.name));
  Renderer renderer(model);
  Image image;
  std::string error;
  if (!renderer.Render(states[0], RenderOptions{}, image, error)) throw std::runtime_error(error);
  size_t bytes = 0;
  for (auto _ : state) {
    for (const RenderState& rs : states) {
      for (const RenderOptions& o : ReportViews()) {
        if (!renderer.Render(rs, o, image, error)) throw std::runtime_error(error);
        if (state.range(0) != 0) bytes += EncodePng(image).size();
      }
    }
  }
  state.counters["frames"] = static_cast<double>(3 * states.size());
  state.counters["png_kB_per_frame"] =
      state.range(0) != 0
          ? static_cast<double>(bytes) / 1e3 / (3.0 * states.size() * state.iterations())
          : 0.0;
}
BENCHMARK(BM_SheerLegViews)->Unit(benchmark::kMillisecond)->Arg(0)->Arg(1)->Iterations(3);

// PNG encoding of one 1280x720 snapshot.
void BM_EncodeSnapshotPng(benchmark::State& state) {
  const SceneModel model = Load();
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  Renderer renderer(model);
  Image image;
  std::string error;
  if (!renderer.Render(MakeRenderState(model, steps.back().statics, "hold"), RenderOptions{}, image,
                       error)) {
    throw std::runtime_error(error);
  }
  size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<unsigned char> png = EncodePng(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1e3;
}
BENCHMARK(BM_EncodeSnapshotPng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
