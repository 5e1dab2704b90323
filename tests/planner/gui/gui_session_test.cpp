// The interactive window's state without a window (planner/gui/session.h): references moved
// by hand give the equilibrium `solve` gives for them, checks follow, and a plan edited in the
// window saves to a file whose `solve` gives the poses the window showed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/base/numbers.h"
#include "planner/gui/gui.h"
#include "planner/gui/script.h"
#include "planner/gui/session.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
const std::string kE4 = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml";

std::unique_ptr<GuiSession> Open(const std::string& scene, const std::vector<Override>& o = {}) {
  std::string error;
  std::unique_ptr<GuiSession> s = GuiSession::Open(scene, o, error);
  EXPECT_TRUE(s) << error;
  return s;
}

// The end of the plan's last step as `solve` finds it, for the scene with overrides.
StepResult SolveScene(const std::string& scene, const std::vector<Override>& overrides) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(scene, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  if (!m) return {};
  StaticPlan plan(*m);
  std::vector<StepResult> steps = plan.Run(static_cast<int>(m->plan.size()) - 1);
  return steps.back();
}

const CheckResult* FindCheck(const StepResult& r, const std::string& kind,
                             const std::string& subject) {
  for (const CheckResult& c : r.checks) {
    if (c.kind == kind && c.subject == subject) return &c;
  }
  return nullptr;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("liftplan_gui_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(GuiSession, OpensAtTheFirstStepAsSolveFindsIt) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const StepResult solved = SolveScene(kE4, {});
  ASSERT_TRUE(s->result().statics.converged);
  const int hook = s->model().FindBody("crane.main_hook");
  ASSERT_GE(hook, 0);
  // The same code path from the same start: the same bits.
  EXPECT_EQ(s->result().statics.poses[hook].p, solved.statics.poses[hook].p);
  EXPECT_FALSE(s->moved());
  const GuiControl* slew = s->Control(s->model().FindController("crane.slew"));
  ASSERT_NE(slew, nullptr);
  EXPECT_TRUE(slew->in_force);
  EXPECT_TRUE(slew->angle);
  EXPECT_DOUBLE_EQ(slew->value, 0.0);
  // No range on the slewing gear: a full turn either way.
  EXPECT_DOUBLE_EQ(slew->min, -kPi);
  EXPECT_DOUBLE_EQ(slew->max, kPi);
  // The luff drive's range is [-82 deg, 0 deg]: a luff angle's slider runs 0 to 90 deg.
  const GuiControl* luff = s->Control(s->model().FindController("crane.luff"));
  ASSERT_NE(luff, nullptr);
  EXPECT_DOUBLE_EQ(luff->max, 0.5 * kPi);
}

TEST(GuiSession, SlewMovedByHandGivesTheEquilibriumSolveGivesForThatSlew) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const int slew = s->model().FindController("crane.slew");
  const int hook = s->model().FindBody("crane.main_hook");
  std::string error;
  // Dragged in steps, each re-solved warm from the one before.
  for (double deg : {5.0, 10.0, 20.0, 30.0}) {
    ASSERT_TRUE(s->SetReference(slew, deg * kPi / 180.0, error)) << error;
    ASSERT_TRUE(s->Update());
    ASSERT_TRUE(s->diagnosis().empty()) << s->diagnosis();
  }
  EXPECT_FALSE(s->Update());  // nothing moved since: nothing solved
  EXPECT_TRUE(s->moved());
  const StepResult solved = SolveScene(kE4, {Override{"plan.0.set.crane.slew=30deg"}});
  ASSERT_TRUE(solved.statics.converged);
  const Eigen::Vector3d a = s->result().statics.poses[hook].p;
  const Eigen::Vector3d b = solved.statics.poses[hook].p;
  EXPECT_LT((a - b).norm(), 1e-6) << a.transpose() << " vs " << b.transpose();
  // The slewing gear turned the house by the slider's 30 deg about the column (vessel z).
  const Eigen::Matrix3d& house = s->result().statics.poses[s->model().FindBody("crane.house")].R;
  EXPECT_NEAR(std::atan2(house(1, 0), house(0, 0)) * 180.0 / kPi, 30.0, 1e-9);
  EXPECT_NEAR(house(2, 2), 1.0, 1e-12);
}

