// What the command line writes: files (simulate --csv, solve --write-expect) and report folders
// (report --out, sweep --report) are whole or untouched, never destroy what is not theirs, honour
// the umask, follow links, stream to /dev/stdout and FIFOs, survive concurrent runs and kills.
// The runs that must be separate processes (two at once, a kill) start the `liftplan` command.
#include "planner/output/output_files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>  // mkdtemp
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "planner/cli/cli.h"
#include "planner/report/report.h"
#include "tests/test_support.h"

extern char** environ;

namespace liftplan {
namespace {
namespace fs = std::filesystem;

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/";
const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";
const std::string kLowerScene = kData + "simulate/simulate_e4_lower.yaml";

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh folder, removed with everything in it at the end of the test.
class TempFolder {
 public:
  TempFolder() {
    std::string t = (fs::temp_directory_path() / "liftplan_output_test.XXXXXX").string();
    if (mkdtemp(t.data()) != nullptr) path_ = t;
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Every entry under a folder, with its content for files ("name/" for folders, "name -> to"
// for links), to show that something was left exactly as it was.
std::set<std::string> Snapshot(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().lexically_relative(dir).string();
    if (e.is_symlink()) {
      out.insert(name + " -> " + fs::read_symlink(e.path()).string());
    } else if (e.is_directory()) {
      out.insert(name + "/");
    } else {
      out.insert(name + ": " + Read(e.path()));
    }
  }
  return out;
}

std::set<std::string> Names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

mode_t Mode(const fs::path& p) {
  struct stat st;
  EXPECT_EQ(lstat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

// Sets the umask for its lifetime.
class Umask {
 public:
  explicit Umask(mode_t mask) : old_(umask(mask)) {}
  ~Umask() { umask(old_); }

 private:
  mode_t old_;
};

// A process id that no process has any more: a child that has ended and been reaped.
pid_t DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

// --- The liftplan command as a process --------------------------------------------------------

// Starts `liftplan ARGS...` with `env` added to the environment and its standard output on
// `out_fd` (/dev/null when -1).
pid_t Start(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
            int out_fd = -1) {
  std::vector<std::string> argv_s = {LIFTPLAN_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s(env);
  bool lsan_options = false;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "LIFTPLAN_TEST_CRASH_AT=", 23) != 0) env_s.push_back(*e);
    lsan_options = lsan_options || std::strncmp(*e, "LSAN_OPTIONS=", 13) == 0;
  }
  // Under the sanitizers the command that renders needs OSMesa's known leak suppressed, as
  // liftplan_tests has it built in (tests/lsan.supp).
  if (!lsan_options) {
    env_s.push_back("LSAN_OPTIONS=suppressions=" + std::string(LIFTPLAN_SOURCE_DIR) +
                    "/tests/lsan.supp");
  }
  std::vector<char*> envp;
  for (std::string& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (out_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, LIFTPLAN_CLI, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << std::strerror(rc);
  return rc == 0 ? pid : -1;
}

// The exit status of a started process (128 + the signal when a signal ended it).
int Wait(pid_t pid) {
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int RunLiftplan(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  return Wait(Start(args, env));
}

// Runs the command with its standard output in a pipe; returns the exit status and the output.
int RunCapturing(const std::vector<std::string>& args, std::string& output) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = Start(args, {}, fds[1]);
  close(fds[1]);
  output.clear();
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    output.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);
  return Wait(pid);
}

std::vector<std::string> SimulateArgs(const std::string& csv) {
  return {"simulate", kLowerScene, "--dt", "0.01 s", "--csv", csv};
}

// The CSV of one undisturbed run, to compare the others with.
std::string ReferenceCsv() {
  static const std::string csv = [] {
    TempFolder tmp;
    const fs::path f = tmp.path() / "reference.csv";
    EXPECT_EQ(Cli(SimulateArgs(f.string())).code, kExitOk);
    return Read(f);
  }();
  return csv;
}

// --- OutputFile ------------------------------------------------------------------------------

TEST(OutputFile, NothingIsAtThePathUntilCommitAndDiscardLeavesNothing) {
  TempFolder tmp;
  const fs::path f = tmp.path() / "out.txt";
  std::string error;
  {
    OutputFile file;
    ASSERT_TRUE(file.Open(f.string(), error)) << error;
    EXPECT_FALSE(file.direct());
    file.stream() << "first half\n";
    EXPECT_FALSE(fs::exists(f));
    file.Discard();
  }
  EXPECT_TRUE(Names(tmp.path()).empty());
  {
    OutputFile file;
    ASSERT_TRUE(file.Open(f.string(), error)) << error;
    file.stream() << "never committed\n";
  }  // the destructor discards
  EXPECT_TRUE(Names(tmp.path()).empty());
  ASSERT_TRUE(WriteOutputFile(f.string(), "whole\n", error)) << error;
  EXPECT_EQ(Read(f), "whole\n");
  EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"out.txt"}));
}

TEST(OutputFile, ANewFileHonoursTheUmaskAReplacedOneKeepsItsMode) {
  TempFolder tmp;
  std::string error;
  {
    Umask mask(022);
    ASSERT_TRUE(WriteOutputFile((tmp.path() / "a.csv").string(), "a\n", error)) << error;
  }
  {
    Umask mask(077);
    ASSERT_TRUE(WriteOutputFile((tmp.path() / "b.csv").string(), "b\n", error)) << error;
  }
  EXPECT_EQ(Mode(tmp.path() / "a.csv"), 0644u);
  EXPECT_EQ(Mode(tmp.path() / "b.csv"), 0600u);
  chmod((tmp.path() / "a.csv").c_str(), 0640);
  ASSERT_TRUE(WriteOutputFile((tmp.path() / "a.csv").string(), "new\n", error)) << error;
  EXPECT_EQ(Read(tmp.path() / "a.csv"), "new\n");
  EXPECT_EQ(Mode(tmp.path() / "a.csv"), 0640u);
}

TEST(OutputFile, ALinkStaysALinkAndItsTargetIsReplaced) {
  TempFolder tmp;
  fs::create_directories(tmp.path() / "data");
  Write(tmp.path() / "data" / "real.csv", "old\n");
  fs::create_symlink("data/real.csv", tmp.path() / "link.csv");
  fs::create_symlink("data/later.csv", tmp.path() / "dangling.csv");  // no target yet
  std::string error;
  ASSERT_TRUE(WriteOutputFile((tmp.path() / "link.csv").string(), "new\n", error)) << error;
  ASSERT_TRUE(WriteOutputFile((tmp.path() / "dangling.csv").string(), "made\n", error)) << error;
  EXPECT_EQ(Snapshot(tmp.path()),
            (std::set<std::string>{"data/", "data/real.csv: new\n", "data/later.csv: made\n",
                                   "link.csv -> data/real.csv", "dangling.csv -> data/later.csv"}));
}

TEST(OutputFile, OtherFilesBesideItSurviveAndKilledRunsLeftoversGo) {
  TempFolder tmp;
  const fs::path f = tmp.path() / "out.csv";
  // What earlier versions used as temporary names, and other files: all someone's data.
  Write(tmp.path() / "out.csv.tmp", "mine\n");
  Write(tmp.path() / ".out.csv.tmp", "mine too\n");
  Write(tmp.path() / ".out.csv.liftplan-notes", "keep\n");
  // A temporary file of a run that was killed, and one of a run that is still going (pid 1).
  const std::string dead = ".out.csv.liftplan-" + std::to_string(DeadPid()) + "-0";
  Write(tmp.path() / dead, "half a run\n");
  Write(tmp.path() / ".out.csv.liftplan-1-0", "a live run\n");
  std::string error;
  ASSERT_TRUE(WriteOutputFile(f.string(), "whole\n", error)) << error;
  EXPECT_EQ(Snapshot(tmp.path()),
            (std::set<std::string>{"out.csv: whole\n", "out.csv.tmp: mine\n",
                                   ".out.csv.tmp: mine too\n", ".out.csv.liftplan-notes: keep\n",
                                   ".out.csv.liftplan-1-0: a live run\n"}));
}

TEST(OutputFile, AFifoGetsTheLinesAsTheyAreWritten) {
  TempFolder tmp;
  const fs::path fifo = tmp.path() / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  std::string error;
  OutputFile file;
  ASSERT_TRUE(file.Open(fifo.string(), error)) << error;
  EXPECT_TRUE(file.direct());
  file.stream() << "row 1\n";
  char buffer[64] = {};
  // The line is there before the file is committed: it is not held back.
  EXPECT_EQ(read(reader, buffer, sizeof buffer), 6);
  EXPECT_STREQ(buffer, "row 1\n");
  file.stream() << "row 2\n";
  ASSERT_TRUE(file.Commit(error)) << error;
  std::memset(buffer, 0, sizeof buffer);
  EXPECT_EQ(read(reader, buffer, sizeof buffer), 6);
  EXPECT_STREQ(buffer, "row 2\n");
  close(reader);
  EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"pipe"}));  // still the FIFO, no file
  struct stat st;
  ASSERT_EQ(lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(OutputFile, AFolderOrAMissingFolderIsRefused) {
  TempFolder tmp;
  std::string error;
  OutputFile file;
  EXPECT_FALSE(file.Open(tmp.path().string(), error));
  EXPECT_EQ(error, "'" + tmp.path().string() + "' is a folder");
  EXPECT_FALSE(file.Open((tmp.path() / "no_such" / "out.csv").string(), error));
  EXPECT_EQ(error, "cannot create a file in '" + (tmp.path() / "no_such").string() +
                       "': No such file or directory");
  EXPECT_TRUE(Names(tmp.path()).empty());
}

// --- simulate --csv and solve --write-expect ---------------------------------------------------

TEST(OutputCsv, TwoRunsAtOnceOnOneFileLeaveOneWholeRun) {
  const std::string reference = ReferenceCsv();
  ASSERT_GT(reference.size(), 1000u);
  TempFolder tmp;
  const fs::path f = tmp.path() / "shared.csv";
  for (int round = 0; round < 2; ++round) {
    const pid_t a = Start(SimulateArgs(f.string()));
    const pid_t b = Start(SimulateArgs(f.string()));
    EXPECT_EQ(Wait(a), kExitOk);
    EXPECT_EQ(Wait(b), kExitOk);
    EXPECT_EQ(Read(f), reference) << "round " << round;
    EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"shared.csv"}));
  }
}

