#include "planner/gui/window.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/compile/units.h"
#include "engine/io/format.h"
#include "engine/io/json_writer.h"
#include "engine/model/controllers.h"
#include "engine/model/kinematics.h"
#include "engine/statics/hook_load.h"
#include "planner/output/output_files.h"
#include "planner/report/check_marks.h"

namespace liftplan {

// The GL functions the window calls itself, from glfwGetProcAddress in its own context. The
// names' declarations in <GL/gl.h> only give the types: nothing links libGL.
struct GuiWindow::Gl {
  decltype(&glGenTextures) GenTextures = nullptr;
  decltype(&glDeleteTextures) DeleteTextures = nullptr;
  decltype(&glBindTexture) BindTexture = nullptr;
  decltype(&glTexImage2D) TexImage2D = nullptr;
  decltype(&glTexSubImage2D) TexSubImage2D = nullptr;
  decltype(&glTexParameteri) TexParameteri = nullptr;
  decltype(&glPixelStorei) PixelStorei = nullptr;
  decltype(&glReadPixels) ReadPixels = nullptr;
  decltype(&glViewport) Viewport = nullptr;
  decltype(&glClearColor) ClearColor = nullptr;
  decltype(&glClear) Clear = nullptr;
  decltype(&glDisable) Disable = nullptr;

