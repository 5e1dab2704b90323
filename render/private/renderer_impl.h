// Internals of the renderer, shared by its passes and private to liftplan_render (no other
// library's include view holds render/private): the drawables built from the model, the GL
// objects, one frame's view and sun, and the passes a frame is drawn in, in their order:
//   scene_pass.cpp  the items to draw: vessel, bodies, sheaves, ropes; the sun's projection
//   draw_pass.cpp   shadow map, sky, water and items, the halo of highlights, markers
//   label_pass.cpp  tags, the label panel and the axes note
//   renderer.cpp    framing, the order of the passes, resolve and read-back
//   gl_objects.cpp  shaders, meshes, textures and framebuffers on the GPU
#pragma once

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "render/mesh.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "render/text.h"

namespace liftplan {
namespace render_detail {

// Colours, 0..1.
inline const Eigen::Vector3f kCraneColour(0.95f, 0.71f, 0.10f);
inline const Eigen::Vector3f kHookColour(0.26f, 0.27f, 0.30f);
inline const Eigen::Vector3f kLoadColour(0.22f, 0.47f, 0.78f);
inline const Eigen::Vector3f kRiggingColour(0.93f, 0.46f, 0.10f);
inline const Eigen::Vector3f kSheaveColour(0.30f, 0.31f, 0.33f);
inline const Eigen::Vector3f kRopeColour(0.08f, 0.08f, 0.09f);
inline const Eigen::Vector3f kSlingColour(0.05f, 0.55f, 0.22f);
inline const Eigen::Vector3f kTuggerColour(0.28f, 0.20f, 0.45f);
inline const Eigen::Vector3f kSlackColour(0.98f, 0.70f, 0.05f);
inline const Eigen::Vector3f kHighlight(0.90f, 0.06f, 0.06f);
inline const Eigen::Vector3f kHullColour(0.23f, 0.28f, 0.35f);
inline const Eigen::Vector3f kDeckColour(0.56f, 0.57f, 0.56f);
inline const Eigen::Vector3f kWaterColour(0.09f, 0.25f, 0.35f);
inline const Eigen::Vector3f kSkyZenith(0.40f, 0.58f, 0.80f);
inline const Eigen::Vector3f kSkyHorizon(0.83f, 0.87f, 0.91f);

Eigen::Vector3f RoleColour(BodyRole role);
Rgb ToRgb(const Eigen::Vector3f& c);

// Unit meshes: indices into Impl::meshes.
enum UnitMesh { kUnitBox = 0, kUnitCylinder = 1, kUnitSphere = 2, kThinCylinder = 3 };

// One mesh drawn in a body frame with a local transform.
struct Drawable {
  int mesh = kUnitBox;
  Eigen::Affine3d X_BM = Eigen::Affine3d::Identity();
  bool has_colour = false;  // else the body's colour
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();
};

// Maps the unit cylinder (radius 1, length 1, along z, centred) onto a cylinder of `radius`
// from a to b.
Eigen::Affine3d CylinderBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
Eigen::Affine3d CylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                              double radius, double length);
Eigen::Affine3d ToAffine(const Pose& X);
inline Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  std::vector<TriangleMesh::Part> parts;
};

struct Framebuffers {
  int width = 0, height = 0, samples = 0;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;
  GLuint mask_fbo = 0, mask_texture = 0, mask_depth = 0;
  // The backdrop (single sample only): colour and depth after the sky and the water of a frame
  // without shadows, kept for the next frame with the same view (MainPass).
  GLuint backdrop_fbo = 0, backdrop_colour = 0, backdrop_depth = 0;
  bool backdrop_valid = false;
  Camera backdrop_camera;
  double backdrop_water_z = 0.0;
};

// Hull and deck of a box hull, in the vessel frame.
void HullDrawables(const Vessel& v, std::vector<Drawable>& out);

// Panel layout, shared by the framing (which leaves room for it) and the overlay.
constexpr float kPanelPad = 12.0f, kPanelLine = 22.0f, kPanelTitle = 30.0f;

// The label lines wrapped at ", " to at most `max_w` px.
std::vector<std::string> WrapLines(const FontAtlas& font, const std::vector<std::string>& lines,
                                   float max_w);
