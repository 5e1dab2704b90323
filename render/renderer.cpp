#include "renderer.h"

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "format.h"
#include "mesh.h"
#include "osmesa_context.h"
#include "text.h"

namespace liftplan {

std::string LoadGlFunctions(GlGetProc get_proc) {
  if (gladLoadGL(get_proc) == 0) return "";
  const GLubyte* v = glGetString(GL_VERSION);
  return v == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(v));
}

namespace {

// Colours, 0..1.
const Eigen::Vector3f kCraneColour(0.95f, 0.71f, 0.10f);
const Eigen::Vector3f kHookColour(0.26f, 0.27f, 0.30f);
const Eigen::Vector3f kLoadColour(0.22f, 0.47f, 0.78f);
const Eigen::Vector3f kRiggingColour(0.93f, 0.46f, 0.10f);
const Eigen::Vector3f kSheaveColour(0.30f, 0.31f, 0.33f);
const Eigen::Vector3f kRopeColour(0.08f, 0.08f, 0.09f);
const Eigen::Vector3f kSlingColour(0.05f, 0.55f, 0.22f);
const Eigen::Vector3f kTuggerColour(0.28f, 0.20f, 0.45f);
const Eigen::Vector3f kSlackColour(0.98f, 0.70f, 0.05f);
const Eigen::Vector3f kHighlight(0.90f, 0.06f, 0.06f);
const Eigen::Vector3f kHullColour(0.23f, 0.28f, 0.35f);
const Eigen::Vector3f kDeckColour(0.56f, 0.57f, 0.56f);
const Eigen::Vector3f kWaterColour(0.09f, 0.25f, 0.35f);
const Eigen::Vector3f kSkyZenith(0.40f, 0.58f, 0.80f);
const Eigen::Vector3f kSkyHorizon(0.83f, 0.87f, 0.91f);

Eigen::Vector3f RoleColour(BodyRole role) {
  switch (role) {
    case BodyRole::kCranePart:
      return kCraneColour;
    case BodyRole::kHook:
      return kHookColour;
    case BodyRole::kLoad:
      return kLoadColour;
    case BodyRole::kSpreaderBar:
    case BodyRole::kShackle:
    case BodyRole::kRigging:
      return kRiggingColour;
  }
  return kCraneColour;
}

Rgb ToRgb(const Eigen::Vector3f& c) {
  const auto b = [](float v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {b(c.x()), b(c.y()), b(c.z())};
}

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
Eigen::Affine3d CylinderBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translate(0.5 * (a + b));
  if (length > 1e-12) {
    X.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length));
  }
  X.scale(Eigen::Vector3d(radius, radius, std::max(length, 1e-6)));
  return X;
}

Eigen::Affine3d CylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                              double radius, double length) {
  const Eigen::Vector3d u = axis.normalized();
  return CylinderBetween(centre - 0.5 * length * u, centre + 0.5 * length * u, radius);
}

Eigen::Affine3d ToAffine(const Pose& X) {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  A.linear() = X.R;
  A.translation() = X.p;
  return A;
}

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

// --- Shaders ---------------------------------------------------------------------------------

constexpr const char* kLitVs = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat3 uNormalMat;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
out vec3 vPos;
out vec3 vNormal;
out vec4 vLight;
void main() {
  vec4 w = uModel * vec4(aPos, 1.0);
  vPos = w.xyz;
  vNormal = uNormalMat * aNormal;
  vLight = uLightViewProj * w;
  gl_Position = uViewProj * w;
}
)";

constexpr const char* kLitFs = R"(#version 330 core
in vec3 vPos;
in vec3 vNormal;
in vec4 vLight;
uniform vec3 uColour;
uniform vec3 uSunDir;
uniform vec3 uEye;
uniform sampler2DShadow uShadow;
uniform int uShadows;
uniform float uShadowTexel;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;
uniform vec3 uFogColour;
uniform float uFogDistance;
uniform float uSpecular;
uniform float uShininess;
out vec4 fragColour;
float Shadow(float ndl) {
  if (uShadows == 0) return 1.0;
  vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  float bias = 0.0008 + 0.0015 * (1.0 - ndl);
  float s = 0.0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      s += texture(uShadow, vec3(p.xy + vec2(i, j) * uShadowTexel, p.z - bias));
  return s / 9.0;
}
void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vPos);
  if (dot(n, v) < 0.0) n = -n;
  float ndl = max(dot(n, uSunDir), 0.0);
  float sh = ndl > 0.0 ? Shadow(ndl) : 0.0;
  vec3 ambient = mix(uGroundAmbient, uSkyAmbient, 0.5 + 0.5 * n.z);
  vec3 h = normalize(uSunDir + v);
  float spec = ndl > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) * uSpecular * sh : 0.0;
  vec3 c = uColour * (ambient + vec3(1.0, 0.97, 0.92) * (0.78 * ndl * sh)) + vec3(spec);
  float d = length(uEye - vPos) / uFogDistance;
  c = mix(c, uFogColour, 1.0 - exp(-d * d));
  fragColour = vec4(c, 1.0);
}
)";

