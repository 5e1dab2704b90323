// The real window (planner/gui/window.h) under a display, driven by action scripts frame by
// frame: its framebuffer is read back and looked at. CTest runs these under Xvfb
// (tests/CMakeLists.txt, gui.window_under_xvfb); without a display they are skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/base/numbers.h"
#include "planner/gui/window.h"
#include "tests/planner/gui/window_test_support.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
const std::string kE4 = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml";

class GuiWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0')
      GTEST_SKIP() << "no display (CTest runs it under Xvfb)";
    KeepGlxLibrariesLoaded();
    std::string error;
    session_ = GuiSession::Open(kE4, {}, error);
    ASSERT_TRUE(session_) << error;
    window_ = GuiWindow::Open(*session_, GuiWindowOptions{}, error);
    ASSERT_TRUE(window_) << error;
    dir_ = fs::temp_directory_path() / ("liftplan_gui_window_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (int i = 0; i < 3; ++i) window_->Frame();
  }
  void TearDown() override {
    window_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Runs script lines (script.h) in the window.
  void Run(const std::string& lines) {
    const std::string path = (dir_ / "script.txt").string();
    std::ofstream(path) << lines;
    std::vector<ScriptAction> actions;
    std::string error;
    ASSERT_TRUE(ReadScript(path, actions, error)) << error;
    bool quit = false;
    ASSERT_TRUE(window_->RunScript(actions, path, quit, error)) << error;
  }

  Image Capture() {
    Image image;
    std::string error;
    EXPECT_TRUE(window_->Capture(image, error)) << error;
    return image;
  }

  // The centroid of the marker colour's pixels inside the view, in window pixels.
  static bool FindMarker(const Image& image, const GuiWindow::ViewInfo& v, Eigen::Vector2d& at) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (int y = static_cast<int>(v.y); y < static_cast<int>(v.y) + v.height; ++y) {
      for (int x = static_cast<int>(v.x); x < static_cast<int>(v.x) + v.width; ++x) {
        const unsigned char* p = image.At(x, y);
        if (p[0] == kMarkerColour.r && p[1] == kMarkerColour.g && p[2] == kMarkerColour.b) {
          sum += Eigen::Vector2d(x + 0.5, y + 0.5);
          ++n;
        }
      }
    }
    if (n == 0) return false;
    at = sum / n;
    return true;
  }

  // Where the view's camera puts the hook that `solve` finds for the slew, in window pixels.
  Eigen::Vector2d SolvedHookPixel(double slew_deg) {
    Diagnostics diag;
    std::optional<SceneModel> m = CompileScene(
        kE4, {Override{"plan.0.set.crane.slew=" + std::to_string(slew_deg) + "deg"}}, diag);
    EXPECT_TRUE(m) << diag.Format();
    StaticPlan plan(*m);
    const StepResult r = plan.Run(0).back();
    const Eigen::Vector3d p_V = r.statics.poses[m->FindBody("crane.main_hook")].p;
    const Pose X_WV = Renderer(*m).WorldFromVessel();
    const GuiWindow::ViewInfo v = window_->view();
    Eigen::Vector2d px;
    EXPECT_TRUE(v.camera.Project(X_WV.Apply(p_V), v.width, v.height, px));
    return px + Eigen::Vector2d(v.x, v.y);
  }

  // Pixels of the highlight's hue (the renderer shades HighlightColour) in a rectangle.
  static int CountReddish(const Image& image, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const unsigned char* p = image.At(x, y);
        if (p[0] > 150 && p[1] < 90 && p[2] < 90) ++n;
      }
    }
    return n;
  }
  static int CountColour(const Image& image, Rgb c, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const unsigned char* p = image.At(x, y);
        if (p[0] == c.r && p[1] == c.g && p[2] == c.b) ++n;
      }
    }
    return n;
  }

  std::unique_ptr<GuiSession> session_;
  std::unique_ptr<GuiWindow> window_;
  fs::path dir_;
};

TEST_F(GuiWindowTest, HookPixelMovesWithTheSlewSliderAndLandsWhereSolvePutsIt) {
  Run("click Mark hooks\nframes 2\n");
  const GuiWindow::ViewInfo v = window_->view();
  ASSERT_GT(v.width, 400);
  Eigen::Vector2d start;
  ASSERT_TRUE(FindMarker(Capture(), v, start));
  EXPECT_LT((start - SolvedHookPixel(0.0)).norm(), 1.5) << start.transpose();
  Eigen::Vector2d last = start;
  for (double deg : {10.0, 20.0, 30.0}) {
    Run("slider crane.slew " + std::to_string(deg) + " deg\nframes 1\n");
    Eigen::Vector2d now;
    const Image image = Capture();
    ASSERT_TRUE(FindMarker(image, window_->view(), now)) << deg;
    EXPECT_GT((now - last).norm(), 5.0) << "the hook's pixel did not move at " << deg << " deg";
    EXPECT_LT((now - SolvedHookPixel(deg)).norm(), 1.5) << deg << ": " << now.transpose();
    last = now;
    if (deg == 30.0) {
      std::string error;
      ASSERT_TRUE(WritePng((dir_ / "slew30.png").string(), image, error)) << error;
    }
  }
}

