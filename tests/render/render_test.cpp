// The renderer against the camera maths: where the E4 crane's jib tip and hook land in the image,
// the colours of sky, water and bodies, highlights, and byte-identical repeated renders.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/compile/compiler.h"
#include "engine/io/svg_chart.h"
#include "planner/run/static_plan.h"
#include "render/camera.h"
#include "render/png.h"
#include "render/renderer.h"

// LeakSanitizer: Mesa's OSMesa keeps the framebuffers of OSMesaMakeCurrent in a global list that
// is never freed (~2 kB a process, all inside libOSMesa.so). Suppressed for that library only, as
// in tests/lsan.supp; our own allocations are still checked. Unused without the sanitizer.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

SceneModel Load(const std::string& path) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, {}, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

struct E4 {
  SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  StepResult step;
  E4() {
    StaticPlan plan(model);
    std::vector<StepResult> steps = plan.Run(0);
    EXPECT_EQ(steps.size(), 1u);
    EXPECT_TRUE(steps[0].statics.converged);
    step = steps[0];
  }
  int Body(const std::string& name) const { return model.FindBody(name); }
  Eigen::Vector3d JibTip_V() const {
    const int jib = Body("crane.jib");
    return step.statics.poses[jib].Apply(model.bodies[jib].vertices[0].p_B);
  }
  Eigen::Vector3d Hook_V() const { return step.statics.poses[Body("crane.main_hook")].p; }
};

// A camera in the world frame looking at the E4 crane from starboard, a little from aft and
// above; fixed numbers, no framing.
Camera FixedCamera() {
  Camera c;
  c.eye = Eigen::Vector3d(-12.0, -62.0, 22.0);
  c.target = Eigen::Vector3d(9.0, 0.0, 12.0);
  c.up = Eigen::Vector3d::UnitZ();
  c.fov_y = 0.75;
  c.near_plane = 1.0;
  c.far_plane = 20000.0;
  return c;
}

// The pinhole model written out independently of Camera::Project: pixel centre of a world point.
Eigen::Vector2d Pinhole(const Camera& c, const Eigen::Vector3d& p_W, int w, int h) {
  const Eigen::Vector3d f = (c.target - c.eye).normalized();
  const Eigen::Vector3d s = f.cross(c.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const Eigen::Vector3d d = p_W - c.eye;
  const double focal = 0.5 * h / std::tan(0.5 * c.fov_y);
  return Eigen::Vector2d(0.5 * w + focal * d.dot(s) / d.dot(f),
                         0.5 * h - focal * d.dot(u) / d.dot(f));
}

// Centroid of the pixels of one exact colour within a window around `near`.
bool Centroid(const Image& im, Rgb colour, const Eigen::Vector2d& near, int radius,
              Eigen::Vector2d& out) {
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = std::max(0, static_cast<int>(near.y()) - radius);
       y < std::min(im.height, static_cast<int>(near.y()) + radius); ++y) {
    for (int x = std::max(0, static_cast<int>(near.x()) - radius);
         x < std::min(im.width, static_cast<int>(near.x()) + radius); ++x) {
      const unsigned char* p = im.At(x, y);
      if (std::abs(p[0] - colour.r) < 8 && std::abs(p[1] - colour.g) < 8 &&
          std::abs(p[2] - colour.b) < 8) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
      }
    }
  }
  if (n == 0) return false;
  out = Eigen::Vector2d(sx / n, sy / n);
  return true;
}

