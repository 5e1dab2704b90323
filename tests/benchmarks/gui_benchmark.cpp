// The interactive window's frame while a controller is dragged: the warm re-solve with its
// checks, the report's renderer drawing the view, the texture upload, ImGui's panels and the
// swap. The sheer leg does not slew (its A-frame stands on a heel pin), so its A-frame luff is
// the slider dragged: after luff-back the 900 t topside hangs on four hooks, and every frame
// moves the luff by up to 0.5 deg as a hand on a slider does. Target: median frame <= 16 ms.
// The argument is the view's live size in percent of the panel's (GuiWindowOptions::
// live_view_scale): 100 draws every frame at full size.
//
// Reported: the median and 90th percentile wall time of a frame, and the median CPU time of a
// frame summed over the process's threads (median_frame_cpu_ms; llvmpipe draws on threads of its
// own, and on a machine shared with others the wall time follows the load).
// Needs a display: run it under Xvfb, e.g.
//   xvfb-run -a -s "-screen 0 1280x800x24" build/tests/benchmarks/gui_benchmark
// Without one it says so and runs nothing. For instruction counts, fewer frames (the difference
// of two such runs is what the frames take):
//   GUI_BENCHMARK_FRAMES=20 xvfb-run -a -s "-screen 0 1280x800x24" valgrind --tool=callgrind
//     build/tests/benchmarks/gui_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "engine/base/numbers.h"
#include "planner/gui/window.h"

namespace liftplan {
namespace {

// CPU time of the whole process (every thread: llvmpipe's rasterisers too), ms.
double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void BM_SheerLegFrameWhileDraggingLuff(benchmark::State& state) {
  std::string error;
  std::unique_ptr<GuiSession> session = GuiSession::Open(
      std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml", {}, error);
  if (!session) {
    state.SkipWithError(error.c_str());
    return;
  }
  if (!session->ShowStep(3)) {  // luff-back: the topside hanging
    state.SkipWithError("luff-back has no equilibrium");
    return;
  }
  // The view's size while dragging, in percent of the panel's (100: every frame at full size,
  // as before the live size).
  GuiWindowOptions options;
  options.live_view_scale = static_cast<double>(state.range(0)) / 100.0;
  std::unique_ptr<GuiWindow> window = GuiWindow::Open(*session, options, error);
  if (!window) {
    state.SkipWithError(error.c_str());
    return;
  }
  for (int i = 0; i < 5; ++i) window->Frame();
  const int luff = session->model().FindController("sheer_leg.aframe_luff");
  std::vector<double> frame_ms, cpu_ms;
  int i = 0;
  for (auto _ : state) {
    const double deg = 76.0 + 0.5 * std::sin(0.05 * i++);
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = ProcessCpuMs();
    session->SetReference(luff, deg * kPi / 180.0, error);
    window->Frame();
    frame_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu_ms.push_back(ProcessCpuMs() - cpu0);
    if (!session->diagnosis().empty()) {
      state.SkipWithError(session->diagnosis().c_str());
      break;
    }
  }
  if (!frame_ms.empty()) {
    state.counters["median_frame_ms"] = Median(frame_ms);
    std::sort(frame_ms.begin(), frame_ms.end());
    state.counters["p90_frame_ms"] = frame_ms[frame_ms.size() * 9 / 10];
    // The CPU the frame costs, all threads summed: on a loaded machine the wall time grows with
    // the load, this much less.
    state.counters["median_frame_cpu_ms"] = Median(cpu_ms);
  }
}
// Registered in main: GUI_BENCHMARK_FRAMES frames (200 when unset), fewer under callgrind.

// The same drag without the window: the warm re-solve with the checks alone, to tell the
// frame's solve from its drawing.
void BM_SheerLegReSolveAndChecks(benchmark::State& state) {
  std::string error;
  std::unique_ptr<GuiSession> session = GuiSession::Open(
      std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml", {}, error);
  if (!session || !session->ShowStep(3)) {
    state.SkipWithError("the sheer leg's luff-back has no equilibrium");
    return;
  }
  const int luff = session->model().FindController("sheer_leg.aframe_luff");
  int i = 0;
  for (auto _ : state) {
    session->SetReference(luff, (76.0 + 0.5 * std::sin(0.05 * i++)) * kPi / 180.0, error);
    session->Update();
    if (!session->diagnosis().empty()) state.SkipWithError(session->diagnosis().c_str());
  }
}
BENCHMARK(BM_SheerLegReSolveAndChecks)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liftplan

int main(int argc, char** argv) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    std::printf(
        "gui_benchmark: no display, nothing run; run it under a virtual display:\n"
        "  xvfb-run -a -s \"-screen 0 1280x800x24\" %s\n",
        argv[0]);
    return 0;
  }
  const char* frames = std::getenv("GUI_BENCHMARK_FRAMES");
  const int n = frames != nullptr && std::atoi(frames) > 0 ? std::atoi(frames) : 200;
  benchmark::RegisterBenchmark("BM_SheerLegFrameWhileDraggingLuff",
                               liftplan::BM_SheerLegFrameWhileDraggingLuff)
      ->Arg(100)
      ->Arg(50)
      ->Arg(25)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(n);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