TEST(GuiSession, LoweringTheLoadTowardsTheDeckFailsTheClearanceCheck) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const CheckResult* found = FindCheck(s->result(), "clearance", "payload");
  ASSERT_NE(found, nullptr);
  const CheckResult before = *found;  // Update() replaces the result's checks
  EXPECT_TRUE(before.ok) << before.text;
  // The payload's bottom hangs 1.2 m above the deck; the margin is 1 m. 0.5 m lower clashes.
  std::string error;
  ASSERT_TRUE(s->SetReference(s->model().FindController("crane.hook_below_tip"), 20.5, error));
  ASSERT_TRUE(s->Update());
  const CheckResult* after = FindCheck(s->result(), "clearance", "payload");
  ASSERT_NE(after, nullptr);
  EXPECT_FALSE(after->ok) << after->text;
  EXPECT_NEAR(after->value, before.value - 0.5, 0.05);
}

TEST(GuiSession, ReferenceOutsideTheSliderIsClampedAndBlockedControllerRefused) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  std::string error;
  const int luff = s->model().FindController("crane.luff");
  ASSERT_TRUE(s->SetReference(luff, 2.0, error));  // 115 deg
  EXPECT_DOUBLE_EQ(s->Control(luff)->value, 0.5 * kPi);
  EXPECT_FALSE(s->SetReference(luff, std::nan(""), error));
  EXPECT_EQ(error, "expected a finite reference");
}

TEST(GuiSession, AddedStepSavesToAFileWhoseSolveGivesThePosesShown) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const fs::path dir = TempDir("save");
  std::string error;
  ASSERT_TRUE(s->SetReference(s->model().FindController("crane.slew"), 25 * kPi / 180, error));
  ASSERT_TRUE(s->SetReference(s->model().FindController("crane.luff"), 50 * kPi / 180, error));
  ASSERT_TRUE(s->Update());
  ASSERT_TRUE(s->diagnosis().empty()) << s->diagnosis();
  const std::vector<Pose> shown = s->result().statics.poses;
  ASSERT_TRUE(s->AddStep("slew-and-luff", error)) << error;
  ASSERT_EQ(s->steps().size(), 2u);
  EXPECT_EQ(s->steps()[1].name, "slew-and-luff");
  EXPECT_EQ(s->shown_step(), 1);
  // The new step, solved from the start of the edited plan, stands where the window stood.
  for (size_t b = 0; b < shown.size(); ++b)
    EXPECT_LT((s->result().statics.poses[b].p - shown[b].p).norm(), 1e-3) << b;

  const std::string saved = (dir / "e4_by_hand.yaml").string();
  ASSERT_TRUE(s->Save(saved, error)) << error;
  std::ifstream in(saved);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind(GuiSession::kPlanFileMarker, 0), 0u) << text;
  EXPECT_NE(text.find("include: " + fs::path(kE4).lexically_relative(dir).generic_string()),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("crane.slew: 25 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("crane.luff: 50 deg"), std::string::npos) << text;

  // `solve` of the saved file: the step's hook and load where the window showed them.
  const StepResult solved = SolveScene(saved, {});
  ASSERT_TRUE(solved.statics.converged);
  EXPECT_EQ(solved.name, "slew-and-luff");
  for (size_t b = 0; b < shown.size(); ++b)
    EXPECT_LT((solved.statics.poses[b].p - shown[b].p).norm(), 1e-3) << b;
  const CliRun run = Cli({"solve", saved});
  EXPECT_NE(run.code, kExitBadInput) << run.err;
  EXPECT_NE(run.out.find("step 2"), std::string::npos) << run.out;
}

TEST(GuiSession, StepsAreRenamedMovedAndDeletedAndThePlanRecompiled) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const int generation = s->model_generation();
  const int slew = s->model().FindController("crane.slew");
  const int gear = s->model().FindActuator("crane.slew_gear");
  std::string error;
  ASSERT_TRUE(s->SetReference(slew, 0.2, error));
  ASSERT_TRUE(s->Update());
  ASSERT_TRUE(s->AddStep("a", error)) << error;
  ASSERT_TRUE(s->SetReference(slew, 0.4, error));
  ASSERT_TRUE(s->Update());
  ASSERT_TRUE(s->AddStep("b", error)) << error;
  ASSERT_EQ(s->model().plan.size(), 3u);
  EXPECT_GT(s->model_generation(), generation);
  EXPECT_FALSE(s->AddStep("a", error));
  EXPECT_EQ(error, "the plan has a step 'a' already");
  EXPECT_FALSE(s->RenameStep(0, "b", error));
  EXPECT_EQ(error, "the plan has a step 'b' already");
  ASSERT_TRUE(s->RenameStep(0, "rigging", error)) << error;
  EXPECT_EQ(s->model().plan[0].name, "rigging");
  // b before a: the plan ends at a's slew.
  ASSERT_TRUE(s->MoveStep(2, 1, error)) << error;
  EXPECT_EQ(s->model().plan[1].name, "b");
  EXPECT_EQ(s->shown_step(), 1);
  ASSERT_EQ(s->plan_results().size(), 3u);
  EXPECT_DOUBLE_EQ(s->plan_results()[2].statics.actuator_value[gear], 0.2);
  ASSERT_TRUE(s->DeleteStep(2, error)) << error;
  EXPECT_EQ(s->model().plan.size(), 2u);
  EXPECT_DOUBLE_EQ(s->plan_results()[1].statics.actuator_value[gear], 0.4);
  ASSERT_TRUE(s->DeleteStep(1, error)) << error;
  EXPECT_FALSE(s->DeleteStep(0, error));
  EXPECT_EQ(error, "a plan needs at least one step");
  // The scene file is never the save target.
  EXPECT_FALSE(s->Save(kE4, error));
  EXPECT_EQ(error, "save: " + kE4 + " is the scene file; the window never rewrites it");
}