// A kill once the temporary file is whole but before it is renamed leaves the old file; the
// next run removes the killed run's temporary file.
TEST(OutputCsv, AKillBeforeTheRenameLeavesTheOldFile) {
  TempFolder tmp;
  const fs::path f = tmp.path() / "out.csv";
  Write(f, "the last run\n");
  EXPECT_EQ(RunLiftplan(SimulateArgs(f.string()), {"LIFTPLAN_TEST_CRASH_AT=before-rename"}),
            kCrashExitCode);
  EXPECT_EQ(Read(f), "the last run\n");
  std::set<std::string> names = Names(tmp.path());
  ASSERT_EQ(names.size(), 2u);
  names.erase("out.csv");
  EXPECT_EQ(names.begin()->rfind(".out.csv.liftplan-", 0), 0u) << *names.begin();
  EXPECT_EQ(Read(tmp.path() / *names.begin()), ReferenceCsv());  // whole, just not in place
  EXPECT_EQ(RunLiftplan(SimulateArgs(f.string())), kExitOk);
  EXPECT_EQ(Read(f), ReferenceCsv());
  EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"out.csv"}));
}

TEST(OutputCsv, AnExistingTmpFileAndALinkSurvive) {
  TempFolder tmp;
  Write(tmp.path() / "out.csv.tmp", "someone's data\n");
  fs::create_directories(tmp.path() / "runs");
  fs::create_symlink("runs/today.csv", tmp.path() / "out.csv");
  const CliRun run = Cli(SimulateArgs((tmp.path() / "out.csv").string()));
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_EQ(Read(tmp.path() / "out.csv.tmp"), "someone's data\n");
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "out.csv"));
  EXPECT_EQ(fs::read_symlink(tmp.path() / "out.csv"), "runs/today.csv");
  EXPECT_EQ(Read(tmp.path() / "runs" / "today.csv"), ReferenceCsv());
  EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"out.csv", "out.csv.tmp", "runs"}));
  EXPECT_EQ(Names(tmp.path() / "runs"), (std::set<std::string>{"today.csv"}));
}

