// SHA-256 (FIPS 180-4) of a file's bytes, for the report's cover sheet: the scene a report was
// made from is named by its content, not only by its path.
#pragma once

#include <string>
#include <vector>

#include "engine/compile/scene_model.h"

namespace liftplan {

// The digest of `bytes` as 64 lowercase hex digits.
std::string Sha256Hex(const std::string& bytes);

// The digest of the file at `path`; false and a reason in `error` when it cannot be read.
bool Sha256File(const std::string& path, std::string& hex, std::string& error);

struct FileHash {
  std::string path;
  std::string what;  // "scene", "include", "motion", "mesh"
  std::string sha256;
};

// Every input a model was compiled from, with its SHA-256: the scene file first, then its
// includes (SceneModel::scene_files), the vessel's motion file and the drawing meshes, each once,
// in that order. False and a reason in `error` when one cannot be read.
bool HashInputFiles(const SceneModel& model, std::vector<FileHash>& out, std::string& error);

}  // namespace liftplan