// Hue-like test: is this pixel's colour close in direction (normalized RGB) to the reference?
double ColourAngle(const unsigned char* p, Rgb ref) {
  const Eigen::Vector3d a(p[0], p[1], p[2]), b(ref.r, ref.g, ref.b);
  if (a.norm() < 1.0) return 3.14;
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// The share of pixels in a (2r+1)^2 neighbourhood whose colour is within `angle` of `ref`.
double Share(const Image& im, const Eigen::Vector2d& at, int r, Rgb ref, double angle) {
  int n = 0, hit = 0;
  for (int y = static_cast<int>(at.y()) - r; y <= static_cast<int>(at.y()) + r; ++y) {
    for (int x = static_cast<int>(at.x()) - r; x <= static_cast<int>(at.x()) + r; ++x) {
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      ++n;
      if (ColourAngle(im.At(x, y), ref) < angle) ++hit;
    }
  }
  return n == 0 ? 0.0 : static_cast<double>(hit) / n;
}

TEST(RenderCamera, ProjectMatchesThePinholeModel) {
  const Camera c = FixedCamera();
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 5, 30), Eigen::Vector3d(-5, 10, -3)}) {
    Eigen::Vector2d px;
    ASSERT_TRUE(c.Project(p, 320, 180, px));
    EXPECT_NEAR((px - Pinhole(c, p, 320, 180)).norm(), 0.0, 1e-9);
  }
  Eigen::Vector2d px;
  EXPECT_FALSE(c.Project(c.eye - (c.target - c.eye), 320, 180, px));  // behind the camera
}

TEST(RenderCamera, FrameBoxShowsEveryCorner) {
  const Eigen::Vector3d lo(-10, -4, 0), hi(30, 6, 25);
  for (CameraPreset preset : {CameraPreset::kIsometric, CameraPreset::kSide, CameraPreset::kPlan,
                              CameraPreset::kAlongHook}) {
    Eigen::Vector3d view, up;
    PresetAxes(preset, Eigen::Vector3d(1, 0.3, 0), view, up);
    const Camera c = FrameBox(lo, hi, view, up, 0.6, 16.0 / 9.0, 0.05);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                              (k & 4) ? hi.z() : lo.z());
      Eigen::Vector2d px;
      ASSERT_TRUE(c.Project(p, 1280, 720, px)) << CameraPresetName(preset);
      min_x = std::min(min_x, px.x());
      max_x = std::max(max_x, px.x());
      min_y = std::min(min_y, px.y());
      max_y = std::max(max_y, px.y());
    }
    EXPECT_GE(min_x, 0.0) << CameraPresetName(preset);
    EXPECT_LE(max_x, 1280.0) << CameraPresetName(preset);
    EXPECT_GE(min_y, 0.0) << CameraPresetName(preset);
    EXPECT_LE(max_y, 720.0) << CameraPresetName(preset);
    // Tight in at least one direction.
    EXPECT_GT(std::max((max_x - min_x) / 1280.0, (max_y - min_y) / 720.0), 0.7)
        << CameraPresetName(preset);
  }
}

