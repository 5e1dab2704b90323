// A headless OpenGL context: OSMesa (llvmpipe) asked for a 3.3 core profile, with the GL
// functions loaded through glad from OSMesaGetProcAddress. This file keeps <GL/osmesa.h> (which
// pulls in <GL/gl.h>) out of every file that includes glad.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace liftplan {

// A GL function as a loader returns it, and a loader.
using GlProc = void (*)();
using GlGetProc = GlProc (*)(const char* name);

// Loads the GL 3.3 core functions through `get_proc` into the one glad loader (renderer.cpp, the
// file that includes glad) and returns the GL version string, or "" on failure.
std::string LoadGlFunctions(GlGetProc get_proc);

class OffscreenContext {
 public:
  // Creates the context and makes it current on a width x height RGBA buffer. On failure,
  // returns null and says why in `error`.
  static std::unique_ptr<OffscreenContext> Create(int width, int height, std::string& error);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Binds the context to a buffer of this size (reallocated when the size changes).
  bool MakeCurrent(int width, int height);
  // "4.5 (Core Profile) Mesa 22.3.6", for diagnostics.
  const std::string& version() const { return version_; }

 private:
  OffscreenContext() = default;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int width_ = 0;
  int height_ = 0;
  std::string version_;
};

}  // namespace liftplan
