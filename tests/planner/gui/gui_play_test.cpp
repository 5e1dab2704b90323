// Playing the plan in time in the window: the session's time play (planner/gui/session.h) runs
// `simulate`'s stepper (planner/run/simulate_player.h), so the window's state at t is simulate's at
// t. The session tests need no display; the GuiWindowPlay tests run the real window (CTest runs
// them under Xvfb with the other GuiWindow tests) and skip without a display.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/io/format.h"
#include "engine/model/kinematics.h"
#include "engine/statics/hook_load.h"
#include "planner/cli/cli.h"
#include "planner/gui/window.h"
#include "planner/output/simulate_output.h"
#include "planner/run/simulate.h"
#include "planner/run/simulate_player.h"
#include "tests/planner/gui/window_test_support.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
// The E4 crane lifts, then slews 30 deg in 60 s and waits 2 s: a move, a wait and settling.
const std::string kSlew = std::string(LIFTPLAN_TEST_DATA_DIR) + "/simulate/simulate_e4_slew.yaml";

// 10 ms time steps keep the whole plan quick; the window plays with simulate's defaults.
SimulateOptions Fast() {
  SimulateOptions o;
  o.dt_sec = 0.01;
  return o;
}

std::unique_ptr<GuiSession> OpenSlew() {
  std::string error;
  std::unique_ptr<GuiSession> s = GuiSession::Open(kSlew, {}, error);
  EXPECT_TRUE(s) << error;
  return s;
}