TEST(RenderE4, JibTipAndHookLandWhereTheCameraPredicts) {
  E4 e4;
  Renderer renderer(e4.model);
  const RenderState state = MakeRenderState(e4.model, e4.step.statics, "E4");
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.fixed_camera = true;
  o.camera = FixedCamera();
  o.labels = false;
  o.samples = 1;
  o.markers = {e4.JibTip_V(), e4.Hook_V()};
  Image im;
  std::string error;
  ASSERT_TRUE(renderer.Render(state, o, im, error)) << error;
  ASSERT_EQ(im.width, 320);
  ASSERT_EQ(im.height, 180);
  const Pose X_WV = renderer.WorldFromVessel();
  for (const Eigen::Vector3d& p_V : o.markers) {
    const Eigen::Vector2d predicted = Pinhole(o.camera, X_WV.Apply(p_V), o.width, o.height);
    ASSERT_GT(predicted.x(), 10);
    ASSERT_LT(predicted.x(), o.width - 10);
    ASSERT_GT(predicted.y(), 10);
    ASSERT_LT(predicted.y(), o.height - 10);
    Eigen::Vector2d found;
    ASSERT_TRUE(Centroid(im, kMarkerColour, predicted, 8, found))
        << "no marker near " << predicted.transpose();
    EXPECT_NEAR(found.x(), predicted.x(), 1.5);
    EXPECT_NEAR(found.y(), predicted.y(), 1.5);
  }

  // Without markers: the body colours around the predicted points.
  o.markers.clear();
  ASSERT_TRUE(renderer.Render(state, o, im, error)) << error;
  const Eigen::Vector2d hook = Pinhole(o.camera, X_WV.Apply(e4.Hook_V()), o.width, o.height);
  EXPECT_GT(Share(im, hook, 1, BodyColour(BodyRole::kHook), 0.12), 0.5);
  // Crane parts: the jib's tip head (a solid end box of its lattice, 0.25 m inboard of the tip)
  // and the house's machinery box.
  const int jib = e4.Body("crane.jib");
  const Eigen::Vector3d tip_V = e4.step.statics.poses[jib].Apply(Eigen::Vector3d(19.75, 0, 0));
  const Eigen::Vector2d tip_px = Pinhole(o.camera, X_WV.Apply(tip_V), o.width, o.height);
  EXPECT_GT(Share(im, tip_px, 1, BodyColour(BodyRole::kCranePart), 0.12), 0.5);
  const int house = e4.Body("crane.house");
  const Eigen::Vector3d house_V = e4.step.statics.poses[house].Apply(Eigen::Vector3d(0, 0, 3));
  const Eigen::Vector2d house_px = Pinhole(o.camera, X_WV.Apply(house_V), o.width, o.height);
  EXPECT_GT(Share(im, house_px, 2, BodyColour(BodyRole::kCranePart), 0.12), 0.8);
  // The load: its box centre.
  const int load = e4.Body("payload");
  const Eigen::Vector3d load_V =
      e4.step.statics.poses[load].Apply(e4.model.bodies[load].shape.center);
  const Eigen::Vector2d load_px = Pinhole(o.camera, X_WV.Apply(load_V), o.width, o.height);
  EXPECT_GT(Share(im, load_px, 2, BodyColour(BodyRole::kLoad), 0.15), 0.5);
  // Sky at the top centre (bluish-grey and bright), water at the bottom corners (dark blue).
  const unsigned char* sky = im.At(o.width / 2, 2);
  EXPECT_GT(sky[2], 150);
  EXPECT_GE(sky[2], sky[0]);
  for (int x : {2, o.width - 3}) {
    const unsigned char* water = im.At(x, o.height - 3);
    EXPECT_LT(water[0], 90) << x;
    EXPECT_GT(water[2], water[0]) << x;
  }
}

TEST(RenderE4, HighlightedBodyIsRedWithAnOutline) {
  E4 e4;
  Renderer renderer(e4.model);
  RenderState state = MakeRenderState(e4.model, e4.step.statics, "E4");
  const int house = e4.Body("crane.house");
  state.body_highlight[house] = true;
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.fixed_camera = true;
  o.camera = FixedCamera();
  o.labels = false;
  Image im;
  std::string error;
  ASSERT_TRUE(renderer.Render(state, o, im, error)) << error;
  const Pose X_WV = renderer.WorldFromVessel();
  const Eigen::Vector3d house_V = e4.step.statics.poses[house].Apply(Eigen::Vector3d(0, 0, 3));
  const Eigen::Vector2d house_px = Pinhole(o.camera, X_WV.Apply(house_V), o.width, o.height);
  EXPECT_GT(Share(im, house_px, 2, HighlightColour(), 0.2), 0.8);
  // The outline: walking left from the machinery box, past its edge the pixels stay red for a
  // few more pixels (the halo), then the background comes.
  int x = static_cast<int>(house_px.x());
  const int y = static_cast<int>(house_px.y());
  const auto red = [&](int px) {
    const unsigned char* p = im.At(px, y);
    return p[0] > 150 && p[1] < 90 && p[2] < 90;
  };
  while (x > 0 && red(x)) --x;
  const int edge = x;
  EXPECT_GT(static_cast<int>(house_px.x()) - edge, 4);  // the box itself, several pixels wide
  // Without the highlight, the same row has the crane colour up to about the same edge: the red
  // run is the body plus a halo of 2 to 4 px.
  state.body_highlight[house] = false;
  Image plain;
  ASSERT_TRUE(renderer.Render(state, o, plain, error)) << error;
  int x2 = static_cast<int>(house_px.x());
  while (x2 > 0 && ColourAngle(plain.At(x2, y), BodyColour(BodyRole::kCranePart)) < 0.15) --x2;
  EXPECT_GE(x2 - edge, 2);
  EXPECT_LE(x2 - edge, 5);
}

