// The passes that the window's live view leans on: the halo of highlighted bodies, drawn only
// over the highlight's bounds on the screen; for frames drawn without shadows, the lit program
// without the shadow map and the backdrop (sky and water) kept from the last frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/run/static_plan.h"
#include "render/renderer.h"

// OSMesa's own leak is suppressed for the whole test program in tests/render/render_test.cpp.

namespace liftplan {
namespace {

struct E4Lift {
  SceneModel model;
  StepResult step;
  E4Lift() {
    Diagnostics diag;
    std::optional<SceneModel> m =
        CompileScene(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml", {}, diag);
    EXPECT_TRUE(m) << diag.Format();
    if (!m) return;
    model = *m;
    StaticPlan plan(model);
    step = plan.Run(0).back();
    EXPECT_TRUE(step.statics.converged);
  }
};

// The E4 crane from starboard, a little from aft and above, with the whole crane in the frame.
RenderOptions Options(bool shadows) {
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.fixed_camera = true;
  o.camera.eye = Eigen::Vector3d(-12.0, -62.0, 22.0);
  o.camera.target = Eigen::Vector3d(9.0, 0.0, 12.0);
  o.camera.up = Eigen::Vector3d::UnitZ();
  o.camera.fov_y = 0.75;
  o.camera.near_plane = 1.0;
  o.camera.far_plane = 20000.0;
  o.labels = false;
  o.shadows = shadows;
  return o;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  void Add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  bool empty() const { return x1 < 0; }
};

bool Same(const unsigned char* a, const unsigned char* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// A highlight changes the body's own pixels (shaded red) and draws a halo of the exact highlight
// colour in the pixels next to it. The halo surrounds the body, so the outermost pixels that the
// highlight changes, on every side, are halo pixels: a halo cut short on one side (drawn over too
// small a part of the screen) leaves a shaded body pixel outermost there.
TEST(RenderHalo, SurroundsTheHighlightedBodiesOnEverySide) {
  E4Lift e4;
  Renderer renderer(e4.model);
  const Rgb red = HighlightColour();
  const std::vector<std::vector<std::string>> cases = {
      {"crane.house"}, {"payload"}, {"crane.jib"}, {"crane.house", "payload"}};
  for (bool shadows : {true, false}) {
    const RenderOptions o = Options(shadows);
    const RenderState plain_state = MakeRenderState(e4.model, e4.step.statics, "E4");
    Image plain;
    std::string error;
    ASSERT_TRUE(renderer.Render(plain_state, o, plain, error)) << error;
    for (const std::vector<std::string>& bodies : cases) {
      RenderState state = plain_state;
      for (const std::string& name : bodies) {
        const int b = e4.model.FindBody(name);
        ASSERT_GE(b, 0) << name;
        state.body_highlight[b] = true;
      }
      Image lit;
      ASSERT_TRUE(renderer.Render(state, o, lit, error)) << error;
      Box changed, halo;
      int halo_px = 0;
      for (int y = 0; y < lit.height; ++y) {
        for (int x = 0; x < lit.width; ++x) {
          const unsigned char* p = lit.At(x, y);
          if (Same(p, plain.At(x, y))) continue;
          changed.Add(x, y);
          if (p[0] == red.r && p[1] == red.g && p[2] == red.b) {
            halo.Add(x, y);
            ++halo_px;
          }
        }
      }
      const std::string what = bodies[0] + (bodies.size() > 1 ? " and more" : "") +
                               (shadows ? ", shadows" : ", no shadows");
      ASSERT_FALSE(changed.empty()) << what;
      // Inside the frame on every side, so that a side's halo is not cut by the image's edge.
      EXPECT_GT(changed.x0, 0) << what;
      EXPECT_GT(changed.y0, 0) << what;
      EXPECT_LT(changed.x1, lit.width - 1) << what;
      EXPECT_LT(changed.y1, lit.height - 1) << what;
      EXPECT_GT(halo_px, 20) << what;
      EXPECT_EQ(halo.x0, changed.x0) << what;
      EXPECT_EQ(halo.y0, changed.y0) << what;
      EXPECT_EQ(halo.x1, changed.x1) << what;
      EXPECT_EQ(halo.y1, changed.y1) << what;
    }
  }
}

// Without shadows the lit program takes the shadow factor as 1: a pixel the sun fully lights in
// the shadowed image (factor exactly 1 there) is the same byte for byte, and a pixel in a shadow
// is brighter, never darker, in every channel.
TEST(RenderShadows, AnImageWithoutThemIsTheShadowedOneWithTheShadowsLit) {
  E4Lift e4;
  Renderer renderer(e4.model);
  const RenderState state = MakeRenderState(e4.model, e4.step.statics, "E4");
  Image shadowed, unshadowed;
  std::string error;
  ASSERT_TRUE(renderer.Render(state, Options(true), shadowed, error)) << error;
  ASSERT_TRUE(renderer.Render(state, Options(false), unshadowed, error)) << error;
  int same = 0, brighter = 0, darker = 0, much_brighter = 0;
  for (int y = 0; y < shadowed.height; ++y) {
    for (int x = 0; x < shadowed.width; ++x) {
      const unsigned char* s = shadowed.At(x, y);
      const unsigned char* u = unshadowed.At(x, y);
      if (Same(s, u)) {
        ++same;
        continue;
      }
      bool up = true;
      for (int c = 0; c < 3; ++c) up = up && u[c] >= s[c];
      ++(up ? brighter : darker);
      if (u[0] + u[1] + u[2] > s[0] + s[1] + s[2] + 60) ++much_brighter;
    }
  }
  const int n = shadowed.width * shadowed.height;
  EXPECT_EQ(darker, 0);
  EXPECT_GT(same, n / 2);             // sky, water and the sunlit faces
  EXPECT_GT(much_brighter, n / 200);  // the crane's shadow on the deck
  EXPECT_EQ(same + brighter + darker, n);
}

// Without shadows a renderer keeps the sky and the water of its last frame and copies them back
// for a frame with the same view: the image is the one a new renderer draws, byte for byte, when
// the bodies moved in between, and when the view changed (the kept backdrop is then not used).
TEST(RenderBackdrop, AFrameOnAKeptBackdropIsTheImageDrawnAfresh) {
  E4Lift e4;
  const RenderState state = MakeRenderState(e4.model, e4.step.statics, "E4");
  RenderState moved = state;
  const int payload = e4.model.FindBody("payload");
  ASSERT_GE(payload, 0);
  moved.poses[payload].p += Eigen::Vector3d(1.5, -2.0, 3.0);
  RenderOptions other_view = Options(false);
  other_view.camera.eye += Eigen::Vector3d(4.0, 3.0, -2.0);
  struct Frame {
    const RenderState* state;
    RenderOptions options;
  };
  const std::vector<Frame> frames = {{&state, Options(false)}, {&moved, Options(false)},
                                     {&state, Options(false)}, {&moved, other_view},
                                     {&moved, Options(true)},  {&moved, other_view},
                                     {&state, Options(false)}};
  Renderer kept(e4.model);
  std::string error;
  for (size_t i = 0; i < frames.size(); ++i) {
    Image image, fresh_image;
    ASSERT_TRUE(kept.Render(*frames[i].state, frames[i].options, image, error)) << error;
    Renderer fresh(e4.model);
    ASSERT_TRUE(fresh.Render(*frames[i].state, frames[i].options, fresh_image, error)) << error;
    EXPECT_TRUE(image.rgb == fresh_image.rgb) << "frame " << i;
  }
  // The frames differ among themselves, so that the comparisons above can fail.
  Image a, b, c;
  ASSERT_TRUE(kept.Render(state, Options(false), a, error)) << error;
  ASSERT_TRUE(kept.Render(moved, Options(false), b, error)) << error;
  ASSERT_TRUE(kept.Render(moved, other_view, c, error)) << error;
  EXPECT_FALSE(a.rgb == b.rgb);
  EXPECT_FALSE(b.rgb == c.rgb);
}

}  // namespace
}  // namespace liftplan