// The reference: SimulatePlan with its CSV, a row every time step.
struct Reference {
  std::vector<SimulatedStep> steps;
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> rows;  // by the time column's text
  int code = -1;
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

Reference Simulate(const SceneModel& m, SimulateOptions o) {
  Reference r;
  o.sample_sec = o.dt_sec;
  std::ostringstream csv, err;
  r.code = SimulatePlan(m, o, r.steps, &csv, err);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  r.header = Split(line);
  while (std::getline(lines, line)) {
    std::vector<std::string> cells = Split(line);
    r.rows[cells[0]] = cells;
  }
  return r;
}

size_t Column(const Reference& r, const std::string& name) {
  for (size_t i = 0; i < r.header.size(); ++i) {
    if (r.header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(TimePlot, KeepsTheLastSamplesInTimeOrder) {
  TimePlot plot(3);
  for (int i = 0; i < 5; ++i) plot.Push(0.1 * i, {static_cast<float>(i), 10.0f * i});
  ASSERT_EQ(plot.size(), 3u);
  EXPECT_EQ(plot.time(0), 0.1 * 2);
  EXPECT_EQ(plot.time(2), 0.1 * 4);
  EXPECT_EQ(plot.value(0, 0), 2.0f);
  EXPECT_EQ(plot.value(1, 1), 30.0f);
  EXPECT_EQ(plot.value(2, 1), 40.0f);
  EXPECT_EQ(plot.value(2, 7), 0.0f);  // a series the sample does not have
  plot.Clear();
  EXPECT_EQ(plot.size(), 0u);
}

// The stepper advanced in uneven pieces ends every step where SimulatePlan ends it, bit for bit,
// and the run's text is the same.
TEST(SimulatePlayer, AdvancedInPiecesEndsEveryStepAsSimulatePlan) {
  const SceneModel m = Compile(kSlew);
  const SimulateOptions o = Fast();
  std::vector<SimulatedStep> whole;
  std::ostringstream err;
  const int code = SimulatePlan(m, o, whole, nullptr, err);
  ASSERT_EQ(code, kExitOk) << err.str();
  ASSERT_EQ(whole.size(), m.plan.size());

  std::ostringstream err2;
  SimulatePlayer player(m, o, nullptr, err2);
  EXPECT_EQ(player.time_sec(), 0.0);
  int64_t piece = 1;
  while (!player.finished()) {
    player.Advance(piece);
    piece = piece % 97 + 13;
  }
  EXPECT_EQ(player.code(), code);
  EXPECT_EQ(player.phase(), SimulatePlayer::Phase::kDone);
  const std::vector<SimulatedStep>& steps = player.steps();
  ASSERT_EQ(steps.size(), whole.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].end_sec, whole[i].end_sec) << i;
    EXPECT_EQ(steps[i].move_sec, whole[i].move_sec) << i;
    EXPECT_EQ(steps[i].settle_sec, whole[i].settle_sec) << i;
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      EXPECT_EQ(steps[i].poses[b].p, whole[i].poses[b].p) << i << " " << m.bodies[b].name;
    }
    EXPECT_EQ(steps[i].rope_tension, whole[i].rope_tension) << i;
  }
  EXPECT_EQ(SimulateText(m, o, steps), SimulateText(m, o, whole));
  EXPECT_GT(whole.back().end_sec, 10.0);  // a real run: the lift moves and settles
}

// The window's state after advancing to t is simulate's CSV row at t: positions, rope tensions
// and the check flags, at instants in the move, the wait or settling, and the next step.
TEST(GuiPlay, TheStatePlayedToTIsSimulatesRowAtT) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  const SceneModel& m = session->model();
  const Reference ref = Simulate(m, Fast());
  ASSERT_EQ(ref.code, kExitOk);
  std::string error;
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  EXPECT_TRUE(session->time_play());
  int64_t done = 0;
  const double end = ref.steps.back().end_sec;
  for (const double t : {0.5, 2.5, 0.5 * end, end - 0.01}) {
    const int64_t target = std::llround(t / 0.01);
    ASSERT_EQ(session->AdvanceTime(target - done), target - done);
    done = target;
    const std::string key = FormatFixed(session->player()->time_sec(), 6);
    ASSERT_TRUE(ref.rows.count(key)) << key;
    const std::vector<std::string>& row = ref.rows.at(key);
    EXPECT_EQ(row[1], session->result().name) << key;
    const StaticsResult& s = session->result().statics;
    int compared = 0;
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].role != BodyRole::kHook && m.bodies[b].role != BodyRole::kLoad) continue;
      for (int i = 0; i < 3; ++i) {
        const std::string axis = std::string(1, "xyz"[i]);
        EXPECT_EQ(row[Column(ref, m.bodies[b].name + "." + axis + "[m]")],
                  FormatFixed(s.poses[b].p[i], 6))
            << key << " " << m.bodies[b].name;
        ++compared;
      }
    }
    for (size_t r = 0; r < m.ropes.size(); ++r) {
      EXPECT_EQ(row[Column(ref, m.ropes[r].name + ".tension[N]")],
                FormatFixed(s.ropes[r].line_tension, 3))
          << key << " " << m.ropes[r].name;
      ++compared;
    }
    // The checks the window shows are the instant's, as the CSV flags them.
    ASSERT_FALSE(session->result().checks.empty()) << key;
    for (const CheckResult& c : session->result().checks) {
      EXPECT_EQ(row[Column(ref, c.subject + "." + c.kind + "[ok]")], c.ok ? "1" : "0")
          << key << " " << c.kind << " " << c.subject;
    }
    EXPECT_GT(compared, 6);
  }
  // The last instant: the end of the plan, as SimulatePlan ends it, bit for bit. The greyed-out
  // slew slider stands where the world's slewing gear does: 30 deg.
  session->AdvanceTime(1000000);
  EXPECT_TRUE(session->player()->finished());
  const GuiControl* slew = session->Control(m.FindController("crane.slew"));
  ASSERT_NE(slew, nullptr);
  EXPECT_NEAR(slew->value * 180.0 / 3.14159265358979323846, 30.0, 1e-6);
  EXPECT_EQ(session->player()->time_sec(), end);
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    EXPECT_EQ(session->result().statics.poses[b].p, ref.steps.back().poses[b].p);
  }
}

