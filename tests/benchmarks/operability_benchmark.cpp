// An operability study of 16 cases on 1 and on 2 worker processes (`liftplan operability
// --jobs N`, the command itself run as a process): the FPSO crane of
// scenes/fpso_lift_in_waves.yaml holding its load (the step 'hold'), 2 headings x 2 Hs x 4 Tp,
// each case 60 s of exposure at a 5 ms step. The target: 2 workers in at most 0.6 x the time of
// 1 on this 2-core machine (BM_OperabilityStudy/2 against /1; real time, whole study: the
// workers' start-up, the scene compiled in each, the case files and the tables included).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

int RunStudy(const std::string& out, int jobs) {
  std::vector<std::string> args = {
      LIFTPLAN_CLI,
      "operability",
      std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/fpso_lift_in_waves.yaml",
      "--step",
      "hold",
      "--hs",
      "1m:2m:1m",
      "--tp",
      "7s:10s:1s",
      "--heading",
      "90deg:180deg:90deg",
      "--duration",
      "60s",
      "--dt",
      "0.005s",
      "--jobs",
      std::to_string(jobs),
      "--out",
      out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, LIFTPLAN_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void BM_OperabilityStudy(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const fs::path dir =
      fs::temp_directory_path() / ("liftplan-operability-bench-" + std::to_string(getpid()));
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    state.ResumeTiming();
    const int code = RunStudy(dir.string(), jobs);
    if (code != 0) {
      state.SkipWithError(("liftplan operability exited with " + std::to_string(code)).c_str());
      break;
    }
  }
  fs::remove_all(dir);
  state.counters["cases"] = 16;
  state.counters["workers"] = jobs;
}
BENCHMARK(BM_OperabilityStudy)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