constexpr const char* kDepthVs = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uLightViewProj;
void main() { gl_Position = uLightViewProj * uModel * vec4(aPos, 1.0); }
)";

constexpr const char* kDepthFs = R"(#version 330 core
void main() {}
)";

constexpr const char* kMaskFs = R"(#version 330 core
out vec4 fragColour;
void main() { fragColour = vec4(1.0); }
)";

constexpr const char* kSkyVs = R"(#version 330 core
out vec2 vNdc;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  vNdc = p;
  gl_Position = vec4(p, 0.999999, 1.0);
}
)";

constexpr const char* kSkyFs = R"(#version 330 core
in vec2 vNdc;
uniform mat4 uInvViewProj;
uniform vec3 uZenith;
uniform vec3 uHorizon;
out vec4 fragColour;
void main() {
  vec4 a = uInvViewProj * vec4(vNdc, -1.0, 1.0);
  vec4 b = uInvViewProj * vec4(vNdc, 1.0, 1.0);
  vec3 d = normalize(b.xyz / b.w - a.xyz / a.w);
  float e = clamp(d.z, 0.0, 1.0);
  fragColour = vec4(mix(uHorizon, uZenith, pow(e, 0.6)), 1.0);
}
)";

constexpr const char* kOverlayVs = R"(#version 330 core
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv;
uniform vec2 uViewport;
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = vec4(2.0 * aPos.x / uViewport.x - 1.0, 1.0 - 2.0 * aPos.y / uViewport.y, 0.0, 1.0);
}
)";

constexpr const char* kOverlayFs = R"(#version 330 core
in vec2 vUv;
uniform vec4 uColour;
uniform int uTextured;
uniform sampler2D uAtlas;
out vec4 fragColour;
void main() {
  float a = uTextured == 1 ? texture(uAtlas, vUv).r : 1.0;
  fragColour = vec4(uColour.rgb, uColour.a * a);
}
)";

constexpr const char* kMarkerVs = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uViewProj;
void main() {
  gl_Position = uViewProj * vec4(aPos, 1.0);
  gl_PointSize = 7.0;
}
)";

constexpr const char* kMarkerFs = R"(#version 330 core
uniform vec3 uColour;
out vec4 fragColour;
void main() { fragColour = vec4(uColour, 1.0); }
)";

// The halo around highlighted bodies: pixels near (within 3 px of) the mask but outside it.
constexpr const char* kHaloFs = R"(#version 330 core
uniform sampler2D uMask;
uniform vec3 uColour;
out vec4 fragColour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uMask, 0);
  if (texelFetch(uMask, p, 0).r > 0.5) discard;
  float near = 0.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      if (i * i + j * j > 10) continue;
      ivec2 q = clamp(p + ivec2(i, j), ivec2(0), size - 1);
      near = max(near, texelFetch(uMask, q, 0).r);
    }
  if (near < 0.5) discard;
  fragColour = vec4(uColour, 1.0);
}
)";