// While the plan plays in time the (greyed-out) tugger sliders show each line's tension in the
// world at that instant, as simulate's CSV has it: the spreader's aft tugger, whose tension the
// heading controller drives, 29.9 s into the plan, in the turn to port (23.3 kN there, 50 kN in
// the hoist before it, where the play began).
TEST(GuiPlay, TuggerSlidersShowTheWorldsTensionAtTheInstant) {
  std::string error;
  std::unique_ptr<GuiSession> session = GuiSession::Open(
      std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/spreader_yaw_tuggers.yaml", {}, error);
  ASSERT_TRUE(session) << error;
  const SceneModel& m = session->model();
  const Reference ref = Simulate(m, Fast());
  ASSERT_EQ(ref.code, kExitOk);
  const int aft = m.FindRope("tugger_aft");
  ASSERT_GE(aft, 0);
  const auto slider = [&]() {
    for (const GuiTugger& t : session->tuggers()) {
      if (t.rope == aft) return t.value;
    }
    ADD_FAILURE() << "no slider for tugger_aft";
    return -1.0;
  };
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  for (const char* at : {"10.000000", "29.900000"}) {
    const int64_t target = std::llround(std::stod(at) / 0.01);
    session->AdvanceTime(target - session->player()->time_steps());
    const std::string key = FormatFixed(session->player()->time_sec(), 6);
    ASSERT_EQ(key, at);
    ASSERT_TRUE(ref.rows.count(key)) << key;
    const double world = session->result().statics.ropes[static_cast<size_t>(aft)].line_tension;
    EXPECT_EQ(slider(), world) << key;
    EXPECT_EQ(ref.rows.at(key)[Column(ref, "tugger_aft.tension[N]")], FormatFixed(world, 3)) << key;
  }
  EXPECT_NEAR(slider(), 23304.066, 1e-3);
}

// While the plan plays in time each check also carries the worst instant of the running step so
// far; at the step's last time step that is the worst simulate reports for the step, bit for bit.
TEST(GuiPlay, EachCheckCarriesTheWorstOfTheStepSoFar) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  const Reference ref = Simulate(session->model(), Fast());
  ASSERT_GE(ref.steps.size(), 2u);
  std::string error;
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  const SimulatedStep& slew = ref.steps[1];
  // Half way through the slew, then at its last time step.
  std::map<std::string, double> earlier;  // the worst so far half way, by kind and subject
  for (const double t : {0.5 * (slew.start_sec + slew.end_sec), slew.end_sec}) {
    session->AdvanceTime(std::llround(t / 0.01) - session->player()->time_steps());
    ASSERT_EQ(session->result().name, slew.name) << t;
    const std::vector<CheckResult>& shown = session->result().checks;
    ASSERT_FALSE(shown.empty());
    int matched = 0;
    for (const CheckResult& c : shown) {
      EXPECT_TRUE(c.along_move) << c.kind << " " << c.subject;
      EXPECT_GE(c.worst.utilisation, c.utilisation) << c.kind << " " << c.subject;
      EXPECT_LE(c.worst.time, t - slew.start_sec + 1e-9) << c.kind << " " << c.subject;
      if (t != slew.end_sec) {
        earlier[c.kind + " " + c.subject] = c.worst.utilisation;
        continue;
      }
      for (const CheckResult& r : slew.checks) {
        if (r.kind != c.kind || r.subject != c.subject) continue;
        EXPECT_EQ(c.worst.time, r.worst.time) << c.kind << " " << c.subject;
        EXPECT_EQ(c.worst.value, r.worst.value) << c.kind << " " << c.subject;
        EXPECT_EQ(c.worst.utilisation, r.worst.utilisation) << c.kind << " " << c.subject;
        EXPECT_EQ(c.worst.ok, r.worst.ok) << c.kind << " " << c.subject;
        EXPECT_EQ(c.worst.text, r.worst.text) << c.kind << " " << c.subject;
        EXPECT_GE(c.worst.utilisation, earlier[c.kind + " " + c.subject]) << c.kind;
        ++matched;
      }
    }
    if (t == slew.end_sec) {
      EXPECT_EQ(matched, static_cast<int>(shown.size()));
    }
  }
  double largest = 0.0;
  for (const auto& [key, u] : earlier) largest = std::max(largest, u);
  EXPECT_GT(largest, 0.0);
}

