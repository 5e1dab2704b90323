// The drawing passes of a frame, in their order: the sun's shadow map, then into the
// multisampled framebuffer the sky, the water and every item lit, the halo around highlighted
// items, and the markers on top.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/private/renderer_impl.h"

namespace liftplan::render_detail {
namespace {

void SetModelUniforms(GLuint program, const Eigen::Affine3d& X) {
  const Eigen::Matrix4f m = X.matrix().cast<float>();
  glUniformMatrix4fv(glGetUniformLocation(program, "uModel"), 1, GL_FALSE, m.data());
  const Eigen::Matrix3f n = X.linear().inverse().transpose().cast<float>();
  const GLint loc = glGetUniformLocation(program, "uNormalMat");
  if (loc >= 0) glUniformMatrix3fv(loc, 1, GL_FALSE, n.data());
}

// Every part of the mesh, with whatever colour the program has.
void DrawParts(const GpuMesh& g) {
  glBindVertexArray(g.vao);
  for (const TriangleMesh::Part& part : g.parts) {
    glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(sizeof(unsigned) * part.first));
  }
}

// The lit program's uniforms of the frame: camera, sun, ambient light, fog, shadow map.
void SetLitUniforms(const Renderer::Impl& I, GLuint lit, const Frame& frame,
                    const RenderOptions& options) {
  const double framing_distance = (frame.camera.target - frame.camera.eye).norm();
  const Eigen::Matrix4f vp_f = ToFloat(frame.view_proj);
  const Eigen::Vector3f sun_f = frame.sun.cast<float>();
  const Eigen::Vector3f eye_f = frame.camera.eye.cast<float>();
  const Eigen::Vector3f sky_ambient(0.50f, 0.55f, 0.62f);
  const Eigen::Vector3f ground_ambient(0.28f, 0.28f, 0.29f);
  glUniformMatrix4fv(glGetUniformLocation(lit, "uViewProj"), 1, GL_FALSE, vp_f.data());
  glUniformMatrix4fv(glGetUniformLocation(lit, "uLightViewProj"), 1, GL_FALSE,
                     frame.light_view_proj.data());
  glUniform3fv(glGetUniformLocation(lit, "uSunDir"), 1, sun_f.data());
  glUniform3fv(glGetUniformLocation(lit, "uEye"), 1, eye_f.data());
  glUniform3fv(glGetUniformLocation(lit, "uSkyAmbient"), 1, sky_ambient.data());
  glUniform3fv(glGetUniformLocation(lit, "uGroundAmbient"), 1, ground_ambient.data());
  glUniform3fv(glGetUniformLocation(lit, "uFogColour"), 1, kSkyHorizon.data());
  glUniform1f(glGetUniformLocation(lit, "uFogDistance"),
              static_cast<float>(std::max(200.0, 12.0 * framing_distance)));
  glUniform1i(glGetUniformLocation(lit, "uShadows"), options.shadows ? 1 : 0);
  glUniform1f(glGetUniformLocation(lit, "uShadowTexel"), 1.0f / I.shadow_size);
  glUniform1f(glGetUniformLocation(lit, "uShininess"), 40.0f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, I.shadow_texture);
  glUniform1i(glGetUniformLocation(lit, "uShadow"), 0);
}

// The pixels (x0, y0, x1, y1, GL's bottom-up rows, clamped to the frame) that hold every
// highlighted item, grown by `margin` px: the projection of the corners of each item's mesh
// bounds. False when a corner lies behind the eye, where the projection does not bound it.
bool HighlightBounds(const Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame,
                     int margin, int box[4]) {
  double lo_x = frame.width, lo_y = frame.height, hi_x = 0.0, hi_y = 0.0;
  for (const Item& it : items) {
    if (!it.highlight) continue;
    Eigen::Vector3f lo, hi;
    if (!I.meshes[it.mesh].Bounds(lo, hi)) continue;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p_M((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                (c & 4) ? hi.z() : lo.z());
      const Eigen::Vector4d q = frame.view_proj * (it.X_WM * p_M).homogeneous();
      if (!(q.w() > 1e-9)) return false;
      const double x = (0.5 * q.x() / q.w() + 0.5) * frame.width;
      const double y = (0.5 * q.y() / q.w() + 0.5) * frame.height;
      lo_x = std::min(lo_x, x);
      lo_y = std::min(lo_y, y);
      hi_x = std::max(hi_x, x);
      hi_y = std::max(hi_y, y);
    }
  }
  const auto clamp_px = [](double v, int n) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  box[0] = clamp_px(std::floor(lo_x) - margin, frame.width);
  box[1] = clamp_px(std::floor(lo_y) - margin, frame.height);
  box[2] = clamp_px(std::ceil(hi_x) + margin, frame.width);
  box[3] = clamp_px(std::ceil(hi_y) + margin, frame.height);
  return true;
}

// Whether two cameras give the same view, to the last bit.
bool SameView(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y == b.fov_y &&
         a.near_plane == b.near_plane && a.far_plane == b.far_plane && a.shift_y == b.shift_y;
}

// Colour, depth and stencil of one framebuffer of the frame's size into another of the same
// formats: an exact copy.
void CopyFramebuffer(GLuint from, GLuint to, const Frame& frame) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer(0, 0, frame.width, frame.height, 0, 0, frame.width, frame.height,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
}

}  // namespace

