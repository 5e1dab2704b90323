// The scene compiler: document (YAML after includes and --set) to SceneModel, or errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/compile/diagnostics.h"
#include "engine/compile/document.h"
#include "engine/compile/scene_model.h"

namespace liftplan {

// The scene-file format version this build reads (the `liftplan:` key at the top of a scene).
inline constexpr int kSceneFormatVersion = 1;

// Compiles a loaded document. On any error returns nothing; `diagnostics` then holds every error
// found, each with file, line and column, what was expected and what was found. Checks names,
// units, signs, inertia, rope paths, actuator use and the determinacy of every body (at most six
// suppressed DOF from all couplings; every body held by a coupling, rope or cylinder that leads to
// the vessel) before any physics runs.
std::optional<SceneModel> CompileDocument(const DocNode& document, Diagnostics& diagnostics);

// Loads `path` with its includes, applies `overrides`, compiles.
std::optional<SceneModel> CompileScene(const std::string& path,
                                       const std::vector<Override>& overrides,
                                       Diagnostics& diagnostics);

}  // namespace liftplan
