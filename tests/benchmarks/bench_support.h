// Helpers shared by the benchmarks.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/compile/compiler.h"

namespace liftplan {

// A shipped scene (scenes/NAME), compiled; throws with the diagnostics if it does not compile.
inline SceneModel LoadShippedScene(const std::string& name) {
  Diagnostics diag;
  std::optional<SceneModel> m =
      CompileScene(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/" + name, {}, diag);
  if (!m) throw std::runtime_error(diag.Format());
  return *m;
}

}  // namespace liftplan