TEST(OutputCsv, DevStdoutStreamsTheRowsBeforeTheResults) {
  std::string output;
  ASSERT_EQ(RunCapturing(SimulateArgs("/dev/stdout"), output), kExitOk);
  // The rows went out while the plan ran: all of them, then the text that follows the run.
  const std::string reference = ReferenceCsv();
  ASSERT_GE(output.size(), reference.size());
  EXPECT_EQ(output.substr(0, reference.size()), reference);
  EXPECT_EQ(output.compare(reference.size(), 6, "scene "), 0) << output.substr(reference.size());
  EXPECT_NE(output.find("step 2 'lower':"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST(OutputCsv, JsonAndCsvOnStandardOutputAtOnceAreRefused) {
  TempFolder tmp;
  fs::create_symlink("/dev/stdout", tmp.path() / "out.csv");
  for (const std::string& csv : {std::string("/dev/stdout"), std::string("/proc/self/fd/1"),
                                 (tmp.path() / "out.csv").string()}) {
    const CliRun run = Cli({"simulate", kLowerScene, "--json", "--csv", csv});
    EXPECT_EQ(run.code, kExitBadInput) << csv;
    EXPECT_EQ(run.err, "liftplan: error: simulate: --json and --csv " + csv +
                           " would both write to standard output; give --csv a file\n");
    EXPECT_EQ(run.out, "");
  }
  EXPECT_FALSE(IsStandardOutput("/dev/stderr"));
  EXPECT_FALSE(IsStandardOutput((tmp.path() / "other.csv").string()));
}

TEST(OutputCsv, AnUnwritablePlaceIsBadInputWithTheReason) {
  TempFolder tmp;
  const CliRun run = Cli(SimulateArgs((tmp.path() / "no_such" / "out.csv").string()));
  EXPECT_EQ(run.code, kExitBadInput);
  EXPECT_EQ(run.err, "liftplan: error: simulate: --csv " +
                         (tmp.path() / "no_such" / "out.csv").string() +
                         ": cannot create a file in '" + (tmp.path() / "no_such").string() +
                         "': No such file or directory\n");
  EXPECT_EQ(run.out, "");
}

TEST(OutputExpect, WriteExpectFollowsALinkAndSparesOtherFiles) {
  TempFolder tmp;
  Write(tmp.path() / ".golden.json.tmp", "someone's data\n");
  Write(tmp.path() / "golden-v1.json", "old\n");
  fs::create_symlink("golden-v1.json", tmp.path() / "golden.json");
  const std::string scene = kScenes + "e4_simple_crane.yaml";
  const CliRun run = Cli({"solve", scene, "--write-expect", (tmp.path() / "golden.json").string()});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_EQ(fs::read_symlink(tmp.path() / "golden.json"), "golden-v1.json");
  TempFolder plain;
  ASSERT_EQ(Cli({"solve", scene, "--write-expect", (plain.path() / "e4.json").string()}).code,
            kExitOk);
  EXPECT_EQ(Read(tmp.path() / "golden-v1.json"), Read(plain.path() / "e4.json"));
  EXPECT_NE(Read(plain.path() / "e4.json").find("\"crane.main_hook\""), std::string::npos);
  EXPECT_EQ(Read(tmp.path() / ".golden.json.tmp"), "someone's data\n");
  EXPECT_EQ(Names(tmp.path()),
            (std::set<std::string>{"golden.json", "golden-v1.json", ".golden.json.tmp"}));
  const CliRun bad = Cli({"solve", scene, "--write-expect", tmp.path().string()});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_EQ(bad.err, "liftplan: error: solve: --write-expect " + tmp.path().string() + ": '" +
                         tmp.path().string() + "' is a folder\n");
}

// --- Report folders --------------------------------------------------------------------------

// A report folder as an earlier run left it (its marker, a page).
fs::path EarlierReport(const fs::path& dir) {
  fs::create_directories(dir);
  Write(dir / kReportMarker, std::string(kReportMarkerText) + "\nversion 0.1.0\n");
  Write(dir / "index.html", "old report\n");
  return dir;
}

TEST(OutputFolder, AFolderThatIsNotAReportIsRefusedAndKept) {
  TempFolder tmp;
  const fs::path out = tmp.path() / "work";
  fs::create_directories(out / "drawings");
  Write(out / "notes.txt", "a week of work\n");
  Write(out / "index.html", "my own page\n");
  const std::set<std::string> before = Snapshot(tmp.path());
  const std::string scene = kScenes + "e4_simple_crane.yaml";
  const CliRun report = Cli({"report", scene, "--out", out.string()});
  EXPECT_EQ(report.code, kExitBadInput);
  EXPECT_EQ(report.err, "liftplan: error: report: '" + out.string() +
                            "' holds files that are not a liftplan report ('drawings' and "
                            "more); expected a new folder name, an empty folder or an earlier "
                            "report; nothing was written\n");
  const CliRun sweep = Cli({"sweep", scene, "--vary", "crane.slew=0deg:30deg:30deg", "--report",
                            (out / "drawings" / "..").string() + "/"});
  EXPECT_EQ(sweep.code, kExitBadInput);
  EXPECT_EQ(sweep.err, "liftplan: error: sweep report: '" + out.string() +
                           "' holds files that are not a liftplan report ('drawings' and "
                           "more); expected a new folder name, an empty folder or an earlier "
                           "report; nothing was written\n");
  EXPECT_EQ(Snapshot(tmp.path()), before);
  // A marker that is not ours does not count either.
  Write(out / kReportMarker, "something else\n");
  EXPECT_EQ(Cli({"report", scene, "--out", out.string()}).code, kExitBadInput);
  EXPECT_EQ(Read(out / "notes.txt"), "a week of work\n");
}

TEST(OutputFolder, AnEmptyFolderAnEarlierReportAndALinkAreReplaced) {
  TempFolder tmp;
  std::string error;
  fs::create_directories(tmp.path() / "empty");
  EarlierReport(tmp.path() / "earlier");
  EarlierReport(tmp.path() / "reports" / "v1");
  fs::create_symlink("reports/v1", tmp.path() / "latest");
  for (const char* name : {"empty", "earlier", "latest", "new"}) {
    OutputFolder folder;
    ASSERT_TRUE(folder.Create((tmp.path() / name).string(), error)) << name << ": " << error;
    Write(folder.path() / "index.html", std::string("report in ") + name + "\n");
    ASSERT_TRUE(folder.Commit(error)) << name << ": " << error;
  }
  const std::string marker = std::string(kReportMarkerText) + "\nversion 0.1.0\n";
  EXPECT_EQ(Snapshot(tmp.path()),
            (std::set<std::string>{
                "empty/", "empty/.liftplan-report: " + marker,
                "empty/index.html: report in empty\n", "earlier/",
                "earlier/.liftplan-report: " + marker, "earlier/index.html: report in earlier\n",
                "reports/", "reports/v1/", "reports/v1/.liftplan-report: " + marker,
                "reports/v1/index.html: report in latest\n", "latest -> reports/v1", "new/",
                "new/.liftplan-report: " + marker, "new/index.html: report in new\n"}));
}

TEST(OutputFolder, TheFolderHonoursTheUmask) {
  TempFolder tmp;
  const SceneModel model = Compile(kScenes + "e4_simple_crane.yaml");
  for (const mode_t mask : {mode_t{022}, mode_t{077}}) {
    const fs::path out = tmp.path() / ("report_" + std::to_string(mask));
    {
      Umask set(mask);
      std::ostringstream progress, err;
      ASSERT_EQ(WriteReport(model, out.string(), progress, err), kExitOk) << err.str();
    }
    EXPECT_EQ(Mode(out), 0777u & ~mask) << out;
    for (const char* file : {"index.html", "results.json", "results.csv", kReportMarker}) {
      EXPECT_EQ(Mode(out / file), 0666u & ~mask) << file;
    }
  }
}

// A kill at each point of the swap leaves the folder whole (the old report or the new one, never
// absent), and the next run removes what the killed one left.
TEST(OutputFolder, AKillAtAnyPointLeavesTheOldReportOrTheNewOneWhole) {
  const std::string scene = kScenes + "e4_simple_crane.yaml";
  const SceneModel model = Compile(scene);
  for (const std::string point : {"before-swap", "after-swap"}) {
    SCOPED_TRACE(point);
    TempFolder tmp;
    const fs::path out = EarlierReport(tmp.path() / "report");
    const std::set<std::string> old = Snapshot(out);
    EXPECT_EQ(
        RunLiftplan({"report", scene, "--out", out.string()}, {"LIFTPLAN_TEST_CRASH_AT=" + point}),
        kCrashExitCode);
    // The killed run's staging folder is left beside the report.
    std::set<std::string> names = Names(tmp.path());
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names.count("report"), 1u);
    names.erase("report");
    EXPECT_EQ(names.begin()->rfind(".report.liftplan-", 0), 0u) << *names.begin();
    if (point == "before-swap") {
      EXPECT_EQ(Snapshot(out), old);
    } else {
      EXPECT_NE(Read(out / "index.html").find("<h1>Lift report:"), std::string::npos);
      EXPECT_TRUE(fs::exists(out / "results.json"));
      EXPECT_TRUE(fs::exists(out / "results.csv"));
      EXPECT_TRUE(fs::exists(out / "step_01_lift.png"));
      EXPECT_TRUE(fs::exists(out / kReportMarker));
      EXPECT_EQ(Snapshot(tmp.path() / *names.begin()), old);  // the old one, not yet removed
    }
    // The next run replaces the report and removes the leftover.
    EXPECT_EQ(RunLiftplan({"report", scene, "--out", out.string()}), kExitOk);
    EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"report"}));
    // Page, JSON, CSV, marker and three views per step.
    EXPECT_EQ(Names(out).size(), 4 + 3 * model.plan.size());
  }
}