TEST(GuiSession, SaveRefusesAFileTheWindowDidNotWrite) {
  auto s = Open(kE4);
  ASSERT_TRUE(s);
  const fs::path dir = TempDir("foreign");
  const std::string other = (dir / "notes.yaml").string();
  std::ofstream(other) << "mine: 1\n";
  std::string error;
  EXPECT_FALSE(s->Save(other, error));
  EXPECT_EQ(error, "save: " + other +
                       " exists and was not written by this window; choose a new "
                       "name");
  std::ifstream in(other);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "mine: 1");
}

TEST(GuiSession, OverridesOutsideThePlanAreRepeatedInTheSavedFile) {
  auto s = Open(kE4, {Override{"vessel.heel=3deg"}, Override{"plan.0.set.crane.slew=10deg"}});
  ASSERT_TRUE(s);
  const fs::path dir = TempDir("overrides");
  const std::string saved = (dir / "heeled.yaml").string();
  std::string error;
  ASSERT_TRUE(s->Save(saved, error)) << error;
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(saved, {}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_NEAR(m->vessel.heel, 3 * kPi / 180, 1e-12);
  EXPECT_NEAR(m->plan[0].set.back().value, 10 * kPi / 180, 1e-12);
  const StepResult a = SolveScene(saved, {});
  const int hook = m->FindBody("crane.main_hook");
  EXPECT_LT((a.statics.poses[hook].p - s->result().statics.poses[hook].p).norm(), 1e-9);

  auto listed = Open(kE4, {Override{"cranes.crane.base.0=0m"}});
  ASSERT_TRUE(listed);
  EXPECT_FALSE(listed->Save((dir / "listed.yaml").string(), error));
  EXPECT_EQ(error,
            "--set cranes.crane.base.0=0m: a list item cannot be repeated in a file that "
            "includes the scene; write the value into a copy of the scene instead");
}

// Playing a move: slewing the tandem module from 120 to 220 deg ends clear of the aft jib but
// swings through it on the way. The window shows every solved instant of the path the checks
// solved: at the worst instant the module's clearance fails and is the path's own value; the
// instants run in time order from the step before's end to this step's end.
TEST(GuiSession, PlayingTheMoveShowsTheClashTheStepEndHides) {
  const std::string scene = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/tandem_heavy_lift.yaml";
  const std::vector<Override> slew = {Override{"plan.3.set.aft.slew=220deg"},
                                      Override{"plan.3.set.fwd.slew=220deg"}};
  auto s = Open(scene, slew);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->move().empty());  // the set-up step has no move
  EXPECT_FALSE(s->ShowInstant(0));
  ASSERT_TRUE(s->ShowStep(3));
  const StepResult end = s->result();
  const CheckResult* along = FindCheck(end, "clearance", "module");
  ASSERT_NE(along, nullptr);
  ASSERT_FALSE(along->ok);  // failed along the move
  const std::vector<MoveSample>& move = s->move();
  ASSERT_GT(move.size(), 60u);
  EXPECT_EQ(move.front().time, 0.0);
  EXPECT_DOUBLE_EQ(move.back().time, end.duration);
  for (size_t i = 1; i < move.size(); ++i) EXPECT_GT(move[i].time, move[i - 1].time);
  // The instant of the worst clearance, found by time.
  const int worst = s->InstantAt(along->worst.time);
  ASSERT_GE(worst, 0);
  EXPECT_EQ(move[static_cast<size_t>(worst)].time, along->worst.time);
  ASSERT_TRUE(s->ShowInstant(worst));
  EXPECT_EQ(s->shown_instant(), worst);
  const CheckResult* at = FindCheck(s->result(), "clearance", "module");
  ASSERT_NE(at, nullptr);
  EXPECT_FALSE(at->ok);
  EXPECT_EQ(at->value, along->worst.value);
  EXPECT_EQ(at->other, "aft.jib");
  EXPECT_FALSE(at->along_move);  // the instant's own check
  // Its poses are the path's, and the module is elsewhere than at the step's end.
  const int module = s->model().FindBody("module");
  EXPECT_EQ(s->result().statics.poses[static_cast<size_t>(module)].p,
            move[static_cast<size_t>(worst)].statics.poses[static_cast<size_t>(module)].p);
  EXPECT_GT((s->result().statics.poses[static_cast<size_t>(module)].p -
             end.statics.poses[static_cast<size_t>(module)].p)
                .norm(),
            5.0);
  // The last instant is the step's end itself; -1 shows it with its checks along the move.
  ASSERT_TRUE(s->ShowInstant(static_cast<int>(move.size()) - 1));
  EXPECT_EQ(s->result().statics.poses[static_cast<size_t>(module)].p,
            end.statics.poses[static_cast<size_t>(module)].p);
  EXPECT_TRUE(FindCheck(s->result(), "clearance", "module")->ok);  // clear at the end
  ASSERT_TRUE(s->ShowInstant(-1));
  EXPECT_FALSE(FindCheck(s->result(), "clearance", "module")->ok);
  EXPECT_FALSE(s->ShowInstant(static_cast<int>(move.size())));
  // A reference moved by hand is no plan step: nothing to play.
  std::string error;
  ASSERT_TRUE(s->SetReference(s->model().FindController("aft.slew"), 200.0 * kPi / 180.0, error))
      << error;
  s->Update();
  EXPECT_TRUE(s->move().empty());
  EXPECT_EQ(s->shown_instant(), -1);
}

