// The interactive window of `liftplan gui`: GLFW and Dear ImGui 1.86 (Debian's libglfw3-dev and
// libimgui-dev) over a GuiSession (session.h).
//
// The 3D view is the report's renderer (render/renderer.h): each frame whose state or camera
// changed is drawn by OSMesa into an image, uploaded as a texture into the window's GL context
// and shown with ImGui::Image. The window so shows the very image the report draws, from one
// copy of the drawing code, and the snapshot button writes it as the report does. The two GL
// contexts take turns: Renderer::Render makes the OSMesa context current, and the window's own
// is made current again before the texture upload and ImGui's draw. The few GL functions the
// window calls itself (texture upload, framebuffer read-back) are fetched through
// glfwGetProcAddress; no GL library is linked.
#pragma once

#include <GLFW/glfw3.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "planner/gui/gui.h"
#include "planner/gui/script.h"
#include "planner/gui/session.h"
#include "render/camera.h"
#include "render/png.h"
#include "render/renderer.h"

struct ImVec2;

namespace liftplan {

class GuiWindow {
 public:
  // Null and why when no window can be opened (no display: `error` says how to run it).
  static std::unique_ptr<GuiWindow> Open(GuiSession& session, const GuiWindowOptions& options,
                                         std::string& error);
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  // One frame: events, the re-solve of moved references, checks, the view, the panels, swap.
  // False once the window is to close.
  bool Frame();
  // Sets a slider as a drag does (SI value). False and why for an unknown or blocked controller.
  bool DragSlider(const std::string& controller, double value, std::string& error);
  // Runs the script (script.h) frame by frame; returns false and why on a failed action.
  bool RunScript(const std::vector<ScriptAction>& actions, const std::string& path, bool& quit,
                 std::string& error);

  // The window's framebuffer as it was last drawn.
  bool Capture(Image& image, std::string& error);
  // The current view as the report draws a step: 1280 x 720, its title, the camera shown.
  bool Snapshot(const std::string& path, std::string& error);
  std::string DumpJson() const;
  // True while a play runs: the window wants frames without waiting for events.
  bool busy() const { return playing_ || time_playing_; }
  // The background of a failing check's row in the table.
  static constexpr Rgb kFailingRowColour = {140, 24, 24};
  // Where the 3D view was drawn in the window in the last frame, its size and its camera.
  struct ViewInfo {
    float x = 0, y = 0;  // px, top-left corner in the window
    int width = 0, height = 0;
    Camera camera;
  };
  ViewInfo view() const { return {view_x_, view_y_, shown_w_, shown_h_, camera_}; }
  // Whether the last view was drawn at the live size (GuiWindowOptions::live_view_scale), the
  // image's size.
  bool view_live() const { return view_live_; }
  int view_image_width() const { return view_.width; }

 private:
  struct Gl;  // the GL functions the window calls
  enum class Preset { kIsometric, kSide, kPlan, kFollow };

  explicit GuiWindow(GuiSession& session);
  bool Init(const GuiWindowOptions& options, std::string& error);
  void EnsureRenderer();
  RenderState ViewState() const;
  std::string Title() const;
  void SetPreset(Preset preset);
  void RenderView(int width, int height, bool live);
  void UploadView();
  void DrawViewImage(const ImVec2& size);  // the view's texture, opaque
  void ReadBack(int width, int height, Image& image);
  void HandleViewInput(const ImVec2& origin, const ImVec2& size);
  void DrawLabels(const ImVec2& origin);
  std::vector<double> HookLoads() const;  // kg, per hook in body order
  // The panels (panels.cpp).
  void ControlsPanel();
  void PlanPanel();
  void ChecksPanel();
  void ResultsPanel();
  void ViewPanel();
  void MoveControls();
  void TuggerSliders();
  void AdvancePlay(double dt);
  // Time play (time_play.cpp): its controls under the plan, the engine advanced by the frame's
  // time at the speed factor, its plots.
  void TimeControls();
  void AdvanceTimePlay(double dt);
  void TimePlotLine(int series);
  bool StartTimePlay();
  void StatusLine(const std::string& text, bool error);
  // Records where a clickable item was drawn, for `click LABEL` of a script.
  void Remember(const std::string& label);

  GuiSession& session_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<Gl> gl_;
  bool imgui_ready_ = false;
  std::unique_ptr<Renderer> renderer_;
  int renderer_generation_ = -1;
  Camera camera_;
  Preset preset_ = Preset::kIsometric;
  bool camera_moved_ = false;  // orbited, panned or zoomed since the preset
  bool mark_hooks_ = false;    // magenta markers on the hooks (render/renderer.h markers)
  bool labels_ = true;
  Image view_;  // the view as last drawn: at the view's size, or smaller when live
  int shown_w_ = 0, shown_h_ = 0;  // px, the view's size in the window (0: frame it anew)
  bool view_live_ = false;         // view_ was drawn at the live size
  bool live_ = false;              // this frame's view follows an interaction
  bool camera_changed_ = false;    // the camera moved in the last frame
  double live_view_scale_ = 0.5;
  unsigned int texture_ = 0;
  int texture_w_ = 0, texture_h_ = 0;  // px, the texture's size as last allocated
  bool view_dirty_ = true;
  float view_x_ = 0, view_y_ = 0;  // where the view image was drawn in the window, px
  std::string render_error_;
  std::string status_;
  bool status_error_ = false;
  std::string new_step_name_;
  std::string save_path_;
  std::string snapshot_path_;
  int selected_step_ = 0;
  // Playing the shown step's move: the time into it (s), the speed factor.
  bool playing_ = false;
  double play_time_ = 0.0;
  int speed_index_ = 0;
  float play_speed_ = 1.0f;
  // Playing in time: the speed factor, the simulated seconds the clock is ahead of the engine,
  // whether the last frame could not run them all (and the factor it reached).
  bool time_playing_ = false;
  float time_speed_ = 1.0f;
  double time_owed_ = 0.0;
  bool time_behind_ = false;
  double time_reached_ = 0.0;
  // Item rectangles of the last frame, by label: x0, y0, x1, y1.
  std::map<std::string, std::vector<float>> items_;
  // Scripted mouse: when set, replaces the pointer GLFW reports.
  bool script_mouse_ = false;
  float mouse_x_ = 0, mouse_y_ = 0;
  bool mouse_down_ = false;
  float wheel_ = 0;
  // Recent frames' hook loads and rope tensions, for the plots.
  std::vector<std::vector<float>> history_;
  // What the checks table showed last frame: kind, subject, ok.
  struct Row {
    std::string kind, subject;
    bool ok = true;
    double utilisation = 0.0;
  };
  std::vector<Row> rows_;
  Image* capture_into_ = nullptr;  // set while Capture() draws its frame
};

}  // namespace liftplan