TEST(RenderE4, TwoRendersAreByteIdentical) {
  E4 e4;
  const RenderState state = MakeRenderState(e4.model, e4.step.statics, "E4 simple crane: lift");
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  std::string error;
  Image a, b, c;
  {
    Renderer renderer(e4.model);
    ASSERT_TRUE(renderer.Render(state, o, a, error)) << error;
    ASSERT_TRUE(renderer.Render(state, o, b, error)) << error;
  }
  Renderer second(e4.model);
  ASSERT_TRUE(second.Render(state, o, c, error)) << error;
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_TRUE(a.rgb == c.rgb);
  EXPECT_TRUE(EncodePng(a) == EncodePng(c));
}

TEST(RenderState, CarriesRopeSpansAndLabels) {
  E4 e4;
  const RenderState s = MakeRenderState(e4.model, e4.step.statics, "title");
  ASSERT_EQ(s.ropes.size(), 1u);
  ASSERT_EQ(s.ropes[0].spans.size(), 2u);  // winch to tip sheave, tip sheave to hook
  EXPECT_NEAR((s.ropes[0].spans[1].p_b - e4.Hook_V()).norm(), 0.0, 1e-9);
  EXPECT_EQ(s.title, "title");
  ASSERT_FALSE(s.lines.empty());
  EXPECT_EQ(s.lines[0], "Hook loads: main_hook 160 t");  // the 160 t load, not the 5 t hook
  ASSERT_EQ(s.tags.size(), 1u);
  EXPECT_EQ(s.tags[0].body, e4.Body("crane.main_hook"));
}

TEST(RenderSvg, ChartIsSelfContained) {
  LineChart c;
  c.title = "tension <per part>";
  c.categories = {"a", "b", "c"};
  ChartSeries rope;
  rope.name = "rope";
  rope.y = {1.0, 2.5, 2.0};
  c.series = {rope};
  const std::string svg = SvgLineChart(c);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("&lt;per part&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(svg.find("http"), std::string::npos);
  double lo = 0.3, hi = 9.7;
  const std::vector<double> ticks = NiceTicks(lo, hi, 5);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 10.0);
  EXPECT_EQ(ticks.size(), 6u);
}

// Discrete states as points alone (no path joins them), a curve as a line alone, point labels,
// and marks on a numeric axis.
size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
TEST(RenderSvg, PointsLinesLabelsAndMarks) {
  LineChart c;
  c.title = "styles";
  c.x = {0.0, 10.0, 20.0};
  c.marks = {{10.0, "2 hoist"}, {30.0, "beyond the axis"}};
  ChartSeries points;
  points.name = "steps";
  points.style = ChartSeries::Style::kPoints;
  points.y = {1.0, NAN, 3.0};
  points.labels = {"1", "", "3"};
  ChartSeries line;
  line.name = "limit";
  line.style = ChartSeries::Style::kLine;
  line.y = {4.0, 4.0, 4.0};
  c.series = {points};
  std::string svg = SvgLineChart(c);
  EXPECT_EQ(Count(svg, "<path"), 0u) << svg;
  EXPECT_EQ(Count(svg, "<circle"), 3u);  // two points and the legend's
  EXPECT_NE(svg.find(">1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">3</text>"), std::string::npos);
  EXPECT_NE(svg.find(">2 hoist</text>"), std::string::npos);
  EXPECT_EQ(svg.find("beyond the axis"), std::string::npos);
  c.series = {line};
  svg = SvgLineChart(c);
  EXPECT_EQ(Count(svg, "<path"), 1u);
  EXPECT_EQ(Count(svg, "<circle"), 0u);
  // Marks at one x (a set-up step of no duration and the step after it) share a line and label.
  c.marks = {{0.0, "1"}, {0.0, "2"}, {10.0, "3"}};
  svg = SvgLineChart(c);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"2 3\""), 2u);
  EXPECT_NE(svg.find(">1,2</text>"), std::string::npos);
  EXPECT_NE(svg.find(">3</text>"), std::string::npos);
}