GLuint Compile(GLenum kind, const char* source, std::string& error) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("shader compilation failed: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

GLuint Link(const char* vs, const char* fs, std::string& error) {
  const GLuint v = Compile(GL_VERTEX_SHADER, vs, error);
  if (v == 0) return 0;
  const GLuint f = Compile(GL_FRAGMENT_SHADER, fs, error);
  if (f == 0) {
    glDeleteShader(v);
    return 0;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    error = std::string("shader link failed: ") + log;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  std::vector<TriangleMesh::Part> parts;
};

struct Framebuffers {
  int width = 0, height = 0, samples = 0;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;
  GLuint mask_fbo = 0, mask_texture = 0, mask_depth = 0;
};

// Hull and deck of a box hull, in the vessel frame.
void HullDrawables(const Vessel& v, std::vector<Drawable>& out) {
  if (v.hull_size.minCoeff() <= 0.0) return;
  Drawable hull;
  hull.mesh = kUnitBox;
  hull.X_BM = Eigen::Translation3d(v.hull_center) * Eigen::Scaling(v.hull_size);
  hull.has_colour = true;
  hull.colour = kHullColour;
  out.push_back(hull);
  const double inset = std::min(0.6, 0.02 * v.hull_size.y());
  const double t = 0.05;
  Drawable deck = hull;
  const Eigen::Vector3d size(v.hull_size.x() - 2 * inset, v.hull_size.y() - 2 * inset, t);
  const Eigen::Vector3d centre = v.hull_center + Eigen::Vector3d(0, 0, 0.5 * v.hull_size.z());
  deck.X_BM = Eigen::Translation3d(centre) * Eigen::Scaling(size);
  deck.colour = kDeckColour;
  out.push_back(deck);
}

// Panel layout, shared by the framing (which leaves room for it) and the overlay.
constexpr float kPanelPad = 12.0f, kPanelLine = 22.0f, kPanelTitle = 30.0f;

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

float PanelMaxWidth(int width) { return std::max(240.0f, 0.6f * width - 2.0f * kPanelPad); }

}  // namespace

Rgb BodyColour(BodyRole role) { return ToRgb(RoleColour(role)); }
Rgb HighlightColour() { return ToRgb(kHighlight); }

// --- Render state ----------------------------------------------------------------------------

RenderState MakeRenderState(const SceneModel& model, const StaticsResult& statics,
                            const std::string& title) {
  RenderState s;
  s.poses = statics.poses;
  s.title = title;
  s.body_highlight.assign(model.bodies.size(), false);
  s.rope_highlight.assign(model.ropes.size(), false);
  const Kinematics kin(model);
  s.ropes.resize(model.ropes.size());
  for (size_t r = 0; r < model.ropes.size(); ++r) {
    RenderState::RopeLine& line = s.ropes[r];
    const RopeState* rs = r < statics.ropes.size() ? &statics.ropes[r] : nullptr;
    line.active = rs == nullptr || rs->active;
    line.slack = rs != nullptr && rs->slack;
    if (s.poses.size() != model.bodies.size()) continue;
    const std::vector<bool> hint = rs != nullptr ? rs->touched : std::vector<bool>();
    line.spans = ComputeRopePath(model, kin, model.ropes[r], s.poses, hint).spans;
  }
  // Names in labels: without the crane's prefix when the scene has one crane.
  const auto short_name = [&](const std::string& name) {
    if (model.cranes.size() != 1) return name;
    const std::string prefix = model.cranes[0].name + ".";
    return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
  };
  // Hook loads: the resultant pull of the ropes on each hook.
  std::string hooks;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (model.bodies[b].role != BodyRole::kHook || statics.ropes.size() != model.ropes.size())
      continue;
    Eigen::Vector3d pull = Eigen::Vector3d::Zero();
    for (size_t r = 0; r < model.ropes.size(); ++r) {
      if (!s.ropes[r].active) continue;
      for (const RopeSpan& span : s.ropes[r].spans) {
        const Eigen::Vector3d d = span.p_b - span.p_a;
        if (d.norm() < 1e-9) continue;
        const double f = statics.ropes[r].line_tension * span.multiplicity;
        if (span.body_a == static_cast<int>(b)) pull += f * d.normalized();
        if (span.body_b == static_cast<int>(b)) pull -= f * d.normalized();
      }
    }
    const std::string text = FormatMass(pull.norm() / model.gravity);
    hooks += (hooks.empty() ? "" : ", ") + short_name(model.bodies[b].name) + " " + text;
    s.tags.push_back({static_cast<int>(b), short_name(model.bodies[b].name) + "  " + text});
  }
  if (!hooks.empty()) s.lines.push_back("Hook loads: " + hooks);
  // Rope utilisation and slack lines.
  std::string use, slack;
  for (size_t r = 0; r < model.ropes.size() && r < statics.ropes.size(); ++r) {
    const Rope& rope = model.ropes[r];
    const RopeState& rs = statics.ropes[r];
    if (!rs.active || rope.kind == Rope::Kind::kTugger) continue;
    if (rope.mbl > 0.0) {
      use += (use.empty() ? "" : ", ") + short_name(rope.name) + " " +
             FormatFixed(100.0 * rs.line_tension / rope.mbl, 1) + " %";
    }
    if (rs.slack) slack += (slack.empty() ? "" : ", ") + short_name(rope.name);
  }
  if (!use.empty()) s.lines.push_back("Rope tension / MBL: " + use);
  if (!slack.empty()) s.lines.push_back("Slack: " + slack);
  return s;
}

// --- Renderer --------------------------------------------------------------------------------

