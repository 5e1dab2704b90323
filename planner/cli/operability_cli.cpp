#include "planner/cli/operability_cli.h"

#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/compile/units.h"
#include "planner/cli/cli.h"
#include "planner/operability/operability.h"
#include "planner/operability/operability_files.h"
#include "planner/operability/operability_tables.h"
#include "planner/output/output_files.h"

namespace liftplan {

const char kOperabilityUsage[] =
    "usage: liftplan operability SCENE --hs A:B:S --tp A:B:S --heading A:B:S --out DIR\n"
    "                            [--step NAME]... [--seeds N] [--duration T] [--dt T]\n"
    "                            [--gamma G] [--max-swing L] [--max-tip-heave L]\n"
    "                            [--jobs N] [--shard K/N] [--set PATH=VALUE]...\n"
    "\n"
    "Runs every plan step (or each --step) in the time domain in every sea state of the grid:\n"
    "JONSWAP seas of Hs A, A+S, ... B (--hs 0.5m:4m:0.5m), peak period Tp (--tp 4s:16s:1s) and\n"
    "heading (--heading 0deg:180deg:45deg, the direction the waves travel in, vessel frame),\n"
    "each with N seeds (default 1; seed = the scene's environment.seed + 0 .. N-1). The scene's\n"
    "environment gives the RAOs. A step starts from the static state at its start, waits while\n"
    "the waves build up (two peak periods), runs its move and wait and holds its end state until\n"
    "--duration (default 30min) has passed since the step began. Each case is judged against\n"
    "hook load (chart, computed DAF), rope MBL, slack, clearance, swing (--max-swing, default\n"
    "1 m), crane-tip heave (--max-tip-heave, default 2 m) and heave-compensation saturation.\n"
    "  --dt T        time step, default 0.001 s\n"
    "  --gamma G     JONSWAP peak enhancement, 1 to 7; default DNV-RP-C205's of Hs and Tp\n"
    "  --jobs N      worker processes, default one per CPU\n"
    "  --shard K/N   run only the cases i with i mod N = K-1 (1 <= K <= N); no tables\n"
    "  --out DIR     study.json and one case-NNNNNN.json per case; then operability.json, .csv\n"
    "                and .html. A run stopped and started again skips the cases DIR holds.\n"
    "DIR must be new, empty, or a folder of the same study. Exit 2 for bad input (nothing\n"
    "written), 3 when a case's time domain stopped (its cell says NO RESULT).\n";

const char kMergeUsage[] =
    "usage: liftplan merge DIR... [--out DIR]\n"
    "\n"
    "Builds the tables of an operability study (operability.json, .csv and .html) from the\n"
    "folders its shards wrote (liftplan operability --shard K/N), byte for byte those of a run\n"
    "of the whole study, into --out (default: the first DIR). Refuses folders of different\n"
    "scenes or studies, missing cases (named) and a case found twice with different results.\n";

namespace {

namespace fs = std::filesystem;

bool Fail(Outcome& outcome, const std::string& what) {
  outcome.Error(Fault::kBadInput, what);
  return false;
}

bool ParseCount(const std::string& name, const std::string& text, int lo, int hi, int& v,
                Outcome& outcome) {
  bool ok = !text.empty() && text.size() < 8 &&
            std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (ok) v = std::stoi(text);
  if (!ok || v < lo || v > hi) {
    return Fail(outcome, "operability: " + name + ": expected a whole number from " +
                             std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + text +
                             "'");
  }
  return true;
}

bool ParsePositive(const std::string& name, const std::string& text, Dimension d,
                   const char* example, double& v, Outcome& outcome) {
  if (text.empty()) return true;
  const QuantityResult q = ParseQuantity(text, d);
  if (!q.ok) return Fail(outcome, "operability: " + name + " " + text + ": " + q.error);
  if (!(q.value > 0.0))
    return Fail(outcome, "operability: " + name + ": expected a positive value such as '" +
                             example + "', got '" + text + "'");
  v = q.value;
  return true;
}

// The study from the options and the scene; false (message in outcome) for bad input.
bool MakeStudy(const CliOptions& a, const SceneModel& model, OperabilityStudy& s, int& jobs,
               int& shard_k, int& shard_n, Outcome& outcome) {
  const struct {
    const char* name;
    const std::string& text;
    Dimension d;
    std::vector<double>& values;
  } ranges[] = {{"--hs", a.hs, Dimension::kLength, s.hs},
                {"--tp", a.tp, Dimension::kTime, s.tp},
                {"--heading", a.heading, Dimension::kAngle, s.headings}};
  for (const auto& r : ranges) {
    std::string error;
    if (!ParseGridRange(r.text, r.d, r.values, error, 1000))
      return Fail(outcome, std::string("operability: ") + r.name + " " + r.text + ": " + error);
    if (r.d != Dimension::kAngle && !(r.values.front() > 0.0))
      return Fail(outcome, std::string("operability: ") + r.name + " " + r.text +
                               ": expected a positive START");
  }
  if (model.plan.empty()) return Fail(outcome, "operability: the scene has no plan steps");
  for (const std::string& name : a.steps) {
    int found = -1;
    for (size_t i = 0; i < model.plan.size(); ++i) {
      if (model.plan[i].name == name) found = static_cast<int>(i);
    }
    if (found < 0) {
      std::string known;
      for (const PlanStep& p : model.plan) known += (known.empty() ? "'" : ", '") + p.name + "'";
      return Fail(outcome,
                  "operability: --step: the plan has no step '" + name + "'; its steps: " + known);
    }
    if (std::find(s.steps.begin(), s.steps.end(), found) != s.steps.end())
      return Fail(outcome, "operability: --step '" + name + "' given twice");
    s.steps.push_back(found);
  }
  std::sort(s.steps.begin(), s.steps.end());
  if (s.steps.empty()) {
    for (size_t i = 0; i < model.plan.size(); ++i) s.steps.push_back(static_cast<int>(i));
  }
  if (!a.seeds.empty() && !ParseCount("--seeds", a.seeds, 1, 1000, s.seeds, outcome)) return false;
  s.base_seed = model.environment.present ? model.environment.seed : 0;
  if (!ParsePositive("--duration", a.duration, Dimension::kTime, "30 min", s.duration, outcome) ||
      !ParsePositive("--dt", a.dt, Dimension::kTime, "0.01 s", s.dt, outcome) ||
      !ParsePositive("--max-swing", a.max_swing, Dimension::kLength, "1 m", s.max_swing, outcome) ||
      !ParsePositive("--max-tip-heave", a.max_tip_heave, Dimension::kLength, "2 m", s.max_tip_heave,
                     outcome)) {
    return false;
  }
  if (!a.gamma.empty()) {
    const QuantityResult q = ParseQuantity(a.gamma, Dimension::kDimensionless);
    if (!q.ok || !(q.value >= 1.0 && q.value <= 7.0))
      return Fail(outcome, "operability: --gamma: expected a peak enhancement from 1 to 7, got '" +
                               a.gamma + "'");
    s.gamma = q.value;
  }
  cpu_set_t cpus;
  jobs = sched_getaffinity(0, sizeof cpus, &cpus) == 0 ? CPU_COUNT(&cpus) : 1;
  if (!a.jobs.empty() && !ParseCount("--jobs", a.jobs, 1, 1024, jobs, outcome)) return false;
  shard_k = shard_n = 1;
  if (!a.shard.empty()) {
    std::string error;
    if (!ParseShard(a.shard, shard_k, shard_n, error))
      return Fail(outcome, "operability: --shard: " + error);
  }
  const std::string refused = CheckStudyAgainstScene(model, s);
  if (!refused.empty()) {
    outcome.ErrorLine(Fault::kBadInput, refused);  // with its place in the RAO file, or not
    return false;
  }
  return true;
}

std::string FileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// DIR must be new, empty, or hold this very study: false (message in outcome) otherwise.
bool CheckOutDir(const std::string& dir, const StudyInfo& info, Outcome& outcome) {
  std::error_code ec;
  const fs::path p(dir);
  if (!fs::exists(p, ec)) {
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
      return Fail(outcome, "operability: --out " + dir + ": its parent folder does not exist");
    return true;
  }
  if (!fs::is_directory(p, ec))
    return Fail(outcome, "operability: --out " + dir + ": not a folder");
  const fs::path study = p / kStudyFile;
  if (fs::exists(study, ec)) {
    if (FileText(study) == info.text) return true;
    StudyInfo other;
    std::string error;
    const bool read = ReadStudyInfo(study.string(), other, error);
    return Fail(outcome, "operability: --out " + dir + ": holds " +
                             (read && other.scene_sha256 != info.scene_sha256
                                  ? "a study of another scene (SHA-256 " + other.scene_sha256 + ")"
                                  : std::string("another study (the grid, the settings or the "
                                                "--set overrides differ)")) +
                             "; give a new folder");
  }
  if (!fs::is_empty(p, ec))
    return Fail(outcome, "operability: --out " + dir +
                             ": a folder that is neither empty nor an operability study's");
  return true;
}

bool CaseDone(const fs::path& dir, const StudyInfo& info, int index) {
  const fs::path p = dir / CaseFileName(index);
  std::error_code ec;
  if (!fs::exists(p, ec)) return false;
  CaseResult r;
  bool same = false;
  std::string error;
  return ReadCaseFile(p.string(), info, r, same, error) && r.c.index == index;
}

void Progress(std::ostream& out, int done, int total) {
  const int width = 40;
  const int filled = total > 0 ? done * width / total : width;
  out << "\r[" << std::string(static_cast<size_t>(filled), '#')
      << std::string(static_cast<size_t>(width - filled), '.') << "] " << done << "/" << total
      << " cases" << std::flush;
}

// Runs the pending cases, `jobs` worker processes at a time; the first that fails stops the
// study (in `outcome`).
void RunWorkers(const CliOptions& a, const StudyInfo& info, const std::vector<int>& pending,
                int jobs, std::ostream& out, Outcome& outcome) {
  std::ostream& err = outcome.stream();
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) {
    return outcome.Error(Fault::kBadInput,
                         std::string("operability: cannot find this program (/proc/self/exe): ") +
                             std::strerror(errno));
  }
  exe[n] = '\0';
  const bool bar = isatty(STDOUT_FILENO) == 1;
  std::map<pid_t, int> running;  // pid -> case index
  size_t next = 0;
  int done = 0;
  const pid_t parent = getpid();
  if (bar) Progress(out, 0, static_cast<int>(pending.size()));
  while (next < pending.size() || !running.empty()) {
    while (!outcome.Failed() && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const int index = pending[next++];
      std::vector<std::string> argv = a.args;
      argv.insert(argv.end(), {"--case", std::to_string(index)});
      std::vector<char*> cargv;
      cargv.push_back(exe);
      for (std::string& s : argv) cargv.push_back(s.data());
      cargv.push_back(nullptr);
      out.flush();
      err.flush();
      const pid_t pid = fork();
      if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);  // the worker ends with the command
        if (getppid() != parent) _exit(kExitNotConverged);
        execv(exe, cargv.data());
        _exit(127);
      }
      if (pid < 0) {
        // The study did not finish: exit 3, as a worker that did not.
        outcome.Error(Fault::kNoEquilibrium,
                      std::string("operability: cannot start a worker: ") + std::strerror(errno));
        break;
      }
      running[pid] = index;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int index = it->second;
    running.erase(it);
    ++done;
    if (bar) Progress(out, done, static_cast<int>(pending.size()));
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok && !outcome.Failed()) {
      err << "\n";  // after the worker's own message
      outcome.Error(WIFEXITED(status) && WEXITSTATUS(status) == kExitBadInput
                        ? Fault::kBadInput
                        : Fault::kNoEquilibrium,
                    "operability: the worker of " +
                        CaseText(info, EnumerateCases(info.study)[static_cast<size_t>(index)]) +
                        (WIFSIGNALED(status)
                             ? " was killed by signal " + std::to_string(WTERMSIG(status))
                             : " ended with exit code " + std::to_string(WEXITSTATUS(status))));
    }
  }
  if (bar) out << "\n";
}

