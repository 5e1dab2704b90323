#include "render/osmesa_context.h"

#include <GL/osmesa.h>

namespace liftplan {

namespace {

GlProc GetProc(const char* name) { return OSMesaGetProcAddress(name); }

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::Create(int width, int height,
                                                           std::string& error) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  std::unique_ptr<OffscreenContext> c(new OffscreenContext());
  c->context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (c->context_ == nullptr) {
    error = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  if (!c->MakeCurrent(width, height)) {
    error = "OSMesa could not make its context current";
    return nullptr;
  }
  c->version_ = LoadGlFunctions(&GetProc);
  if (c->version_.empty()) {
    error = "could not load the OpenGL 3.3 core functions through OSMesa";
    return nullptr;
  }
  return c;
}

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool OffscreenContext::MakeCurrent(int width, int height) {
  if (width != width_ || height != height_ || buffer_.empty()) {
    buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    width_ = width;
    height_ = height;
  }
  return OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                           width, height) == GL_TRUE;
}

}  // namespace liftplan