  template <typename F>
  static bool Load(F& f, const char* name) {
    f = reinterpret_cast<F>(glfwGetProcAddress(name));
    return f != nullptr;
  }
  bool LoadAll() {
    return Load(GenTextures, "glGenTextures") && Load(DeleteTextures, "glDeleteTextures") &&
           Load(BindTexture, "glBindTexture") && Load(TexImage2D, "glTexImage2D") &&
           Load(TexSubImage2D, "glTexSubImage2D") && Load(TexParameteri, "glTexParameteri") &&
           Load(PixelStorei, "glPixelStorei") && Load(ReadPixels, "glReadPixels") &&
           Load(Viewport, "glViewport") && Load(ClearColor, "glClearColor") &&
           Load(Clear, "glClear") && Load(Disable, "glDisable");
  }
};

namespace {

std::string g_glfw_error;
void GlfwError(int code, const char* text) {
  g_glfw_error = std::string(text) + " (GLFW error " + std::to_string(code) + ")";
}

constexpr const char* kNoDisplay =
    "there is no display to open the window on (DISPLAY is not set or the X server cannot be "
    "reached); run it on a desktop, or under a virtual display: xvfb-run -a liftplan gui SCENE";

}  // namespace

GuiWindow::GuiWindow(GuiSession& session) : session_(session) {}

std::unique_ptr<GuiWindow> GuiWindow::Open(GuiSession& session, const GuiWindowOptions& options,
                                           std::string& error) {
  std::unique_ptr<GuiWindow> w(new GuiWindow(session));
  if (!w->Init(options, error)) return nullptr;
  return w;
}

bool GuiWindow::Init(const GuiWindowOptions& options, std::string& error) {
  glfwSetErrorCallback(GlfwError);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0' || !glfwInit()) {
    error = kNoDisplay;
    if (!g_glfw_error.empty()) error += "\n  (" + g_glfw_error + ")";
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  const std::string title = "liftplan gui: " + session_.scene_path();
  window_ = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    error = "cannot open a window with an OpenGL 3.3 context: " + g_glfw_error;
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // the frame rate is the solver's and the renderer's, not the monitor's
  gl_ = std::make_unique<Gl>();
  if (!gl_->LoadAll()) {
    error = "the window's OpenGL context lacks the texture functions";
    return false;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is the program's, nothing is written
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  imgui_ready_ = true;
  live_view_scale_ = std::clamp(options.live_view_scale, 0.05, 1.0);
  new_step_name_ = session_.NewStepName();
  const std::string stem = session_.scene_path().substr(0, session_.scene_path().rfind('.'));
  save_path_ = stem + "_plan.yaml";
  snapshot_path_ = stem + "_snapshot.png";
  return true;
}

GuiWindow::~GuiWindow() {
  renderer_.reset();
  if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
    if (texture_ != 0) gl_->DeleteTextures(1, &texture_);
  }
  if (imgui_ready_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GuiWindow::EnsureRenderer() {
  if (renderer_ && renderer_generation_ == session_.model_generation()) return;
  renderer_ = std::make_unique<Renderer>(session_.model());
  renderer_generation_ = session_.model_generation();
  view_dirty_ = true;
  if (!camera_moved_) shown_w_ = 0;  // frame the new model at the next view
  history_.clear();
}

std::string GuiWindow::Title() const {
  const SceneModel& m = session_.model();
  std::string scene = m.name;
  if (scene.empty()) {
    scene = m.file.substr(m.file.find_last_of('/') + 1);
    scene = scene.substr(0, scene.rfind('.'));
  }
  const int n = static_cast<int>(m.plan.size());
  const int k = session_.shown_step();
  // As the report titles a step (planner/report/report.cpp), so that the snapshot is its image.
  if (session_.time_play()) {
    const SimulatePlayer& p = *session_.player();
    return scene + "  |  t = " + FormatFixed(p.time_sec(), 2) + " s, step " +
           std::to_string(k + 1) + "/" + std::to_string(n) + ": " + session_.result().name + " (" +
           PhaseName(p.phase()) + ")";
  }
  std::string title = scene + "  |  step " + std::to_string(k + 1) + "/" + std::to_string(n) +
                      ": " + session_.result().name;
  if (session_.moved()) {
    title += ", moved by hand";
  } else if (session_.shown_instant() >= 0) {
    const double t = session_.move()[static_cast<size_t>(session_.shown_instant())].time;
    title += ", t = " + FormatFixed(t, 1) + " s into the move";
  }
  return title;
}

RenderState GuiWindow::ViewState() const {
  const SceneModel& m = session_.model();
  const StepResult& r = session_.result();
  RenderState state = MakeRenderState(m, r.statics, Title());
  MarkFailedChecks(m, r.checks, state);  // as in the report
  return state;
}

void GuiWindow::SetPreset(Preset preset) {
  preset_ = preset;
  camera_moved_ = false;
  shown_w_ = 0;  // framed at the next view
  view_dirty_ = true;
}

void GuiWindow::RenderView(int width, int height, bool live) {
  if (session_.result().statics.poses.empty()) return;
  EnsureRenderer();
  const RenderState state = ViewState();
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.labels = labels_;
  static constexpr CameraPreset kPresets[] = {CameraPreset::kIsometric, CameraPreset::kSide,
                                              CameraPreset::kPlan, CameraPreset::kAlongHook};
  options.preset = kPresets[static_cast<int>(preset_)];
  const bool reframe = shown_w_ != width || shown_h_ != height;
  if (!camera_moved_ && (reframe || preset_ == Preset::kFollow)) {
    camera_ = renderer_->AutoCamera(state, options);
  }
  options.fixed_camera = true;
  options.camera = camera_;
  // Live: fewer pixels, the same camera; ImGui::Image scales the image up to the view's size.
  // The renderer's text is sized in pixels, so it would grow with the scale: it is left out
  // until the view is drawn whole again (the window's own labels stay).
  live = live && live_view_scale_ < 1.0;
  if (live) {
    options.labels = false;
    options.shadows = false;
    options.width = std::max(16, static_cast<int>(std::lround(width * live_view_scale_)));
    options.height = std::max(16, static_cast<int>(std::lround(height * live_view_scale_)));
  }
  if (mark_hooks_) {
    for (size_t b = 0; b < session_.model().bodies.size(); ++b) {
      if (session_.model().bodies[b].role == BodyRole::kHook)
        options.markers.push_back(session_.result().statics.poses[b].p);
    }
  }
  render_error_.clear();
  if (!renderer_->Render(state, options, view_, render_error_)) view_ = Image{};
  // Renderer::Render made the OSMesa context current; the window's is made current again (in
  // two calls, so that GLX binds it even where it believes it still is).
  glfwMakeContextCurrent(nullptr);
  glfwMakeContextCurrent(window_);
  UploadView();
  shown_w_ = width;
  shown_h_ = height;
  view_live_ = live;
  view_dirty_ = false;
}

void GuiWindow::UploadView() {
  if (view_.width == 0) return;
  if (texture_ == 0) gl_->GenTextures(1, &texture_);
  gl_->BindTexture(GL_TEXTURE_2D, texture_);
  gl_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (texture_w_ == view_.width && texture_h_ == view_.height) {
    // The same size as the last image (every frame of a drag): its pixels replaced in place.
    gl_->TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, view_.width, view_.height, GL_RGB, GL_UNSIGNED_BYTE,
                       view_.rgb.data());
    return;
  }
  gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, view_.width, view_.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                  view_.rgb.data());
  texture_w_ = view_.width;
  texture_h_ = view_.height;
}

void GuiWindow::DrawViewImage(const ImVec2& size) {
  // The image is opaque: drawn without blending it gives the same pixels, and llvmpipe (the
  // window's GL under Xvfb) then need not read what lies under it.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddCallback(
      [](const ImDrawList*, const ImDrawCmd* cmd) {
        static_cast<const Gl*>(cmd->UserCallbackData)->Disable(GL_BLEND);
      },
      gl_.get());
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), size);
  draw->AddCallback(ImDrawCallback_ResetRenderState, nullptr);  // blending on again
}