// A worker: one case, its file written whole.
void RunCase(const CliOptions& a, const SceneModel& model, const StudyInfo& info,
             Outcome& outcome) {
  const std::vector<OperabilityCase> cases = EnumerateCases(info.study);
  int index = -1;
  if (!ParseCount("--case", a.case_index, 0, std::max(0, info.cases - 1), index, outcome)) return;
  if (FileText(fs::path(a.out) / kStudyFile) != info.text) {
    return outcome.Error(Fault::kBadInput,
                         "operability: --case: " + a.out + " holds no study.json of this study");
  }
  CaseResult r;
  RunOperabilityCase(model, info.study, cases[static_cast<size_t>(index)], r, outcome);
  if (outcome.Failed()) return;
  std::string error;
  if (!WriteOutputFile((fs::path(a.out) / CaseFileName(index)).string(), CaseJson(info, r),
                       error)) {
    outcome.Error(Fault::kIo, "operability: " + error);
  }
}

}  // namespace

void RunOperability(const SceneModel& model, const CliOptions& a, std::ostream& out,
                    Outcome& outcome) {
  std::ostream& err = outcome.stream();  // progress, and the messages of the study's parts
  OperabilityStudy study;
  int jobs = 1, shard_k = 1, shard_n = 1;
  if (!MakeStudy(a, model, study, jobs, shard_k, shard_n, outcome)) return;
  StudyInfo info;
  std::string error;
  if (!MakeStudyInfo(model, a.overrides, study, info, error))
    return outcome.Error(Fault::kBadInput, "operability: " + error);
  if (!a.case_index.empty()) return RunCase(a, model, info, outcome);
  if (!CheckOutDir(a.out, info, outcome)) return;
  std::error_code ec;
  fs::create_directory(a.out, ec);
  if (ec) return outcome.Error(Fault::kIo, "operability: --out " + a.out + ": " + ec.message());
  const fs::path study_path = fs::path(a.out) / kStudyFile;
  if (FileText(study_path) != info.text &&
      !WriteOutputFile(study_path.string(), info.text, error)) {
    return outcome.Error(Fault::kIo, "operability: " + error);
  }
  const std::vector<int> mine = ShardCases(info.cases, shard_k, shard_n);
  std::vector<int> pending;
  for (int i : mine) {
    if (!CaseDone(a.out, info, i)) pending.push_back(i);
  }
  err << "operability: " << info.cases << " cases";
  if (!a.shard.empty()) err << ", shard " << shard_k << "/" << shard_n << ": " << mine.size();
  err << "; " << mine.size() - pending.size() << " done before, " << pending.size() << " to run on "
      << std::min<size_t>(static_cast<size_t>(jobs), pending.size()) << " workers\n";
  RunWorkers(a, info, pending, jobs, out, outcome);
  if (outcome.Failed()) return;
  if (!a.shard.empty()) {
    err << "operability: shard " << shard_k << "/" << shard_n << " done in " << a.out
        << "; 'liftplan merge' builds the tables from every shard's folder\n";
    return;
  }
  WriteOperabilityTables({a.out}, a.out, outcome);
  const int tables = outcome.ExitCode();
  if (tables == kExitOk || tables == kExitNotConverged)
    err << "operability: tables in " << (fs::path(a.out) / "operability.html").string() << "\n";
}

void RunMerge(const CliOptions& o, std::ostream&, Outcome& outcome) {
  const std::string target = o.out.empty() ? o.folders[0] : o.out;
  WriteOperabilityTables(o.folders, target, outcome);
  const int code = outcome.ExitCode();
  if (code == kExitOk || code == kExitNotConverged) {
    outcome.stream() << "merge: tables in " << (fs::path(target) / "operability.html").string()
                     << "\n";
  }
}

}  // namespace liftplan
