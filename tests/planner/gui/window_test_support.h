// What the tests of the real window share (gui_window_test.cpp, gui_play_test.cpp).
#pragma once

#include <dlfcn.h>

namespace liftplan {

// GLFW loads Mesa's GLX libraries at run time and glfwTerminate unloads them; what they still
// hold is then reported by LeakSanitizer (the suite runs with detect_leaks=1) from an "unknown
// module" that no suppression can name. The tests keep them loaded (RTLD_NODELETE), so that
// their allocations stay reachable: measured under Xvfb with Debian 12's Mesa 22.3.6, a GLFW and
// ImGui program then reports no leak. Missing libraries are skipped.
inline void KeepGlxLibrariesLoaded() {
  static const bool kept = [] {
    for (const char* lib :
         {"libGL.so.1", "libGLX_mesa.so.0", "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"})
      dlopen(lib, RTLD_NOW | RTLD_NODELETE);
    return true;
  }();
  (void)kept;
}

}  // namespace liftplan