// Tugger sliders: a tugger line's tension moved in the window is solved as `solve` solves the
// same tension set in the plan, and an added step writes it under `tuggers:`. A tugger whose
// winch a spreader_yaw controller in force drives has its tension solved: no slider.
TEST(GuiSession, TuggerTensionsMoveTheLoadAsSolveDoes) {
  const std::string scene = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml";
  auto s = Open(scene);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->ShowStep(1));  // lift-off: tuggers at 80 kN
  const int ps = s->model().FindRope("tugger_ps");
  const GuiTugger* t = nullptr;
  for (const GuiTugger& g : s->tuggers()) {
    if (g.rope == ps) t = &g;
  }
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->value, 80e3);
  EXPECT_EQ(t->max, 600e3 / 3.0);  // MBL 600 kN over the tugger safety factor 3
  EXPECT_TRUE(t->driven_by.empty());
  const int topside = s->model().FindBody("topside");
  const Eigen::Vector3d before = s->result().statics.poses[static_cast<size_t>(topside)].p;
  std::string error;
  ASSERT_TRUE(s->SetTuggerTension(ps, 150e3, error)) << error;
  ASSERT_TRUE(s->Update());
  ASSERT_TRUE(s->result().statics.converged) << s->diagnosis();
  EXPECT_EQ(s->result().statics.ropes[static_cast<size_t>(ps)].line_tension, 150e3);
  const Eigen::Vector3d after = s->result().statics.poses[static_cast<size_t>(topside)].p;
  EXPECT_GT((after - before).norm(), 1e-3);
  // As solve finds it with the tension in the plan (warm against cold: to the solver's
  // tolerance).
  Diagnostics diag;
  const std::optional<SceneModel> m =
      CompileScene(scene, {Override{"plan.1.tuggers.tugger_ps=150kN"}}, diag);
  ASSERT_TRUE(m) << diag.Format();
  StaticPlan plan(*m);
  const StepResult solved = plan.Run(1).back();
  ASSERT_TRUE(solved.statics.converged);
  EXPECT_LT((solved.statics.poses[static_cast<size_t>(topside)].p - after).norm(), 1e-6);
  EXPECT_FALSE(s->SetTuggerTension(ps, NAN, error));
  // The added step writes the tension it was moved to.
  ASSERT_TRUE(s->AddStep("pull-harder", error)) << error;
  std::string text;
  ASSERT_TRUE(s->PlanFileText(TempDir("tuggers").string() + "/plan.yaml", text, error)) << error;
  EXPECT_NE(text.find("tugger_ps: 150000 N"), std::string::npos) << text;
  EXPECT_EQ(s->result().name, "pull-harder");
  EXPECT_EQ(s->result().statics.ropes[static_cast<size_t>(ps)].line_tension, 150e3);

  auto y = Open(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/spreader_yaw_tuggers.yaml");
  ASSERT_TRUE(y);
  ASSERT_TRUE(y->ShowStep(2));  // turn-to-port-20deg: the yaw controller drives tugger_aft
  const int aft = y->model().FindRope("tugger_aft");
  bool found = false;
  for (const GuiTugger& g : y->tuggers()) {
    if (g.rope != aft) continue;
    found = true;
    EXPECT_EQ(g.driven_by, "crane.module_yaw");
  }
  EXPECT_TRUE(found);
  EXPECT_FALSE(y->SetTuggerTension(aft, 30e3, error));
  EXPECT_EQ(error, "tugger_aft: its tension is solved by crane.module_yaw, which is in force");
}