void ShadowPass(const Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame) {
  glBindFramebuffer(GL_FRAMEBUFFER, I.shadow_fbo);
  glViewport(0, 0, I.shadow_size, I.shadow_size);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 3.0f);
  glUseProgram(I.depth);
  glUniformMatrix4fv(glGetUniformLocation(I.depth, "uLightViewProj"), 1, GL_FALSE,
                     frame.light_view_proj.data());
  for (const Item& it : items) {
    if (!it.casts_shadow) continue;
    SetModelUniforms(I.depth, it.X_WM);
    DrawParts(I.gpu_meshes[it.mesh]);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void MainPass(Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame,
              const RenderOptions& options) {
  Framebuffers& fb = I.fb;
  // The backdrop is kept from frames without shadows (the water then receives none).
  const bool keep = !options.shadows && fb.backdrop_fbo != 0;
  const bool kept = keep && fb.backdrop_valid && SameView(fb.backdrop_camera, frame.camera) &&
                    fb.backdrop_water_z == frame.water_z;
  if (kept) CopyFramebuffer(fb.backdrop_fbo, fb.msaa_fbo, frame);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.msaa_fbo);
  glViewport(0, 0, frame.width, frame.height);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  if (!kept) {
    glClearColor(kSkyHorizon.x(), kSkyHorizon.y(), kSkyHorizon.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // Sky: one triangle over the screen, the view ray's elevation blending horizon to zenith.
    glDisable(GL_DEPTH_TEST);
    glUseProgram(I.sky);
    const Eigen::Matrix4f inv_vp = ToFloat(frame.view_proj.inverse());
    glUniformMatrix4fv(glGetUniformLocation(I.sky, "uInvViewProj"), 1, GL_FALSE, inv_vp.data());
    glUniform3fv(glGetUniformLocation(I.sky, "uZenith"), 1, kSkyZenith.data());
    glUniform3fv(glGetUniformLocation(I.sky, "uHorizon"), 1, kSkyHorizon.data());
    glBindVertexArray(I.empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const GLuint lit = options.shadows ? I.lit : I.lit_unshadowed;
  glUseProgram(lit);
  SetLitUniforms(I, lit, frame, options);
  const GLint colour_loc = glGetUniformLocation(lit, "uColour");
  const GLint spec_loc = glGetUniformLocation(lit, "uSpecular");

  const auto draw_item = [&](const Item& it) {
    SetModelUniforms(lit, it.X_WM);
    glUniform1f(spec_loc, it.specular);
    const GpuMesh& g = I.gpu_meshes[it.mesh];
    glBindVertexArray(g.vao);
    for (const TriangleMesh::Part& part : g.parts) {
      const Eigen::Vector3f c = it.use_part_colours && part.has_colour ? part.colour : it.colour;
      glUniform3fv(colour_loc, 1, c.data());
      glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(sizeof(unsigned) * part.first));
    }
  };
  // Water: a square of 60 km under the camera target.
  if (!kept) {
    const Eigen::Vector3d& target = frame.camera.target;
    Item water{Eigen::Translation3d(target.x(), target.y(), frame.water_z - 0.025) *
                   Eigen::Scaling(Eigen::Vector3d(60000.0, 60000.0, 0.05)),
               kUnitBox,
               kWaterColour,
               false,
               false,
               0.35f,
               false};
    glUniform1f(glGetUniformLocation(lit, "uShininess"), 120.0f);
    draw_item(water);
    glUniform1f(glGetUniformLocation(lit, "uShininess"), 40.0f);
    if (keep) {
      CopyFramebuffer(fb.msaa_fbo, fb.backdrop_fbo, frame);
      glBindFramebuffer(GL_FRAMEBUFFER, fb.msaa_fbo);
      fb.backdrop_valid = true;
      fb.backdrop_camera = frame.camera;
      fb.backdrop_water_z = frame.water_z;
    }
  }
  for (const Item& it : items) draw_item(it);
}

void HighlightPass(const Renderer::Impl& I, const std::vector<Item>& items, const Frame& frame) {
  bool any_highlight = false;
  for (const Item& it : items) any_highlight = any_highlight || it.highlight;
  if (!any_highlight) return;
  // A mask of the highlighted items, then the pixels near it.
  glBindFramebuffer(GL_FRAMEBUFFER, I.fb.mask_fbo);
  glViewport(0, 0, frame.width, frame.height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  // The mask program is the depth program's vertex stage with the camera's matrix.
  const Eigen::Matrix4f vp_f = ToFloat(frame.view_proj);
  glUseProgram(I.mask);
  glUniformMatrix4fv(glGetUniformLocation(I.mask, "uLightViewProj"), 1, GL_FALSE, vp_f.data());
  for (const Item& it : items) {
    if (!it.highlight) continue;
    SetModelUniforms(I.mask, it.X_WM);
    DrawParts(I.gpu_meshes[it.mesh]);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, I.fb.msaa_fbo);
  glUseProgram(I.halo);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, I.fb.mask_texture);
  glUniform1i(glGetUniformLocation(I.halo, "uMask"), 0);
  glUniform3fv(glGetUniformLocation(I.halo, "uColour"), 1, kHighlight.data());
  glBindVertexArray(I.empty_vao);
  // The halo's pixels lie within 3 px of the mask; the shader discards every other one. So it
  // runs only over the mask's bounds on the screen, grown by that much (37 mask reads a pixel).
  int box[4];
  if (HighlightBounds(I, items, frame, 3 + 1, box)) {
    if (box[2] <= box[0] || box[3] <= box[1]) return;  // no highlighted item on the screen
    glEnable(GL_SCISSOR_TEST);
    glScissor(box[0], box[1], box[2] - box[0], box[3] - box[1]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
  } else {
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
}

void MarkerPass(const Renderer::Impl& I, const std::vector<Eigen::Vector3d>& markers_V,
                const Frame& frame) {
  if (markers_V.empty()) return;
  std::vector<float> points;
  for (const Eigen::Vector3d& p : markers_V) {
    const Eigen::Vector3d q = frame.X_WV * p;
    points.insert(points.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                                 static_cast<float>(q.z())});
  }
  const Eigen::Matrix4f vp_f = ToFloat(frame.view_proj);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(I.marker);
  glUniformMatrix4fv(glGetUniformLocation(I.marker, "uViewProj"), 1, GL_FALSE, vp_f.data());
  glUniform3f(glGetUniformLocation(I.marker, "uColour"), kMarkerColour.r / 255.0f,
              kMarkerColour.g / 255.0f, kMarkerColour.b / 255.0f);
  glBindVertexArray(I.marker_vao);
  glBindBuffer(GL_ARRAY_BUFFER, I.marker_vbo);
  glBufferData(GL_ARRAY_BUFFER, points.size() * sizeof(float), points.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(markers_V.size()));
}

}  // namespace liftplan::render_detail
