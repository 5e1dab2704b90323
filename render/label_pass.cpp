// The labels of a frame, drawn over the image in pixels: tags next to bodies (moved down past
// what is drawn before them, with a leader to the body), the label panel at the top left (the
// title, then the lines wrapped at ", ") and the axes note at the bottom left.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/private/renderer_impl.h"

namespace liftplan::render_detail {
namespace {

// The overlay program bound, with its uniforms set for a viewport of width x height px.
class Overlay {
 public:
  Overlay(const Renderer::Impl& I, int width, int height) : I_(I) {
    glUseProgram(I.overlay);
    glUniform2f(glGetUniformLocation(I.overlay, "uViewport"), static_cast<float>(width),
                static_cast<float>(height));
    glUniform1i(glGetUniformLocation(I.overlay, "uAtlas"), 0);
    colour_ = glGetUniformLocation(I.overlay, "uColour");
    textured_ = glGetUniformLocation(I.overlay, "uTextured");
    glBindVertexArray(I.overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.overlay_vbo);
  }

  // Untextured triangles, 4 floats a vertex (x, y, 0, 0).
  void Triangles(const float* v, size_t floats, float r, float g, float b, float a) const {
    glUniform1i(textured_, 0);
    glUniform4f(colour_, r, g, b, a);
    glBufferData(GL_ARRAY_BUFFER, floats * sizeof(float), v, GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(floats / 4));
  }

  void Rect(float x0, float y0, float x1, float y1, float r, float g, float b, float a) const {
    const float v[] = {x0, y0, 0, 0, x1, y0, 0, 0, x1, y1, 0, 0,
                       x0, y0, 0, 0, x1, y1, 0, 0, x0, y1, 0, 0};
    Triangles(v, 24, r, g, b, a);
  }

  // `s` in the regular (bold: false) or bold font, its baseline starting at x, y.
  void Text(bool bold, const std::string& s, float x, float y, float r, float g, float b) const {
    const FontAtlas& f = bold ? I_.bold : I_.font;
    std::vector<GlyphQuad> quads;
    f.Layout(s, std::round(x), std::round(y), quads);
    std::vector<float> v;
    for (const GlyphQuad& q : quads) {
      v.insert(v.end(), {q.x0, q.y0, q.s0, q.t0, q.x1, q.y0, q.s1, q.t0, q.x1, q.y1, q.s1, q.t1,
                         q.x0, q.y0, q.s0, q.t0, q.x1, q.y1, q.s1, q.t1, q.x0, q.y1, q.s0, q.t1});
    }
    if (v.empty()) return;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, bold ? I_.bold_texture : I_.font_texture);
    glUniform1i(textured_, 1);
    glUniform4f(colour_, r, g, b, 1.0f);
    glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 4));
  }

 private:
  const Renderer::Impl& I_;
  GLint colour_ = -1, textured_ = -1;
};

// Tags next to bodies, moved down past anything drawn before them (`taken`: x0, y0, x1, y1 of
// each), which they are added to.
void DrawTags(const Renderer::Impl& I, const Overlay& overlay, const RenderState& state,
              const Frame& frame, std::vector<Eigen::Vector4f>& taken) {
  const int W = frame.width, H = frame.height;
  for (const RenderState::Tag& tag : state.tags) {
    if (tag.body < 0 || tag.body >= static_cast<int>(state.poses.size())) continue;
    Eigen::Vector2d px;
    if (!frame.camera.Project(frame.X_WV * state.poses[tag.body].p, W, H, px)) continue;
    const float tw = I.font.Width(tag.text) + 12.0f, th = 24.0f;
    const float ax = static_cast<float>(px.x()), ay = static_cast<float>(px.y());
    float x0 = ax + 24.0f, y0 = ay - 0.5f * th - 16.0f;
    for (int pass = 0; pass < 32; ++pass) {
      bool clash = false;
      for (const Eigen::Vector4f& t : taken) {
        if (x0 < t[2] && x0 + tw > t[0] && y0 < t[3] && y0 + th > t[1]) {
          y0 = t[3] + 3.0f;
          clash = true;
        }
      }
      if (!clash) break;
    }
    if (x0 + tw > W || y0 + th > H || x0 < 0 || y0 < 0) continue;
    taken.emplace_back(x0, y0, x0 + tw, y0 + th);
    // Leader: from the body to the tag's left edge.
    const Eigen::Vector2f a(ax, ay), b(x0, y0 + 0.5f * th);
    const Eigen::Vector2f d = (b - a).normalized();
    const Eigen::Vector2f n(-d.y(), d.x());
    const float lw = 0.8f;
    const float v[] = {
        a.x() + n.x() * lw, a.y() + n.y() * lw, 0, 0, b.x() + n.x() * lw, b.y() + n.y() * lw, 0, 0,
        b.x() - n.x() * lw, b.y() - n.y() * lw, 0, 0, a.x() + n.x() * lw, a.y() + n.y() * lw, 0, 0,
        b.x() - n.x() * lw, b.y() - n.y() * lw, 0, 0, a.x() - n.x() * lw, a.y() - n.y() * lw, 0, 0};
    overlay.Triangles(v, 24, 0.1f, 0.1f, 0.12f, 0.9f);
    overlay.Rect(x0, y0, x0 + tw, y0 + th, 1.0f, 1.0f, 1.0f, 0.88f);
    overlay.Rect(x0, y0, x0 + 3.0f, y0 + th, kHookColour.x(), kHookColour.y(), kHookColour.z(),
                 1.0f);
    overlay.Text(false, tag.text, x0 + 8.0f, y0 + 18.0f, 0.08f, 0.08f, 0.1f);
  }
}

}  // namespace

