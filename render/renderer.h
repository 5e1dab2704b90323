// Snapshots of a scene's state: OpenGL 3.3 core through OSMesa (headless), shaded bodies,
// sheaves, ropes along their actual spans, the hull, the water, a shadow-casting sun, labels.
// The renderer reads the model and a RenderState and never changes either.
//
// Frames: the model's poses are in the vessel frame V. Images are drawn in the level world frame
// W: the vessel heeled and trimmed about its origin (R_WV = VesselAttitude(heel, trim)), the
// water plane horizontal. Cameras are given in W.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"
#include "engine/model/rope_path.h"
#include "engine/statics/scene_state.h"
#include "engine/statics/statics.h"
#include "render/camera.h"
#include "render/png.h"

namespace liftplan {

// What to draw: plain data, built from a StaticsResult (or, later, a dynamics state).
struct RenderState {
  struct RopeLine {
    bool active = true;
    bool slack = false;
    std::vector<RopeSpan> spans;  // vessel frame; multiplicity = parts running in parallel
  };
  // A short text drawn next to a body (a hook's load).
  struct Tag {
    int body = -1;
    std::string text;
  };
  std::vector<Pose> poses;           // per body, X_VB
  std::vector<RopeLine> ropes;       // per rope of the model
  std::vector<bool> body_highlight;  // per body: drawn red with an outline (a failed check)
  std::vector<bool> rope_highlight;  // per rope
  std::string title;                 // first label line (scene and step)
  std::vector<std::string> lines;    // further label lines
  std::vector<Tag> tags;
};

// The state of a statics result: poses, the spans each rope runs along over the sheaves it
// touches, no highlights, and labels: `title`, then each hook's load (engine/statics/hook_load.h,
// in tonnes) and the rope utilisation (line tension over MBL) of every rope that has an MBL.
RenderState MakeRenderState(const SceneModel& model, const StaticsResult& statics,
                            const std::string& title);
// The same of any scene state: a statics equilibrium's (as above) or an instant of the time
// domain (planner/run/simulate.h, SampleWorld).
RenderState MakeRenderState(const SceneModel& model, const SceneState& state,
                            const std::string& title);

struct RenderOptions {
  int width = 1280;  // px
  int height = 720;
  CameraPreset preset = CameraPreset::kIsometric;
  bool fixed_camera = false;  // true: use `camera` as given; false: frame the working area
  Camera camera;
  bool labels = true;   // the text panel and the tags
  bool shadows = true;  // shadow map of the sun
  // Multisampling (1: none). 4x costs about 100 ms more a 1280x720 frame on llvmpipe (2 cores).
  int samples = 1;
  // z of the still water in the vessel frame at the vessel origin, m. NaN: 0 when the origin lies
  // inside the hull's depth (not at its keel or deck), else the hull's mid-depth.
  double water_level = std::numeric_limits<double>::quiet_NaN();
  // Points (vessel frame) drawn on top as 7 px squares of kMarkerColour, e.g. for tests.
  std::vector<Eigen::Vector3d> markers;
};

// Colours (RGB 0..255) that the images use, for tests and legends.
struct Rgb {
  unsigned char r, g, b;
};
inline constexpr Rgb kMarkerColour = {255, 0, 255};
Rgb BodyColour(BodyRole role);  // the unlit base colour of a body of this role
Rgb HighlightColour();

class Renderer {
 public:
  // Keeps a reference to `model`, which must outlive the renderer.
  explicit Renderer(const SceneModel& model);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `state` into `image` (options.width x options.height). The first call creates the
  // OSMesa context and loads the meshes and the font. On failure returns false and says why.
  bool Render(const RenderState& state, const RenderOptions& options, Image& image,
              std::string& error);

  // X_WV: the vessel in the level world frame.
  Pose WorldFromVessel() const;
  // The water level (world z) that `options` gives.
  double WaterLevel(const RenderOptions& options) const;
  // The camera that options.preset frames the working area with (bodies and ropes, not the
  // hull), leaving room at the top for the label panel when options.labels is set.
  Camera AutoCamera(const RenderState& state, const RenderOptions& options) const;
  // World-frame bounds of the working area.
  void WorkingArea(const RenderState& state, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

  // The GPU side and the drawables; defined in render/private, where the passes that draw a
  // frame take it. Opaque everywhere else.
  struct Impl;

 private:
  const SceneModel& model_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liftplan
