// The renderer's frame: the model's drawables (built once), the framing of the working area,
// and the passes of a frame in their order (render/private/renderer_impl.h lists them).
#include "render/renderer.h"

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "render/private/renderer_impl.h"

namespace liftplan {

using render_detail::CylinderAlong;
using render_detail::Drawable;
using render_detail::HullDrawables;
using render_detail::kPanelLine;
using render_detail::kPanelPad;
using render_detail::kPanelTitle;
using render_detail::kSheaveColour;
using render_detail::kUnitBox;
using render_detail::kUnitCylinder;
using render_detail::kUnitSphere;
using render_detail::PanelMaxWidth;
using render_detail::WrapLines;

namespace {

// Resolves the multisampled framebuffer and reads it back into `image`, top row first.
bool ReadBack(const Renderer::Impl& I, int W, int H, Image& image, std::string& error) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, I.fb.msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, I.fb.resolve_fbo);
  glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, I.fb.resolve_fbo);
  std::vector<unsigned char> rgba(static_cast<size_t>(W) * H * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum gl_error = glGetError();
  if (gl_error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", gl_error);
    error = std::string("OpenGL error ") + code + " while rendering";
    return false;
  }
  // OpenGL rows are bottom-up; the image is top-down.
  image.width = W;
  image.height = H;
  image.rgb.resize(static_cast<size_t>(W) * H * 3);
  for (int y = 0; y < H; ++y) {
    const unsigned char* src = &rgba[static_cast<size_t>(H - 1 - y) * W * 4];
    unsigned char* dst = &image.rgb[static_cast<size_t>(y) * W * 3];
    for (int x = 0; x < W; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return true;
}

}  // namespace

Rgb BodyColour(BodyRole role) { return render_detail::ToRgb(render_detail::RoleColour(role)); }
Rgb HighlightColour() { return render_detail::ToRgb(render_detail::kHighlight); }

Renderer::Renderer(const SceneModel& model) : model_(model), impl_(new Impl) {
  Impl& I = *impl_;
  std::string font_error;
  if (!I.font.Load(kDefaultFontFile, 17.0f, font_error) ||
      !I.bold.Load(kDefaultBoldFontFile, 21.0f, font_error)) {
    I.load_error = font_error;
  }
  I.meshes.push_back(BoxMesh(Eigen::Vector3f::Ones()));
  I.meshes.push_back(CylinderMesh(1.0f, 1.0f, 40));
  I.meshes.push_back(SphereMesh(1.0f, 32));
  I.meshes.push_back(CylinderMesh(1.0f, 1.0f, 8));
  std::map<std::string, int> files;
  const auto file_mesh = [&](const std::string& path) {
    auto it = files.find(path);
    if (it != files.end()) return it->second;
    TriangleMesh m;
    std::string error;
    int index = -1;
    if (LoadMeshFile(path, m, error)) {
      index = static_cast<int>(I.meshes.size());
      I.meshes.push_back(std::move(m));
    } else if (I.load_error.empty()) {
      I.load_error = error;
    }
    files[path] = index;
    return index;
  };
  const auto add_mesh = [&](int index, std::vector<Drawable>& out) {
    Drawable d;
    d.mesh = index;
    out.push_back(d);
  };

  // Vessel.
  if (!model.vessel.mesh.empty()) {
    const int m = file_mesh(model.vessel.mesh);
    if (m >= 0) add_mesh(m, I.vessel_drawables);
  } else {
    HullDrawables(model.vessel, I.vessel_drawables);
  }

  // Bodies.
  const size_t n = model.bodies.size();
  I.body_drawables.resize(n);
  I.body_sheaves.resize(n);
  I.body_lo.assign(n, Eigen::Vector3d::Constant(-0.5));
  I.body_hi.assign(n, Eigen::Vector3d::Constant(0.5));
  for (size_t b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    std::vector<Drawable>& out = I.body_drawables[b];
    const int m = body.mesh.empty() ? -1 : file_mesh(body.mesh);
    if (m >= 0) {
      add_mesh(m, out);
    } else {
      const Shape& s = body.shape;
      Drawable d;
      switch (s.kind) {
        case Shape::Kind::kBox:
          d.mesh = kUnitBox;
          d.X_BM = Eigen::Translation3d(s.center) * Eigen::Scaling(s.size);
          out.push_back(d);
          break;
        case Shape::Kind::kCylinder:
          d.mesh = kUnitCylinder;
          d.X_BM = CylinderAlong(s.center, Eigen::Vector3d::Unit(s.axis), s.radius, s.length);
          out.push_back(d);
          break;
        case Shape::Kind::kSphere:
          d.mesh = kUnitSphere;
          d.X_BM = Eigen::Translation3d(s.center) * Eigen::Scaling(s.radius);
          out.push_back(d);
          break;
        case Shape::Kind::kNone:
          // Nothing to draw from: a small sphere at the COG keeps the body visible.
          d.mesh = kUnitSphere;
          d.X_BM = Eigen::Translation3d(body.cog_B) * Eigen::Scaling(0.5);
          out.push_back(d);
          break;
      }
    }
    for (const Sheave& sh : body.sheaves) {
      Drawable d;
      d.mesh = kUnitCylinder;
      const double r = 0.5 * sh.diameter * 1.08;
      d.X_BM = CylinderAlong(sh.p_B, sh.axis_B, r, std::max(0.08, 0.18 * sh.diameter));
      d.has_colour = true;
      d.colour = kSheaveColour;
      I.body_sheaves[b].push_back(d);
    }
    // Local bounds of everything drawn for the body.
    bool first = true;
    for (const std::vector<Drawable>* list : {&I.body_drawables[b], &I.body_sheaves[b]}) {
      for (const Drawable& d : *list) {
        Eigen::Vector3f lo, hi;
        if (!I.meshes[d.mesh].Bounds(lo, hi)) continue;
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d p_M((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                    (c & 4) ? hi.z() : lo.z());
          const Eigen::Vector3d p_B = d.X_BM * p_M;
          I.body_lo[b] = first ? p_B : I.body_lo[b].cwiseMin(p_B);
          I.body_hi[b] = first ? p_B : I.body_hi[b].cwiseMax(p_B);
          first = false;
        }
      }
    }
  }
}

Pose Renderer::WorldFromVessel() const {
  Pose X;
  X.R = VesselAttitude(model_.vessel.heel, model_.vessel.trim);
  return X;
}

double Renderer::WaterLevel(const RenderOptions& options) const {
  if (std::isfinite(options.water_level)) return options.water_level;
  const Vessel& v = model_.vessel;
  if (v.hull_size.minCoeff() <= 0.0) return v.deck_height - 5.0;
  const double bottom = v.hull_center.z() - 0.5 * v.hull_size.z();
  const double top = v.hull_center.z() + 0.5 * v.hull_size.z();
  const double margin = 0.1 * v.hull_size.z();
  if (bottom + margin < 0.0 && 0.0 < top - margin) return 0.0;
  return v.hull_center.z();
}

void Renderer::WorkingArea(const RenderState& state, Eigen::Vector3d& lo,
                           Eigen::Vector3d& hi) const {
  const Pose X_WV = WorldFromVessel();
  bool first = true;
  const auto add = [&](const Eigen::Vector3d& p_V) {
    const Eigen::Vector3d p = X_WV.Apply(p_V);
    lo = first ? p : lo.cwiseMin(p);
    hi = first ? p : hi.cwiseMax(p);
    first = false;
  };
  for (size_t b = 0; b < model_.bodies.size() && b < state.poses.size(); ++b) {
    const Eigen::Vector3d& l = impl_->body_lo[b];
    const Eigen::Vector3d& h = impl_->body_hi[b];
    for (int c = 0; c < 8; ++c) {
      add(state.poses[b].Apply(Eigen::Vector3d((c & 1) ? h.x() : l.x(), (c & 2) ? h.y() : l.y(),
                                               (c & 4) ? h.z() : l.z())));
    }
  }
  for (const RenderState::RopeLine& r : state.ropes) {
    if (!r.active) continue;
    for (const RopeSpan& s : r.spans) {
      add(s.p_a);
      add(s.p_b);
    }
  }
  if (first) {
    lo = Eigen::Vector3d::Constant(-10.0);
    hi = Eigen::Vector3d::Constant(10.0);
  }
}

Camera Renderer::AutoCamera(const RenderState& state, const RenderOptions& options) const {
  const Pose X_WV = WorldFromVessel();
  const bool have_poses = state.poses.size() == model_.bodies.size();
  // The points to frame: the corners of every body's drawing bounds and the rope span ends.
  const auto corners = [&](size_t b, std::vector<Eigen::Vector3d>& out) {
    const Eigen::Vector3d& l = impl_->body_lo[b];
    const Eigen::Vector3d& h = impl_->body_hi[b];
    for (int c = 0; c < 8; ++c) {
      out.push_back(X_WV.Apply(state.poses[b].Apply(Eigen::Vector3d(
          (c & 1) ? h.x() : l.x(), (c & 2) ? h.y() : l.y(), (c & 4) ? h.z() : l.z()))));
    }
  };
  std::vector<Eigen::Vector3d> points;
  if (have_poses) {
    for (size_t b = 0; b < model_.bodies.size(); ++b) corners(b, points);
  }
  for (const RenderState::RopeLine& r : state.ropes) {
    if (!r.active) continue;
    for (const RopeSpan& s : r.spans) {
      points.push_back(X_WV.Apply(s.p_a));
      points.push_back(X_WV.Apply(s.p_b));
    }
  }
  if (points.empty()) points = {Eigen::Vector3d::Constant(-10.0), Eigen::Vector3d::Constant(10.0)};

  Eigen::Vector3d hook_dir = Eigen::Vector3d::UnitX();
  for (const Crane& crane : model_.cranes) {
    if (crane.hooks.empty() || !have_poses) continue;
    const Eigen::Vector3d p_hook = X_WV.Apply(state.poses[crane.hooks[0]].p);
    hook_dir = p_hook - X_WV.Apply(crane.base);
    if (options.preset == CameraPreset::kAlongHook) {
      // The hook and what hangs at or below it, and a little of the rope above.
      points.clear();
      for (size_t b = 0; b < model_.bodies.size(); ++b) {
        if (X_WV.Apply(state.poses[b].p).z() > p_hook.z() + 1.0) continue;
        corners(b, points);
      }
      Eigen::Vector3d lo = p_hook, hi = p_hook;
      for (const Eigen::Vector3d& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      points.push_back(p_hook + Eigen::Vector3d(0, 0, 0.25 * std::max(5.0, (hi - lo).norm())));
    }
    break;
  }
  Eigen::Vector3d view, up;
  PresetAxes(options.preset, hook_dir, view, up);
  double top = 0.0;
  if (options.labels && (!state.title.empty() || !state.lines.empty())) {
    const size_t n = WrapLines(impl_->font, state.lines, PanelMaxWidth(options.width)).size();
    top = (10.0 + 1.5 * kPanelPad + kPanelTitle + kPanelLine * n) / options.height;
  }
  const double aspect = static_cast<double>(options.width) / options.height;
  return FramePoints(points, view, up, 0.62, aspect, 0.05, top);
}

bool Renderer::Render(const RenderState& state, const RenderOptions& options, Image& image,
                      std::string& error) {
  Impl& I = *impl_;
  if (!I.load_error.empty()) {
    error = I.load_error;
    return false;
  }
  const int W = options.width, H = options.height;
  if (W < 16 || H < 16 || W > 8192 || H > 8192) {
    error =
        "image size " + std::to_string(W) + " x " + std::to_string(H) + " is outside 16..8192 px";
    return false;
  }
  if (state.poses.size() != model_.bodies.size()) {
    error = "the render state has " + std::to_string(state.poses.size()) + " poses for " +
            std::to_string(model_.bodies.size()) + " bodies";
    return false;
  }
  if (!I.gl_ready) {
    if (!I.InitGl(W, H, error)) return false;
  } else if (!I.context->MakeCurrent(W, H)) {
    error = "OSMesa could not make its context current";
    return false;
  }
  if (!I.EnsureFramebuffers(W, H, options.samples, error)) return false;

  render_detail::Frame frame;
  frame.width = W;
  frame.height = H;
  const double aspect = static_cast<double>(W) / H;
  frame.camera = options.fixed_camera ? options.camera : AutoCamera(state, options);
  frame.view_proj = frame.camera.Projection(aspect) * frame.camera.View();
  frame.X_WV = render_detail::ToAffine(WorldFromVessel());
  frame.water_z = WaterLevel(options);

  std::vector<render_detail::Item> items = render_detail::SceneItems(model_, I, state, frame);
  render_detail::AddRopeItems(model_, state, frame, items);

  // The sun: from aft, starboard and high up; shadow map over the working area.
  frame.sun = Eigen::Vector3d(-0.45, -0.62, 0.85).normalized();
  Eigen::Vector3d lo, hi;
  WorkingArea(state, lo, hi);
  lo.z() = std::min(lo.z(), frame.water_z);
  frame.light_view_proj =
      render_detail::ToFloat(render_detail::SunViewProjection(frame.sun, lo, hi));

  if (options.shadows) render_detail::ShadowPass(I, items, frame);
  render_detail::MainPass(I, items, frame, options);
  render_detail::HighlightPass(I, items, frame);
  glDisable(GL_DEPTH_TEST);
  render_detail::MarkerPass(I, options.markers, frame);
  if (options.labels) render_detail::LabelPass(I, state, options, frame);
  return ReadBack(I, W, H, image, error);
}

}  // namespace liftplan
