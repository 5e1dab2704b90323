// The renderer's GL objects: the shader programs, the meshes and font atlases on the GPU, the
// shadow map and the frame's framebuffers, made on the first Render and deleted with it.
#include <glad/gl.h>

#include <algorithm>
#include <string>

#include "render/private/renderer_impl.h"

namespace liftplan {

using render_detail::GpuMesh;

std::string LoadGlFunctions(GlGetProc get_proc) {
  if (gladLoadGL(get_proc) == 0) return "";
  const GLubyte* v = glGetString(GL_VERSION);
  return v == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(v));
}

namespace {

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
#ifdef NO_SHADOW_MAP
  return 1.0;
#else
  if (uShadows == 0) return 1.0;
  vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  float bias = 0.0008 + 0.0015 * (1.0 - ndl);
  float s = 0.0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      s += texture(uShadow, vec3(p.xy + vec2(i, j) * uShadowTexel, p.z - bias));
  return s / 9.0;
#endif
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

}  // namespace

Renderer::~Renderer() {
  Impl& I = *impl_;
  if (!I.gl_ready || !I.context) return;
  I.context->MakeCurrent(std::max(1, I.fb.width), std::max(1, I.fb.height));
  for (GpuMesh& g : I.gpu_meshes) {
    glDeleteVertexArrays(1, &g.vao);
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ebo);
  }
  for (GLuint p : {I.lit, I.lit_unshadowed, I.depth, I.mask, I.sky, I.overlay, I.marker, I.halo}) {
    glDeleteProgram(p);
  }
  const GLuint vaos[] = {I.empty_vao, I.overlay_vao, I.marker_vao};
  glDeleteVertexArrays(3, vaos);
  const GLuint buffers[] = {I.overlay_vbo, I.marker_vbo};
  glDeleteBuffers(2, buffers);
  const GLuint textures[] = {I.shadow_texture,    I.font_texture,      I.bold_texture,
                             I.fb.msaa_colour,    I.fb.resolve_colour, I.fb.mask_texture,
                             I.fb.backdrop_colour};
  glDeleteTextures(7, textures);
  const GLuint rbs[] = {I.fb.msaa_depth, I.fb.mask_depth, I.fb.backdrop_depth};
  glDeleteRenderbuffers(3, rbs);
  const GLuint fbos[] = {I.shadow_fbo, I.fb.msaa_fbo, I.fb.resolve_fbo, I.fb.mask_fbo,
                         I.fb.backdrop_fbo};
  glDeleteFramebuffers(5, fbos);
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
  // Without shadows, the shadow map's lookups compiled out: llvmpipe runs both sides of a branch
  // on the uniform uShadows, so the nine lookups would cost every fragment even when not taken.
  // Taking the shadow factor as 1.0 is what the uShadows == 0 branch does.
  const std::string unshadowed =
      std::string(kLitFs).insert(std::string(kLitFs).find('\n') + 1, "#define NO_SHADOW_MAP\n");
  lit_unshadowed = Link(kLitVs, unshadowed.c_str(), error);
  depth = Link(kDepthVs, kDepthFs, error);
  mask = Link(kDepthVs, kMaskFs, error);
  sky = Link(kSkyVs, kSkyFs, error);
  overlay = Link(kOverlayVs, kOverlayFs, error);
  marker = Link(kMarkerVs, kMarkerFs, error);
  halo = Link(kSkyVs, kHaloFs, error);
  if (!lit || !lit_unshadowed || !depth || !mask || !sky || !overlay || !marker || !halo)
    return false;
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

namespace {

// A framebuffer of a colour texture (nearest filtering) and a depth and stencil renderbuffer,
// bound. False when it is incomplete.
bool TextureFramebuffer(int width, int height, GLint internal_format, GLenum format, GLuint& fbo,
                        GLuint& colour, GLuint& depth) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenTextures(1, &colour);
  glBindTexture(GL_TEXTURE_2D, colour);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, GL_UNSIGNED_BYTE,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

}  // namespace

bool Renderer::Impl::EnsureFramebuffers(int width, int height, int samples, std::string& error) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  if (fb.width == width && fb.height == height && fb.samples == samples) return true;
  if (fb.msaa_fbo != 0) {
    const GLuint textures[] = {fb.msaa_colour, fb.resolve_colour, fb.mask_texture,
                               fb.backdrop_colour};
    glDeleteTextures(4, textures);
    const GLuint rbs[] = {fb.msaa_depth, fb.mask_depth, fb.backdrop_depth};
    glDeleteRenderbuffers(3, rbs);
    const GLuint fbos[] = {fb.msaa_fbo, fb.resolve_fbo, fb.mask_fbo, fb.backdrop_fbo};
    glDeleteFramebuffers(4, fbos);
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
  if (!TextureFramebuffer(width, height, GL_R8, GL_RED, fb.mask_fbo, fb.mask_texture,
                          fb.mask_depth)) {
    error = "the highlight mask framebuffer is incomplete";
    return false;
  }
  // The backdrop, in the main framebuffer's formats so that copies are exact.
  if (samples == 1 && !TextureFramebuffer(width, height, GL_RGBA8, GL_RGBA, fb.backdrop_fbo,
                                          fb.backdrop_colour, fb.backdrop_depth)) {
    error = "the backdrop framebuffer is incomplete";
    return false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return true;
}

}  // namespace liftplan