void GuiWindow::HandleViewInput(const ImVec2& origin, const ImVec2& size) {
  (void)origin;
  (void)size;
  if (!ImGui::IsItemHovered()) return;
  const ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector3d d = camera_.eye - camera_.target;
  const Eigen::Vector3d forward = -d.normalized();
  const Eigen::Vector3d right = forward.cross(camera_.up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  bool moved = false;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    // Orbit: about the vertical through the target, and about the camera's horizontal axis.
    const double yaw = -0.008 * io.MouseDelta.x;
    const double pitch = -0.008 * io.MouseDelta.y;
    const Eigen::AngleAxisd about_z(yaw, Eigen::Vector3d::UnitZ());
    Eigen::Vector3d nd = about_z * d;
    Eigen::Vector3d nup = about_z * camera_.up;
    const Eigen::Vector3d r2 = about_z * right;
    const Eigen::AngleAxisd about_right(pitch, r2);
    const Eigen::Vector3d pd = about_right * nd;
    // Keep the eye off the vertical, where the view would flip.
    if (std::abs(pd.normalized().z()) < 0.995) {
      nd = pd;
      nup = about_right * nup;
    }
    camera_.eye = camera_.target + nd;
    camera_.up = nup;
    moved = true;
  } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
             ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) {
    // Pan: the target moves with the pointer, at the target's depth.
    const double per_px = 2.0 * d.norm() * std::tan(0.5 * camera_.fov_y) / std::max(1.0f, size.y);
    const Eigen::Vector3d shift = (-io.MouseDelta.x * right + io.MouseDelta.y * up) * per_px;
    camera_.eye += shift;
    camera_.target += shift;
    moved = true;
  }
  if (io.MouseWheel != 0.0f) {
    camera_.eye = camera_.target + d * std::pow(0.88, io.MouseWheel);
    moved = true;
  }
  if (moved) {
    camera_moved_ = true;
    camera_changed_ = true;
    view_dirty_ = true;
  }
}

void GuiWindow::DrawLabels(const ImVec2& origin) {
  // The renderer tags each hook with its load; the loads get their names here, under them.
  if (!labels_ || shown_w_ == 0 || view_.width == 0 || !renderer_) return;
  const SceneModel& m = session_.model();
  const Pose X_WV = renderer_->WorldFromVessel();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].role != BodyRole::kLoad) continue;
    Eigen::Vector2d px;
    if (!camera_.Project(X_WV.Apply(session_.result().statics.poses[b].p), shown_w_, shown_h_, px))
      continue;
    if (px.x() < 0 || px.y() < 0 || px.x() > shown_w_ || px.y() > shown_h_) continue;
    const char* text = m.bodies[b].name.c_str();
    const ImVec2 extent = ImGui::CalcTextSize(text);
    const ImVec2 at(origin.x + static_cast<float>(px.x()) - 0.5f * extent.x,
                    origin.y + static_cast<float>(px.y()) + 14.0f);
    draw->AddRectFilled(ImVec2(at.x - 3, at.y - 1),
                        ImVec2(at.x + extent.x + 3, at.y + extent.y + 1),
                        IM_COL32(20, 30, 45, 190));
    draw->AddText(at, IM_COL32(170, 225, 255, 255), text);
  }
}

std::vector<double> GuiWindow::HookLoads() const {
  // A hook's load: HookLoadOf, the quantity the load-chart check reads, kg.
  const SceneModel& m = session_.model();
  const SceneState state = StateOf(session_.result().statics);
  const bool whole = state.poses.size() == m.bodies.size() && state.ropes.size() == m.ropes.size();
  const std::vector<RopePath> paths =
      whole ? ActiveRopePaths(m, Kinematics(m), state) : std::vector<RopePath>();
  std::vector<double> loads;
  if (whole) {
    for (const HookLoad& h : HookLoadsOf(m, state, paths)) loads.push_back(h.load_kg);
  } else {
    for (const Body& b : m.bodies) {
      if (b.role == BodyRole::kHook) loads.push_back(0.0);
    }
  }
  return loads;
}