struct Renderer::Impl {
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
  GLuint lit = 0, depth = 0, mask = 0, sky = 0, overlay = 0, marker = 0, halo = 0;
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

Renderer::~Renderer() {
  Impl& I = *impl_;
  if (!I.gl_ready || !I.context) return;
  I.context->MakeCurrent(std::max(1, I.fb.width), std::max(1, I.fb.height));
  for (GpuMesh& g : I.gpu_meshes) {
    glDeleteVertexArrays(1, &g.vao);
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ebo);
  }
  for (GLuint p : {I.lit, I.depth, I.mask, I.sky, I.overlay, I.marker, I.halo}) {
    glDeleteProgram(p);
  }
  const GLuint vaos[] = {I.empty_vao, I.overlay_vao, I.marker_vao};
  glDeleteVertexArrays(3, vaos);
  const GLuint buffers[] = {I.overlay_vbo, I.marker_vbo};
  glDeleteBuffers(2, buffers);
  const GLuint textures[] = {I.shadow_texture, I.font_texture,      I.bold_texture,
                             I.fb.msaa_colour, I.fb.resolve_colour, I.fb.mask_texture};
  glDeleteTextures(6, textures);
  const GLuint rbs[] = {I.fb.msaa_depth, I.fb.mask_depth};
  glDeleteRenderbuffers(2, rbs);
  const GLuint fbos[] = {I.shadow_fbo, I.fb.msaa_fbo, I.fb.resolve_fbo, I.fb.mask_fbo};
  glDeleteFramebuffers(4, fbos);
}

void Renderer::Impl::Upload(const TriangleMesh& m, GpuMesh& g) {
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glGenBuffers(1, &g.ebo);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, m.vertices.size() * sizeof(float), m.vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, m.indices.size() * sizeof(unsigned), m.indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  g.parts = m.parts;
}

GLuint Renderer::Impl::UploadAtlas(const FontAtlas& f) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f.atlas_size(), f.atlas_size(), 0, GL_RED, GL_UNSIGNED_BYTE,
               f.atlas().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