std::vector<std::string> WrapLines(const FontAtlas& font, const std::vector<std::string>& lines,
                                   float max_w) {
  std::vector<std::string> wrapped;
  for (const std::string& l : lines) {
    std::string rest = l;
    while (font.Width(rest) > max_w) {
      size_t cut = std::string::npos;
      for (size_t at = rest.find(", "); at != std::string::npos; at = rest.find(", ", at + 1)) {
        if (font.Width(rest.substr(0, at + 1)) > max_w) break;
        cut = at;
      }
      if (cut == std::string::npos) break;
      wrapped.push_back(rest.substr(0, cut + 1));
      rest = "    " + rest.substr(cut + 2);
    }
    wrapped.push_back(rest);
  }
  return wrapped;
}

void LabelPass(const Renderer::Impl& I, const RenderState& state, const RenderOptions& options,
               const Frame& frame) {
  const int W = frame.width, H = frame.height;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const Overlay overlay(I, W, H);

  // The panel: the title, then the lines wrapped at ", " to at most ~60 % of the width.
  const float pad = kPanelPad, line_h = kPanelLine, title_h = kPanelTitle;
  const std::vector<std::string> wrapped = WrapLines(I.font, state.lines, PanelMaxWidth(W));
  float width = I.bold.Width(state.title);
  for (const std::string& l : wrapped) width = std::max(width, I.font.Width(l));
  const float panel_w = std::min(static_cast<float>(W) - 20.0f, width + 2.0f * pad);
  const float panel_h = pad + title_h + line_h * wrapped.size() + 0.5f * pad;
  std::vector<Eigen::Vector4f> taken;  // x0, y0, x1, y1 of what is drawn
  if (!state.title.empty() || !wrapped.empty()) {
    taken.emplace_back(10.0f, 10.0f, 10.0f + panel_w, 10.0f + panel_h);
  }

  DrawTags(I, overlay, state, frame, taken);

  if (!taken.empty() && (!state.title.empty() || !wrapped.empty())) {
    overlay.Rect(10.0f, 10.0f, 10.0f + panel_w, 10.0f + panel_h, 1.0f, 1.0f, 1.0f, 0.86f);
    overlay.Rect(10.0f, 10.0f, 10.0f + panel_w, 13.0f, 0.95f, 0.71f, 0.10f, 1.0f);
    overlay.Text(true, state.title, 10.0f + pad, 10.0f + pad + 20.0f, 0.05f, 0.05f, 0.07f);
    for (size_t i = 0; i < wrapped.size(); ++i) {
      overlay.Text(false, wrapped[i], 10.0f + pad, 10.0f + pad + title_h + line_h * i + 15.0f,
                   0.12f, 0.12f, 0.15f);
    }
  }
  // Axes note, bottom left: which way the bow is.
  const std::string note =
      "vessel frame: x bow, y port, z up   view: " +
      (options.fixed_camera ? std::string("fixed camera") : CameraPresetName(options.preset));
  const float nw = I.font.Width(note);
  overlay.Rect(10.0f, H - 36.0f, 26.0f + nw, H - 10.0f, 1.0f, 1.0f, 1.0f, 0.75f);
  overlay.Text(false, note, 18.0f, H - 17.0f, 0.15f, 0.15f, 0.18f);
  glDisable(GL_BLEND);
}

}  // namespace liftplan::render_detail