// At the instant simulate found a check's worst, the window shows that check with that value,
// bit for bit: the same StepChecker on the same state.
TEST(GuiPlay, TheWorstInstantOfACheckShowsItsWorstValue) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  const Reference ref = Simulate(session->model(), Fast());
  ASSERT_GE(ref.steps.size(), 2u);
  const SimulatedStep& step = ref.steps[1];
  const CheckResult* clearance = nullptr;
  for (const CheckResult& c : step.checks) {
    if (c.kind == "clearance" && c.worst.time > 0.0) clearance = &c;
  }
  ASSERT_NE(clearance, nullptr);
  std::string error;
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  session->AdvanceTime(std::llround((step.start_sec + clearance->worst.time) / 0.01));
  bool found = false;
  for (const CheckResult& c : session->result().checks) {
    if (c.kind != clearance->kind || c.subject != clearance->subject) continue;
    found = true;
    EXPECT_EQ(c.value, clearance->worst.value);
    EXPECT_EQ(c.other, clearance->worst.other);
  }
  EXPECT_TRUE(found);
}

// The plot gets a sample every 0.1 s of simulated time: each hook's load (t), then each rope's
// tension (kN), the values of the state at that instant.
TEST(GuiPlay, ThePlotSamplesHookLoadsAndTensions) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  const SceneModel& m = session->model();
  std::string error;
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  session->AdvanceTime(37);
  session->AdvanceTime(213);  // 2.5 s in two pieces
  const TimePlot& plot = session->time_plot();
  ASSERT_EQ(plot.size(), 25u);
  EXPECT_NEAR(plot.time(0), 0.1, 1e-12);
  EXPECT_NEAR(plot.time(24), 2.5, 1e-12);
  // The hook's load is the checks' (engine/statics/hook_load.h): the rope's pull along the
  // vertical less the 5 t hook, at that instant of the swinging lift.
  const StaticsResult& s = session->result().statics;
  const int hook = m.FindBody("crane.main_hook");
  ASSERT_GE(hook, 0);
  const SceneState state = StateOf(s);
  const double load_kg = HookLoadOf(m, state, ActiveRopePaths(m, Kinematics(m), state), hook,
                                    -GravityInVessel(m).normalized())
                             .load_kg;
  EXPECT_GT(load_kg, 150e3);
  EXPECT_FLOAT_EQ(plot.value(24, 0), static_cast<float>(load_kg / 1000.0));
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    EXPECT_FLOAT_EQ(plot.value(24, 1 + r), static_cast<float>(s.ropes[r].line_tension / 1000.0));
  }
  // A hanging load: the hook carries it and its own weight, several tonnes.
  EXPECT_GT(plot.value(24, 0), 1.0f);
}

TEST(GuiPlay, SlidersAreRefusedWhilePlayingAndAStepEndsThePlay) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  std::string error;
  ASSERT_TRUE(session->StartTimePlay(error, Fast())) << error;
  session->AdvanceTime(100);
  const int slew = session->model().FindController("crane.slew");
  ASSERT_GE(slew, 0);
  EXPECT_FALSE(session->SetReference(slew, 0.3, error));
  EXPECT_NE(error.find("plays in time"), std::string::npos) << error;
  EXPECT_FALSE(session->Update());
  EXPECT_TRUE(session->ShowStep(1));
  EXPECT_FALSE(session->time_play());
  EXPECT_EQ(session->result().name, session->model().plan[1].name);
  EXPECT_TRUE(session->SetReference(slew, 0.3, error)) << error;
}

TEST(GuiPlay, BadOptionsAreRefusedWithSimulatesMessage) {
  std::unique_ptr<GuiSession> session = OpenSlew();
  ASSERT_TRUE(session);
  SimulateOptions o;
  o.dt_sec = -1.0;
  std::string error;
  EXPECT_FALSE(session->StartTimePlay(error, o));
  EXPECT_EQ(error, "liftplan: error: simulate: --dt: expected > 0, got -1");
  EXPECT_FALSE(session->time_play());
}

TEST(GuiPlayScript, TimeActionsAreReadAndAMissingTimeIsRefused) {
  TempFolder dir("liftplan_gui_play_script");
  const std::string path = (dir.path() / "play.txt").string();
  std::ofstream(path) << "play time\nspeed 20\nadvance 2.5 s\npause\nrestart\n";
  std::vector<ScriptAction> actions;
  std::string error;
  ASSERT_TRUE(ReadScript(path, actions, error)) << error;
  ASSERT_EQ(actions.size(), 5u);
  EXPECT_EQ(actions[0].args, std::vector<std::string>{"time"});
  EXPECT_EQ(actions[2].verb, "advance");
  EXPECT_EQ(actions[2].args, std::vector<std::string>{"2.5 s"});
  EXPECT_EQ(actions[4].line, 5);
  std::ofstream(path) << "pause\n  advance\n";
  actions.clear();
  EXPECT_FALSE(ReadScript(path, actions, error));
  EXPECT_EQ(error, path + ":2:10: error: expected text after 'advance'");
}