TEST(OutputFolder, AKillBeforeTheFirstReportLeavesNothingBehindForLong) {
  const std::string scene = kScenes + "e4_simple_crane.yaml";
  TempFolder tmp;
  const fs::path out = tmp.path() / "report";
  EXPECT_EQ(
      RunLiftplan({"report", scene, "--out", out.string()}, {"LIFTPLAN_TEST_CRASH_AT=before-swap"}),
      kCrashExitCode);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Names(tmp.path()).size(), 1u);
  // A leftover whose process is alive (this one) is not touched; a dead one's is.
  const fs::path live = tmp.path() / (".report.liftplan-" + std::to_string(getpid()) + "-7");
  EarlierReport(live);
  std::string error;
  OutputFolder folder;
  ASSERT_TRUE(folder.Create(out.string(), error)) << error;
  ASSERT_TRUE(folder.Commit(error)) << error;
  EXPECT_EQ(Names(tmp.path()), (std::set<std::string>{"report", live.filename().string()}));
}

TEST(OutputFolder, AFileInTheWayOrAMissingParentIsRefused) {
  TempFolder tmp;
  Write(tmp.path() / "a_file", "x\n");
  std::string error;
  OutputFolder folder;
  EXPECT_FALSE(folder.Create((tmp.path() / "a_file").string(), error));
  EXPECT_EQ(error, "'" + (tmp.path() / "a_file").string() + "' exists and is not a folder");
  EXPECT_FALSE(folder.Create((tmp.path() / "none" / "report").string(), error));
  EXPECT_EQ(error, "the folder '" + (tmp.path() / "none").string() +
                       "' that should hold 'report' does not exist");
  EXPECT_EQ(Snapshot(tmp.path()), (std::set<std::string>{"a_file: x\n"}));
}

}  // namespace
}  // namespace liftplan