TEST_F(GuiWindowTest, LoweringTheLoadIntoTheDeckTurnsTheClearanceRowAndTheBodiesRed) {
  const GuiWindow::ViewInfo v = window_->view();
  const Image before = Capture();
  // The checks table sits under the view.
  const int table_y0 = static_cast<int>(v.y) + v.height;
  const int red_rows_before =
      CountColour(before, GuiWindow::kFailingRowColour, static_cast<int>(v.x), table_y0,
                  before.width, before.height);
  const int red_view_before = CountReddish(before, static_cast<int>(v.x), static_cast<int>(v.y),
                                           static_cast<int>(v.x) + v.width, table_y0);
  EXPECT_NE(window_->DumpJson().find("\"kind\": \"clearance\",\n      \"subject\": \"payload\",\n"
                                     "      \"ok\": true"),
            std::string::npos)
      << window_->DumpJson();
  Run("slider crane.hook_below_tip 20.5 m\nframes 1\n");
  const Image after = Capture();
  const std::string dump = window_->DumpJson();
  EXPECT_NE(dump.find("\"kind\": \"clearance\",\n      \"subject\": \"payload\",\n"
                      "      \"ok\": false"),
            std::string::npos)
      << dump;
  const int red_rows_after = CountColour(after, GuiWindow::kFailingRowColour, static_cast<int>(v.x),
                                         table_y0, after.width, after.height);
  const int red_view_after = CountReddish(after, static_cast<int>(v.x), static_cast<int>(v.y),
                                          static_cast<int>(v.x) + v.width, table_y0);
  EXPECT_EQ(red_rows_before, 0);
  EXPECT_GT(red_rows_after, 2000) << red_rows_before << " " << red_rows_after;
  EXPECT_GT(red_view_after, red_view_before + 500) << red_view_before << " " << red_view_after;
  std::string error;
  ASSERT_TRUE(WritePng((dir_ / "clash.png").string(), after, error)) << error;
}

TEST_F(GuiWindowTest, PlanRecordedByClicksSavesToAFileThatSolvesToThePosesShown) {
  const std::string saved = (dir_ / "by_hand.yaml").string();
  Run("slider crane.slew 40 deg\nslider crane.luff 52 deg\nframes 1\nname slewed-by-hand\n"
      "click Add step\nsave " +
      saved + "\n");
  ASSERT_EQ(session_->steps().size(), 2u);
  EXPECT_EQ(session_->steps()[1].name, "slewed-by-hand");
  const int hook = session_->model().FindBody("crane.main_hook");
  const Eigen::Vector3d shown = session_->result().statics.poses[hook].p;
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(saved, {}, diag);
  ASSERT_TRUE(m) << diag.Format();
  StaticPlan plan(*m);
  const StepResult solved = plan.Run(1).back();
  ASSERT_TRUE(solved.statics.converged);
  EXPECT_LT((solved.statics.poses[hook].p - shown).norm(), 1e-3);
  const CliRun run = Cli({"solve", saved, "--json"});
  EXPECT_NE(run.code, kExitBadInput) << run.err;
}

TEST_F(GuiWindowTest, SnapshotOfAStepIsTheReportsImageOfIt) {
  const std::string shot = (dir_ / "shot.png").string();
  Run("click step:lift\nsnapshot " + shot + "\n");
  const fs::path report = dir_ / "report";
  const CliRun r = Cli({"report", kE4, "--out", report.string()});
  ASSERT_NE(r.code, kExitBadInput) << r.err;
  std::ifstream a(shot, std::ios::binary), b(report / "step_01_lift.png", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  ASSERT_GT(sa.size(), 1000u);
  EXPECT_TRUE(sa == sb) << sa.size() << " vs " << sb.size() << " bytes";
}

TEST_F(GuiWindowTest, MouseDragOrbitsAndAPresetFramesTheViewAgain) {
  const GuiWindow::ViewInfo v = window_->view();
  const Eigen::Vector3d eye = v.camera.eye;
  Run("mouse " + std::to_string(v.x + v.width / 2) + " " + std::to_string(v.y + v.height / 2) +
      "\ndrag 120 0\n");
  const Eigen::Vector3d orbited = window_->view().camera.eye;
  EXPECT_GT((orbited - eye).norm(), 1.0);
  // Orbiting keeps the distance to the target.
  EXPECT_NEAR((orbited - v.camera.target).norm(), (eye - v.camera.target).norm(), 1e-6);
  Run("wheel 2\n");
  EXPECT_LT((window_->view().camera.eye - v.camera.target).norm(),
            (eye - v.camera.target).norm() * 0.8);
  Run("preset isometric\nframes 1\n");
  EXPECT_LT((window_->view().camera.eye - eye).norm(), 1e-9);
}

TEST(GuiWindowCli, ScriptRunsTheCommandAndQuits) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') GTEST_SKIP() << "no display";
  KeepGlxLibrariesLoaded();
  const fs::path dir = fs::temp_directory_path() / "liftplan_gui_cli_script";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string script = (dir / "s.txt").string();
  const std::string dump = (dir / "state.json").string();
  std::ofstream(script) << "slider crane.slew 15 deg\ndump " << dump << "\nquit\n";
  const CliRun r = Cli({"gui", kE4, "--script", script});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  std::ifstream in(dump);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"moved\": true"), std::string::npos) << text;
  std::ofstream(script) << "slider crane.nothing 15 deg\nquit\n";
  const CliRun bad = Cli({"gui", kE4, "--script", script});
  EXPECT_EQ(bad.code, kExitBadInput);
  EXPECT_EQ(bad.err,
            script + ":1: error: slider: no controller or tugger 'crane.nothing' in the scene\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace liftplan