// Two points at nearly the same place (two plan steps a few centimetres apart on a load chart)
// keep their labels apart: the second moves up a line; one far away stays by its point.
TEST(RenderSvg, LabelsOfPointsCloseTogetherDoNotCoverEachOther) {
  LineChart c;
  c.title = "load chart";
  c.x = {10.0, 10.05, 30.0};
  ChartSeries points;
  points.name = "steps";
  points.style = ChartSeries::Style::kPoints;
  points.y = {50.0, 50.1, 20.0};
  points.labels = {"1", "2", "3"};
  c.series = {points};
  const std::string svg = SvgLineChart(c);
  // The baseline y of each label's <text>.
  const auto label_y = [&](const std::string& label) {
    const size_t end = svg.find(">" + label + "</text>");
    EXPECT_NE(end, std::string::npos) << label;
    const size_t at = svg.rfind(" y=\"", end);
    return std::stod(svg.substr(at + 4));
  };
  const auto circle_y = [&](size_t n) {
    size_t at = 0;
    for (size_t i = 0; i <= n; ++i) at = svg.find("<circle", at + 1);
    return std::stod(svg.substr(svg.find("cy=\"", at) + 4));
  };
  EXPECT_NEAR(label_y("1"), circle_y(0) - 6, 1e-6);
  EXPECT_LE(label_y("2"), label_y("1") - 11);  // a line above: the boxes do not meet
  EXPECT_NEAR(label_y("3"), circle_y(2) - 6, 1e-6);
}

// Writes review images of every shipped scene when LIFTPLAN_RENDER_REVIEW names a folder.
// Every camera preset frames the working area of every shipped scene: the crane's colour fills
// a fair part of the picture, and the hooks are in it. With LIFTPLAN_RENDER_REVIEW=DIR the
// pictures are also written there, full size, for a person to look at.
TEST(RenderPresets, EveryPresetFramesTheCraneOfEveryShippedScene) {
  const char* review = std::getenv("LIFTPLAN_RENDER_REVIEW");
  if (review != nullptr) std::filesystem::create_directories(review);
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".yaml") continue;
    const SceneModel model = Load(entry.path().string());
    StaticPlan plan(model);
    const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
    ASSERT_TRUE(steps.back().statics.converged) << entry.path();
    Renderer renderer(model);
    const RenderState state = MakeRenderState(model, steps.back().statics, model.name);
    for (CameraPreset preset : {CameraPreset::kIsometric, CameraPreset::kSide, CameraPreset::kPlan,
                                CameraPreset::kAlongHook}) {
      RenderOptions o;
      o.preset = preset;
      if (review == nullptr) {
        o.width = 320;
        o.height = 180;
        o.labels = false;
      }
      Image im;
      std::string error;
      ASSERT_TRUE(renderer.Render(state, o, im, error)) << error;
      // Looking along the hook's rope shows the hook; the other presets show the crane.
      const bool along = preset == CameraPreset::kAlongHook;
      const Rgb wanted = BodyColour(along ? BodyRole::kHook : BodyRole::kCranePart);
      int hits = 0;
      for (int y = 0; y < im.height; ++y) {
        for (int x = 0; x < im.width; ++x) {
          if (ColourAngle(im.At(x, y), wanted) < 0.15) ++hits;
        }
      }
      const double share = static_cast<double>(hits) / (im.width * im.height);
      EXPECT_GT(share, along ? 0.001 : 0.005)
          << entry.path().filename() << " " << CameraPresetName(preset);
      for (size_t b = 0; b < model.bodies.size(); ++b) {
        if (model.bodies[b].role != BodyRole::kHook) continue;
        Eigen::Vector2d px;
        const Camera camera = renderer.AutoCamera(state, o);
        ASSERT_TRUE(
            camera.Project(renderer.WorldFromVessel().Apply(steps.back().statics.poses[b].p),
                           im.width, im.height, px))
            << model.bodies[b].name;
        EXPECT_TRUE(px.x() >= 0 && px.x() < im.width && px.y() >= 0 && px.y() < im.height)
            << entry.path().filename() << " " << CameraPresetName(preset) << " "
            << model.bodies[b].name << " at " << px.transpose();
      }
      if (review != nullptr) {
        const std::string path = std::string(review) + "/" + entry.path().stem().string() + "_" +
                                 CameraPresetName(preset) + ".png";
        ASSERT_TRUE(WritePng(path, im, error)) << error;
      }
    }
  }
}

}  // namespace
}  // namespace liftplan
