// Helpers shared by the test files.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/cli.h"

namespace liftplan {

// Compiles a scene file; a scene that does not compile fails the test with its diagnostics and
// gives an empty model.
inline SceneModel Compile(const std::string& path) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, {}, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

// `liftplan ARGS...` run in-process: its exit code, standard output and standard error.
struct CliRun {
  int code;
  std::string out, err;
};
inline CliRun Cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = RunCli(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace liftplan