inline float PanelMaxWidth(int width) { return std::max(240.0f, 0.6f * width - 2.0f * kPanelPad); }

// Everything drawn, as (world transform, mesh, colour, highlighted, casts a shadow).
struct Item {
  Eigen::Affine3d X_WM;
  int mesh;
  Eigen::Vector3f colour;
  bool use_part_colours;
  bool highlight;
  float specular;
  bool casts_shadow;
};

// One frame's view, shared by its passes.
struct Frame {
  int width = 0, height = 0;  // px
  Camera camera;
  Eigen::Matrix4d view_proj;        // camera projection * view, world frame
  Eigen::Affine3d X_WV;             // the vessel in the level world frame
  double water_z = 0.0;             // world z of the still water, m
  Eigen::Vector3d sun;              // unit vector towards the sun, world frame
  Eigen::Matrix4f light_view_proj;  // the shadow map's projection * view
};

}  // namespace render_detail

struct Renderer::Impl {
  using Drawable = render_detail::Drawable;
  using GpuMesh = render_detail::GpuMesh;
  using Framebuffers = render_detail::Framebuffers;
  // CPU side, built in the constructor.
  std::vector<TriangleMesh> meshes;  // unit meshes, then one per mesh file
  std::vector<std::vector<Drawable>> body_drawables;
  std::vector<std::vector<Drawable>> body_sheaves;
  std::vector<Eigen::Vector3d> body_lo, body_hi;  // local bounds
  std::vector<Drawable> vessel_drawables;
  std::string load_error;

  // GL side, made on the first Render.
  std::unique_ptr<OffscreenContext> context;
  bool gl_ready = false;
  std::vector<GpuMesh> gpu_meshes;
  // lit_unshadowed: the lit program without the shadow map, for frames drawn without shadows.
  GLuint lit = 0, lit_unshadowed = 0, depth = 0, mask = 0, sky = 0, overlay = 0, marker = 0,
         halo = 0;
  GLuint empty_vao = 0;
  GLuint overlay_vao = 0, overlay_vbo = 0;
  GLuint marker_vao = 0, marker_vbo = 0;
  GLuint shadow_fbo = 0, shadow_texture = 0;
  int shadow_size = 2048;
  Framebuffers fb;
  FontAtlas font, bold;
  GLuint font_texture = 0, bold_texture = 0;

  bool InitGl(int width, int height, std::string& error);
  bool EnsureFramebuffers(int width, int height, int samples, std::string& error);
  void Upload(const TriangleMesh& m, GpuMesh& g);
  GLuint UploadAtlas(const FontAtlas& f);
};

namespace render_detail {

// scene_pass.cpp: the vessel's and the bodies' drawables placed in the world, then the ropes as
// thin cylinders at least ~2 px wide, parallel parts spread across their last sheave.
std::vector<Item> SceneItems(const SceneModel& model, const Renderer::Impl& I,
                             const RenderState& state, const Frame& frame);
void AddRopeItems(const SceneModel& model, const RenderState& state, const Frame& frame,
                  std::vector<Item>& items);
// The sun's orthographic view of the world-frame box lo..hi (the working area down to the
// water), widened to take in the deck around it where shadows fall.
Eigen::Matrix4d SunViewProjection(const Eigen::Vector3d& sun, Eigen::Vector3d lo,
                                  Eigen::Vector3d hi);

// draw_pass.cpp, in this order.
void ShadowPass(const Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame);
// Without shadows the sky and the water depend on the view alone: the main pass keeps them
// (Framebuffers' backdrop) and copies them back for the next frame with the same view.
void MainPass(Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame,
              const RenderOptions& options);
void HighlightPass(const Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame);
void MarkerPass(const Renderer::Impl& I, const std::vector<Eigen::Vector3d>& markers_V,
                const Frame& frame);

// label_pass.cpp: tags next to bodies, the label panel, the axes note.
void LabelPass(const Renderer::Impl& I, const RenderState& state, const RenderOptions& options,
               const Frame& frame);

}  // namespace render_detail
}  // namespace liftplan