TEST(GuiScript, BadActionsAreRefusedWithTheirLineAndColumn) {
  const fs::path dir = TempDir("script");
  const std::string path = (dir / "bad.txt").string();
  std::ofstream(path) << "# a comment\nframes 2\n  slidr crane.slew 3 deg\n";
  std::vector<ScriptAction> actions;
  std::string error;
  EXPECT_FALSE(ReadScript(path, actions, error));
  EXPECT_EQ(error, path +
                       ":3:3: error: expected an action (frames, slider, click, mouse, down, up, "
                       "drag, wheel, name, preset, capture, snapshot, save, dump, quit, play, "
                       "pause, advance, speed, restart), found 'slidr'");
  std::ofstream(path) << "mouse 10\n";
  actions.clear();
  EXPECT_FALSE(ReadScript(path, actions, error));
  EXPECT_EQ(error, path + ":1:6: error: expected 2 arguments after 'mouse', found 1");
  std::ofstream(path) << "slider crane.slew 30 deg\nclick Add step\n";
  actions.clear();
  ASSERT_TRUE(ReadScript(path, actions, error)) << error;
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[0].args, (std::vector<std::string>{"crane.slew", "30 deg"}));
  EXPECT_EQ(actions[1].args, (std::vector<std::string>{"Add step"}));
}

TEST(GuiCli, WithoutADisplayItExitsTwoAndSaysHowToRunIt) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display != nullptr ? display : "";
  unsetenv("DISPLAY");
  const CliRun r = Cli({"gui", kE4});
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("liftplan: error: gui: there is no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run -a liftplan gui SCENE"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(GuiCli, OptionsItDoesNotHonourAreRefused) {
  const CliRun json = Cli({"gui", kE4, "--json"});
  EXPECT_EQ(json.code, kExitBadInput);
  EXPECT_NE(json.err.find("gui: unknown option '--json'"), std::string::npos) << json.err;
  const CliRun script = Cli({"gui", kE4, "--script", "/nonexistent/script.txt"});
  EXPECT_EQ(script.code, kExitBadInput);
  EXPECT_NE(script.err.find("/nonexistent/script.txt: error: cannot read the script"),
            std::string::npos)
      << script.err;
  const CliRun help = Cli({"gui", "--help"});
  EXPECT_EQ(help.code, kExitOk);
  EXPECT_NE(help.out.find("usage: liftplan gui SCENE"), std::string::npos);
}

}  // namespace
}  // namespace liftplan