bool GuiWindow::DragSlider(const std::string& controller, double value, std::string& error) {
  const int c = session_.model().FindController(controller);
  if (c < 0) {
    error = "no controller '" + controller + "' in the scene";
    return false;
  }
  if (!session_.SetReference(c, value, error)) return false;
  return true;
}

void GuiWindow::Remember(const std::string& label) {
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  items_[label] = {a.x, a.y, b.x, b.y};
}

bool GuiWindow::Frame() {
  glfwPollEvents();
  if (glfwWindowShouldClose(window_)) return false;
  // The view follows an interaction: a camera dragged in the last frame, a slider solved now,
  // a play running.
  live_ = camera_changed_ || playing_ || time_playing_;
  camera_changed_ = false;
  if (session_.Update()) {
    view_dirty_ = true;
    live_ = true;
    // One sample a solve: each hook's load (t) and each rope's line tension (kN).
    std::vector<float> sample;
    for (double t : HookLoads()) sample.push_back(static_cast<float>(t / 1000.0));
    for (const RopeState& r : session_.result().statics.ropes)
      sample.push_back(static_cast<float>(r.line_tension / 1000.0));
    if (history_.size() >= 240) history_.erase(history_.begin());
    history_.push_back(sample);
  }
  if (renderer_generation_ != session_.model_generation()) EnsureRenderer();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  AdvancePlay(io.DeltaTime);
  AdvanceTimePlay(io.DeltaTime);
  if (script_mouse_) {
    io.MousePos = ImVec2(mouse_x_, mouse_y_);
    io.MouseDown[0] = mouse_down_;
    io.MouseWheel += wheel_;
    wheel_ = 0.0f;
  }
  ImGui::NewFrame();
  items_.clear();
  ControlsPanel();
  PlanPanel();
  ViewPanel();
  ChecksPanel();
  ResultsPanel();
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  gl_->Viewport(0, 0, w, h);
  // The panels tile the window and draw no background of their own (panels.cpp): the window is
  // cleared to the colour their background blended over the clear colour gives. llvmpipe
  // clears a pixel far faster than it blends one, and the panels cover the whole window.
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const auto over = [&](float panel, float clear) { return panel * bg.w + clear * (1.0f - bg.w); };
  gl_->ClearColor(over(bg.x, 0.10f), over(bg.y, 0.11f), over(bg.z, 0.13f), 1.0f);
  gl_->Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture_into_ != nullptr) ReadBack(w, h, *capture_into_);
  glfwSwapBuffers(window_);
  return true;
}

bool GuiWindow::Capture(Image& image, std::string& error) {
  // One more frame, read back from its buffer before the swap.
  image = Image{};
  capture_into_ = &image;
  Frame();
  capture_into_ = nullptr;
  if (image.width == 0) {
    error = "the window has no framebuffer to read";
    return false;
  }
  return true;
}

void GuiWindow::ReadBack(int w, int h, Image& image) {
  if (w <= 0 || h <= 0) return;
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * h * 3);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->ReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  image.width = w;
  image.height = h;
  image.rgb.resize(rgb.size());
  const size_t row = static_cast<size_t>(w) * 3;
  for (int y = 0; y < h; ++y)  // GL rows are bottom-up
    std::copy_n(&rgb[static_cast<size_t>(h - 1 - y) * row], row, &image.rgb[y * row]);
}

bool GuiWindow::Snapshot(const std::string& path, std::string& error) {
  if (session_.result().statics.poses.empty()) {
    error = "snapshot: there is no equilibrium to draw";
    return false;
  }
  EnsureRenderer();
  const RenderState state = ViewState();
  RenderOptions options;  // the report's step image: 1280 x 720, labels, shadows
  static constexpr CameraPreset kPresets[] = {CameraPreset::kIsometric, CameraPreset::kSide,
                                              CameraPreset::kPlan, CameraPreset::kAlongHook};
  options.preset = kPresets[static_cast<int>(preset_)];
  if (camera_moved_) {
    options.fixed_camera = true;
    options.camera = camera_;
  }
  Image image;
  const bool ok = renderer_->Render(state, options, image, error);
  glfwMakeContextCurrent(nullptr);
  glfwMakeContextCurrent(window_);
  if (!ok) return false;
  return WritePng(path, image, error);
}

}  // namespace liftplan