// The real window.

class GuiWindowPlay : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0')
      GTEST_SKIP() << "no display (CTest runs it under Xvfb)";
    KeepGlxLibrariesLoaded();
    std::string error;
    session_ = GuiSession::Open(kSlew, {}, error);
    ASSERT_TRUE(session_) << error;
    window_ = GuiWindow::Open(*session_, GuiWindowOptions{}, error);
    ASSERT_TRUE(window_) << error;
    for (int i = 0; i < 3; ++i) window_->Frame();
  }

  void Run(const std::string& lines) {
    const std::string path = (dir_.path() / "script.txt").string();
    std::ofstream(path) << lines;
    std::vector<ScriptAction> actions;
    std::string error;
    ASSERT_TRUE(ReadScript(path, actions, error)) << error;
    bool quit = false;
    ASSERT_TRUE(window_->RunScript(actions, path, quit, error)) << error;
  }

  TempFolder dir_{"liftplan_gui_play"};
  std::unique_ptr<GuiSession> session_;
  std::unique_ptr<GuiWindow> window_;
};

// `advance 2.5 s` plays the plan to 2.5 s with simulate's defaults; the dump shows the state
// SimulatePlan's CSV has at 2.5 s.
TEST_F(GuiWindowPlay, AdvanceShowsSimulatesStateAtT) {
  const std::string dump = (dir_.path() / "state.json").string();
  Run("advance 2.5 s\ndump " + dump + "\n");
  EXPECT_TRUE(session_->time_play());
  ASSERT_EQ(session_->player()->time_steps(), 2500);
  const std::string text = ReadFile(dump);
  EXPECT_NE(text.find("\"time_play\""), std::string::npos) << text;
  const size_t key = text.find("\"time_steps\"");
  ASSERT_NE(key, std::string::npos) << text;
  EXPECT_EQ(std::strtol(text.c_str() + text.find(':', key) + 1, nullptr, 10), 2500) << text;
  // The reference: simulate at its default time step, its CSV row at 2.5 s.
  const SceneModel& m = session_->model();
  SimulateOptions o;
  o.sample_sec = 0.5;
  std::ostringstream csv, err;
  SimulatePlayer player(m, o, &csv, err);
  ASSERT_EQ(player.Advance(2500), 2500) << err.str();
  const std::string rows = csv.str();
  const size_t at = rows.find("\n2.500000,");
  ASSERT_NE(at, std::string::npos);
  const std::string row = rows.substr(at + 1, rows.find('\n', at + 1) - at - 1);
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].role != BodyRole::kHook) continue;
    const Eigen::Vector3d p = session_->result().statics.poses[b].p;
    const std::string xyz =
        FormatFixed(p.x(), 6) + "," + FormatFixed(p.y(), 6) + "," + FormatFixed(p.z(), 6);
    EXPECT_NE(row.find(xyz), std::string::npos) << row << " vs " << xyz;
  }
}

// While the plan plays, the view is drawn at the live size; paused, it is drawn whole again.
TEST_F(GuiWindowPlay, PlayingDrawsTheViewSmallerAndPausedWhole) {
  Run("frames 1\n");
  const int full = window_->view_image_width();
  ASSERT_GT(full, 100);
  EXPECT_FALSE(window_->view_live());
  Run("play time\nframes 3\n");
  EXPECT_TRUE(window_->view_live());
  EXPECT_NEAR(window_->view_image_width(), full / 2, 1);
  EXPECT_GT(session_->player()->time_steps(), 0);
  EXPECT_EQ(window_->view().width, full);  // shown at the view's size
  Run("pause\nframes 1\n");
  EXPECT_FALSE(window_->view_live());
  EXPECT_EQ(window_->view_image_width(), full);
  const int64_t paused = session_->player()->time_steps();
  Run("frames 3\n");
  EXPECT_EQ(session_->player()->time_steps(), paused);
}

}  // namespace
}  // namespace liftplan