bool Renderer::Impl::InitGl(int width, int height, std::string& error) {
  context = OffscreenContext::Create(width, height, error);
  if (!context) return false;
  lit = Link(kLitVs, kLitFs, error);
  depth = Link(kDepthVs, kDepthFs, error);
  mask = Link(kDepthVs, kMaskFs, error);
  sky = Link(kSkyVs, kSkyFs, error);
  overlay = Link(kOverlayVs, kOverlayFs, error);
  marker = Link(kMarkerVs, kMarkerFs, error);
  halo = Link(kSkyVs, kHaloFs, error);
  if (!lit || !depth || !mask || !sky || !overlay || !marker || !halo) return false;
  gpu_meshes.resize(meshes.size());
  for (size_t i = 0; i < meshes.size(); ++i) Upload(meshes[i], gpu_meshes[i]);
  glGenVertexArrays(1, &empty_vao);

  glGenVertexArrays(1, &overlay_vao);
  glGenBuffers(1, &overlay_vbo);
  glBindVertexArray(overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glGenVertexArrays(1, &marker_vao);
  glGenBuffers(1, &marker_vbo);
  glBindVertexArray(marker_vao);
  glBindBuffer(GL_ARRAY_BUFFER, marker_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);

  font_texture = UploadAtlas(font);
  bold_texture = UploadAtlas(bold);

  // Shadow map.
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow_size, shadow_size, 0,
               GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the shadow map framebuffer is incomplete";
    return false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_ready = true;
  return true;
}

bool Renderer::Impl::EnsureFramebuffers(int width, int height, int samples, std::string& error) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  if (fb.width == width && fb.height == height && fb.samples == samples) return true;
  if (fb.msaa_fbo != 0) {
    const GLuint textures[] = {fb.msaa_colour, fb.resolve_colour, fb.mask_texture};
    glDeleteTextures(3, textures);
    const GLuint rbs[] = {fb.msaa_depth, fb.mask_depth};
    glDeleteRenderbuffers(2, rbs);
    const GLuint fbos[] = {fb.msaa_fbo, fb.resolve_fbo, fb.mask_fbo};
    glDeleteFramebuffers(3, fbos);
  }
  fb = Framebuffers();
  fb.width = width;
  fb.height = height;
  fb.samples = samples;
  // Multisampled colour and depth.
  glGenFramebuffers(1, &fb.msaa_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.msaa_fbo);
  glGenTextures(1, &fb.msaa_colour);
  glGenRenderbuffers(1, &fb.msaa_depth);
  if (samples > 1) {
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, fb.msaa_colour);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           fb.msaa_colour, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, fb.msaa_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  } else {
    glBindTexture(GL_TEXTURE_2D, fb.msaa_colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fb.msaa_colour, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, fb.msaa_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            fb.msaa_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the multisampled framebuffer is incomplete";
    return false;
  }
  // Resolved colour, read back.
  glGenFramebuffers(1, &fb.resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.resolve_fbo);
  glGenTextures(1, &fb.resolve_colour);
  glBindTexture(GL_TEXTURE_2D, fb.resolve_colour);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fb.resolve_colour, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the resolve framebuffer is incomplete";
    return false;
  }
  // Highlight mask (single sample).
  glGenFramebuffers(1, &fb.mask_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.mask_fbo);
  glGenTextures(1, &fb.mask_texture);
  glBindTexture(GL_TEXTURE_2D, fb.mask_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fb.mask_texture, 0);
  glGenRenderbuffers(1, &fb.mask_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.mask_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            fb.mask_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the highlight mask framebuffer is incomplete";
    return false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return true;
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

  const double aspect = static_cast<double>(W) / H;
  const Camera camera = options.fixed_camera ? options.camera : AutoCamera(state, options);
  const Eigen::Matrix4d view_proj = camera.Projection(aspect) * camera.View();
  const Eigen::Affine3d X_WV = ToAffine(WorldFromVessel());
  const double water_z = WaterLevel(options);
  const double framing_distance = (camera.target - camera.eye).norm();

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
  std::vector<Item> items;
  for (const Drawable& d : I.vessel_drawables) {
    items.push_back(
        {X_WV * d.X_BM, d.mesh, d.has_colour ? d.colour : kHullColour, true, false, 0.05f, true});
  }
  for (size_t b = 0; b < model_.bodies.size(); ++b) {
    const bool hl = b < state.body_highlight.size() && state.body_highlight[b];
    const Eigen::Affine3d X_WB = X_WV * ToAffine(state.poses[b]);
    const Eigen::Vector3f colour = hl ? kHighlight : RoleColour(model_.bodies[b].role);
    for (const Drawable& d : I.body_drawables[b]) {
      items.push_back(
          {X_WB * d.X_BM, d.mesh, d.has_colour && !hl ? d.colour : colour, !hl, hl, 0.18f, true});
    }
    for (const Drawable& d : I.body_sheaves[b]) {
      items.push_back({X_WB * d.X_BM, d.mesh, d.colour, false, false, 0.3f, true});
    }
  }
  // Ropes: thin cylinders at least ~2 px wide; parallel parts spread across the sheave.
  const double px_per_rad = 0.5 * H / std::tan(0.5 * camera.fov_y);
  for (size_t r = 0; r < state.ropes.size() && r < model_.ropes.size(); ++r) {
    const RenderState::RopeLine& line = state.ropes[r];
    if (!line.active) continue;
    const Rope& rope = model_.ropes[r];
    const bool hl = r < state.rope_highlight.size() && state.rope_highlight[r];
    Eigen::Vector3f colour = rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet
                                 ? kSlingColour
                             : rope.kind == Rope::Kind::kTugger ? kTuggerColour
                                                                : kRopeColour;
    if (line.slack) colour = kSlackColour;
    if (hl) colour = kHighlight;
    // Spread of the parts: along the axis of the last sheave on the path, about its diameter.
    Eigen::Vector3d spread_axis_V = Eigen::Vector3d::UnitY();
    double spread = 1.0;
    for (const RopePoint& p : rope.path) {
      if (p.kind != RopePoint::Kind::kSheave || p.body < 0) continue;
      const Sheave& sh = model_.bodies[p.body].sheaves[p.index];
      spread_axis_V = state.poses[p.body].R * sh.axis_B;
      spread = 0.8 * sh.diameter;
    }
    for (const RopeSpan& span : line.spans) {
      const Eigen::Vector3d a = X_WV * span.p_a, b = X_WV * span.p_b;
      const double distance = std::max(1.0, (camera.eye - 0.5 * (a + b)).norm());
      const double px_radius = (hl ? 1.6 : 1.0) * distance / px_per_rad;
      const double radius = std::max(0.5 * rope.diameter, px_radius);
      const int m = std::max(1, span.multiplicity);
      Eigen::Vector3d axis = X_WV.linear() * spread_axis_V;
      const Eigen::Vector3d dir = (b - a).normalized();
      axis -= axis.dot(dir) * dir;
      if (axis.norm() < 1e-6) axis = dir.unitOrthogonal();
      axis.normalize();
      const double width = m > 1 ? std::max(spread, 3.0 * m * radius) : 0.0;
      for (int k = 0; k < m; ++k) {
        const double offset = m > 1 ? width * (static_cast<double>(k) / (m - 1) - 0.5) : 0.0;
        items.push_back({CylinderBetween(a + offset * axis, b + offset * axis, radius),
                         kThinCylinder, colour, false, hl, 0.1f, true});
      }
    }
  }

  // The sun: from aft, starboard and high up; shadow map over the working area.
  const Eigen::Vector3d sun = Eigen::Vector3d(-0.45, -0.62, 0.85).normalized();
  Eigen::Vector3d lo, hi;
  WorkingArea(state, lo, hi);
  lo.z() = std::min(lo.z(), water_z);
  const double extent = (hi - lo).norm();
  {
    // Include the deck near the working area, where shadows fall.
    const Eigen::Vector3d pad(0.3 * extent, 0.3 * extent, 0.0);
    lo -= pad;
    hi += pad;
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  Camera light;
  light.target = centre;
  light.eye = centre + sun * (hi - lo).norm();
  light.up = std::abs(sun.z()) > 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix4d light_view = light.View();
  Eigen::Vector3d l_lo = Eigen::Vector3d::Constant(1e300), l_hi = -l_lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                            (c & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d q = (light_view * p.homogeneous()).head<3>();
    l_lo = l_lo.cwiseMin(q);
    l_hi = l_hi.cwiseMax(q);
  }
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 2.0 / (l_hi.x() - l_lo.x());
  ortho(1, 1) = 2.0 / (l_hi.y() - l_lo.y());
  ortho(2, 2) = -2.0 / ((-l_lo.z()) - (-l_hi.z()) + 1e-9);
  ortho(0, 3) = -(l_hi.x() + l_lo.x()) / (l_hi.x() - l_lo.x());
  ortho(1, 3) = -(l_hi.y() + l_lo.y()) / (l_hi.y() - l_lo.y());
  ortho(2, 3) = -((-l_lo.z()) + (-l_hi.z())) / ((-l_lo.z()) - (-l_hi.z()) + 1e-9);
  const Eigen::Matrix4d light_view_proj = ortho * light_view;
  const Eigen::Matrix4f light_vp_f = ToFloat(light_view_proj);

  const auto model_uniforms = [&](GLuint program, const Eigen::Affine3d& X) {
    const Eigen::Matrix4f m = X.matrix().cast<float>();
    glUniformMatrix4fv(glGetUniformLocation(program, "uModel"), 1, GL_FALSE, m.data());
    const Eigen::Matrix3f n = X.linear().inverse().transpose().cast<float>();
    const GLint loc = glGetUniformLocation(program, "uNormalMat");
    if (loc >= 0) glUniformMatrix3fv(loc, 1, GL_FALSE, n.data());
  };

  // Shadow pass.
  if (options.shadows) {
    glBindFramebuffer(GL_FRAMEBUFFER, I.shadow_fbo);
    glViewport(0, 0, I.shadow_size, I.shadow_size);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 3.0f);
    glUseProgram(I.depth);
    glUniformMatrix4fv(glGetUniformLocation(I.depth, "uLightViewProj"), 1, GL_FALSE,
                       light_vp_f.data());
    for (const Item& it : items) {
      if (!it.casts_shadow) continue;
      model_uniforms(I.depth, it.X_WM);
      const GpuMesh& g = I.gpu_meshes[it.mesh];
      glBindVertexArray(g.vao);
      for (const TriangleMesh::Part& part : g.parts) {
        glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(sizeof(unsigned) * part.first));
      }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // Main pass: sky, water, bodies.
  glBindFramebuffer(GL_FRAMEBUFFER, I.fb.msaa_fbo);
  glViewport(0, 0, W, H);
  glClearColor(kSkyHorizon.x(), kSkyHorizon.y(), kSkyHorizon.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);

  glDisable(GL_DEPTH_TEST);
  glUseProgram(I.sky);
  const Eigen::Matrix4f inv_vp = ToFloat(view_proj.inverse());
  glUniformMatrix4fv(glGetUniformLocation(I.sky, "uInvViewProj"), 1, GL_FALSE, inv_vp.data());
  glUniform3fv(glGetUniformLocation(I.sky, "uZenith"), 1, kSkyZenith.data());
  glUniform3fv(glGetUniformLocation(I.sky, "uHorizon"), 1, kSkyHorizon.data());
  glBindVertexArray(I.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(I.lit);
  const Eigen::Matrix4f vp_f = ToFloat(view_proj);
  const Eigen::Vector3f sun_f = sun.cast<float>();
  const Eigen::Vector3f eye_f = camera.eye.cast<float>();
  const Eigen::Vector3f sky_ambient(0.50f, 0.55f, 0.62f);
  const Eigen::Vector3f ground_ambient(0.28f, 0.28f, 0.29f);
  glUniformMatrix4fv(glGetUniformLocation(I.lit, "uViewProj"), 1, GL_FALSE, vp_f.data());
  glUniformMatrix4fv(glGetUniformLocation(I.lit, "uLightViewProj"), 1, GL_FALSE, light_vp_f.data());
  glUniform3fv(glGetUniformLocation(I.lit, "uSunDir"), 1, sun_f.data());
  glUniform3fv(glGetUniformLocation(I.lit, "uEye"), 1, eye_f.data());
  glUniform3fv(glGetUniformLocation(I.lit, "uSkyAmbient"), 1, sky_ambient.data());
  glUniform3fv(glGetUniformLocation(I.lit, "uGroundAmbient"), 1, ground_ambient.data());
  glUniform3fv(glGetUniformLocation(I.lit, "uFogColour"), 1, kSkyHorizon.data());
  glUniform1f(glGetUniformLocation(I.lit, "uFogDistance"),
              static_cast<float>(std::max(200.0, 12.0 * framing_distance)));
  glUniform1i(glGetUniformLocation(I.lit, "uShadows"), options.shadows ? 1 : 0);
  glUniform1f(glGetUniformLocation(I.lit, "uShadowTexel"), 1.0f / I.shadow_size);
  glUniform1f(glGetUniformLocation(I.lit, "uShininess"), 40.0f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, I.shadow_texture);
  glUniform1i(glGetUniformLocation(I.lit, "uShadow"), 0);
  const GLint colour_loc = glGetUniformLocation(I.lit, "uColour");
  const GLint spec_loc = glGetUniformLocation(I.lit, "uSpecular");

  const auto draw_item = [&](const Item& it) {
    model_uniforms(I.lit, it.X_WM);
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
  {
    Item water{Eigen::Translation3d(camera.target.x(), camera.target.y(), water_z - 0.025) *
                   Eigen::Scaling(Eigen::Vector3d(60000.0, 60000.0, 0.05)),
               kUnitBox,
               kWaterColour,
               false,
               false,
               0.35f,
               false};
    glUniform1f(glGetUniformLocation(I.lit, "uShininess"), 120.0f);
    draw_item(water);
    glUniform1f(glGetUniformLocation(I.lit, "uShininess"), 40.0f);
  }
  for (const Item& it : items) draw_item(it);

  // Halo around highlighted items: a mask of them, then the pixels near it.
  bool any_highlight = false;
  for (const Item& it : items) any_highlight = any_highlight || it.highlight;
  if (any_highlight) {
    glBindFramebuffer(GL_FRAMEBUFFER, I.fb.mask_fbo);
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    // The mask program is the depth program's vertex stage with the camera's matrix.
    glUseProgram(I.mask);
    glUniformMatrix4fv(glGetUniformLocation(I.mask, "uLightViewProj"), 1, GL_FALSE, vp_f.data());
    for (const Item& it : items) {
      if (!it.highlight) continue;
      model_uniforms(I.mask, it.X_WM);
      const GpuMesh& g = I.gpu_meshes[it.mesh];
      glBindVertexArray(g.vao);
      for (const TriangleMesh::Part& part : g.parts) {
        glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(sizeof(unsigned) * part.first));
      }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, I.fb.msaa_fbo);
    glUseProgram(I.halo);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, I.fb.mask_texture);
    glUniform1i(glGetUniformLocation(I.halo, "uMask"), 0);
    glUniform3fv(glGetUniformLocation(I.halo, "uColour"), 1, kHighlight.data());
    glBindVertexArray(I.empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  // Overlay: markers, tags and the label panel.
  glDisable(GL_DEPTH_TEST);
  if (!options.markers.empty()) {
    std::vector<float> points;
    for (const Eigen::Vector3d& p : options.markers) {
      const Eigen::Vector3d q = X_WV * p;
      points.insert(points.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                                   static_cast<float>(q.z())});
    }
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(I.marker);
    glUniformMatrix4fv(glGetUniformLocation(I.marker, "uViewProj"), 1, GL_FALSE, vp_f.data());
    glUniform3f(glGetUniformLocation(I.marker, "uColour"), kMarkerColour.r / 255.0f,
                kMarkerColour.g / 255.0f, kMarkerColour.b / 255.0f);
    glBindVertexArray(I.marker_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.marker_vbo);
    glBufferData(GL_ARRAY_BUFFER, points.size() * sizeof(float), points.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(options.markers.size()));
  }

  if (options.labels) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(I.overlay);
    glUniform2f(glGetUniformLocation(I.overlay, "uViewport"), static_cast<float>(W),
                static_cast<float>(H));
    glUniform1i(glGetUniformLocation(I.overlay, "uAtlas"), 0);
    const GLint o_colour = glGetUniformLocation(I.overlay, "uColour");
    const GLint o_textured = glGetUniformLocation(I.overlay, "uTextured");
    glBindVertexArray(I.overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.overlay_vbo);
    const auto rect = [&](float x0, float y0, float x1, float y1, float r, float g, float b,
                          float a) {
      const float v[] = {x0, y0, 0, 0, x1, y0, 0, 0, x1, y1, 0, 0,
                         x0, y0, 0, 0, x1, y1, 0, 0, x0, y1, 0, 0};
      glUniform1i(o_textured, 0);
      glUniform4f(o_colour, r, g, b, a);
      glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, 6);
    };
    const auto text = [&](const FontAtlas& f, GLuint texture, const std::string& s, float x,
                          float y, float r, float g, float b) {
      std::vector<GlyphQuad> quads;
      f.Layout(s, std::round(x), std::round(y), quads);
      std::vector<float> v;
      for (const GlyphQuad& q : quads) {
        v.insert(v.end(), {q.x0, q.y0, q.s0, q.t0, q.x1, q.y0, q.s1, q.t0, q.x1, q.y1, q.s1, q.t1,
                           q.x0, q.y0, q.s0, q.t0, q.x1, q.y1, q.s1, q.t1, q.x0, q.y1, q.s0, q.t1});
      }
      if (v.empty()) return;
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, texture);
      glUniform1i(o_textured, 1);
      glUniform4f(o_colour, r, g, b, 1.0f);
      glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 4));
    };

    // The panel: the title, then the lines wrapped at ", " to at most ~60 % of the width.
    const float pad = 12.0f, line_h = 22.0f, title_h = 30.0f;
    const float max_w = std::max(240.0f, 0.6f * W - 2.0f * pad);
    std::vector<std::string> wrapped;
    for (const std::string& l : state.lines) {
      std::string rest = l;
      while (I.font.Width(rest) > max_w) {
        size_t cut = std::string::npos;
        for (size_t at = rest.find(", "); at != std::string::npos; at = rest.find(", ", at + 1)) {
          if (I.font.Width(rest.substr(0, at + 1)) > max_w) break;
          cut = at;
        }
        if (cut == std::string::npos) break;
        wrapped.push_back(rest.substr(0, cut + 1));
        rest = "    " + rest.substr(cut + 2);
      }
      wrapped.push_back(rest);
    }
    float width = I.bold.Width(state.title);
    for (const std::string& l : wrapped) width = std::max(width, I.font.Width(l));
    const float panel_w = std::min(static_cast<float>(W) - 20.0f, width + 2.0f * pad);
    const float panel_h = pad + title_h + line_h * wrapped.size() + 0.5f * pad;
    std::vector<Eigen::Vector4f> taken;  // x0, y0, x1, y1 of what is drawn
    if (!state.title.empty() || !wrapped.empty()) {
      taken.emplace_back(10.0f, 10.0f, 10.0f + panel_w, 10.0f + panel_h);
    }

    // Tags next to bodies, moved down past anything drawn before them.
    for (const RenderState::Tag& tag : state.tags) {
      if (tag.body < 0 || tag.body >= static_cast<int>(state.poses.size())) continue;
      Eigen::Vector2d px;
      if (!camera.Project(X_WV * state.poses[tag.body].p, W, H, px)) continue;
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
      const float v[] = {a.x() + n.x() * lw, a.y() + n.y() * lw, 0, 0,
                         b.x() + n.x() * lw, b.y() + n.y() * lw, 0, 0,
                         b.x() - n.x() * lw, b.y() - n.y() * lw, 0, 0,
                         a.x() + n.x() * lw, a.y() + n.y() * lw, 0, 0,
                         b.x() - n.x() * lw, b.y() - n.y() * lw, 0, 0,
                         a.x() - n.x() * lw, a.y() - n.y() * lw, 0, 0};
      glUniform1i(o_textured, 0);
      glUniform4f(o_colour, 0.1f, 0.1f, 0.12f, 0.9f);
      glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, 6);
      rect(x0, y0, x0 + tw, y0 + th, 1.0f, 1.0f, 1.0f, 0.88f);
      rect(x0, y0, x0 + 3.0f, y0 + th, kHookColour.x(), kHookColour.y(), kHookColour.z(), 1.0f);
      text(I.font, I.font_texture, tag.text, x0 + 8.0f, y0 + 18.0f, 0.08f, 0.08f, 0.1f);
    }

    if (!taken.empty() && (!state.title.empty() || !wrapped.empty())) {
      rect(10.0f, 10.0f, 10.0f + panel_w, 10.0f + panel_h, 1.0f, 1.0f, 1.0f, 0.86f);
      rect(10.0f, 10.0f, 10.0f + panel_w, 13.0f, 0.95f, 0.71f, 0.10f, 1.0f);
      text(I.bold, I.bold_texture, state.title, 10.0f + pad, 10.0f + pad + 20.0f, 0.05f, 0.05f,
           0.07f);
      for (size_t i = 0; i < wrapped.size(); ++i) {
        text(I.font, I.font_texture, wrapped[i], 10.0f + pad,
             10.0f + pad + title_h + line_h * i + 15.0f, 0.12f, 0.12f, 0.15f);
      }
    }
    // Axes note, bottom left: which way the bow is.
    const std::string note =
        "vessel frame: x bow, y port, z up   view: " +
        (options.fixed_camera ? std::string("fixed camera") : CameraPresetName(options.preset));
    const float nw = I.font.Width(note);
    rect(10.0f, H - 36.0f, 26.0f + nw, H - 10.0f, 1.0f, 1.0f, 1.0f, 0.75f);
    text(I.font, I.font_texture, note, 18.0f, H - 17.0f, 0.15f, 0.15f, 0.18f);
    glDisable(GL_BLEND);
  }

  // Resolve and read back.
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

}  // namespace liftplan
