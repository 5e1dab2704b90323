// Helpers shared by the test files.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/cli/cli.h"

namespace liftplan {

// Compiles a scene file with `--set` overrides; a scene that does not compile fails the test
// with its diagnostics and gives an empty model.
inline SceneModel Compile(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, overrides, diag);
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

// A whole file's bytes ("" when it cannot be read).
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with its line `line` (1-based) replaced by `replacement` (which may hold several
// lines): the scene-text tests that expect an error at a given line edit their base scene so.
inline std::string WithLine(const std::string& text, int line, const std::string& replacement) {
  size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  const size_t end = text.find('\n', begin);
  return text.substr(0, begin) + replacement + text.substr(end);
}

// A harmonic fitted to a series sampled at t = k dt over [t0, t1): the complex amplitude A of
// x(t) = Re(A e^(i w t)) by projection (whole periods: A = (2 / n) sum x (cos - i sin)), the
// samples used, and the largest difference of a sample from Re(expected e^(i w t)).
struct HarmonicFit {
  std::complex<double> amplitude;
  int samples = 0;
  double worst = 0.0;
};
inline HarmonicFit FitHarmonic(const std::vector<double>& x, double dt, double w, double t0,
                               double t1, std::complex<double> expected) {
  HarmonicFit f;
  double c = 0.0, s = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t < t0 - 1e-9 || t > t1 - 1e-9) continue;
    c += x[i] * std::cos(w * t);
    s += x[i] * std::sin(w * t);
    ++f.samples;
    f.worst = std::max(f.worst, std::abs(x[i] - std::real(expected * std::polar(1.0, w * t))));
  }
  if (f.samples > 0) f.amplitude = 2.0 / f.samples * std::complex<double>(c, -s);
  return f;
}

// A fresh temporary folder named PREFIX.XXXXXX, removed with everything in it at the end.
class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix = "liftplan_test") {
    std::string t = (std::filesystem::temp_directory_path() / (prefix + ".XXXXXX")).string();
    if (mkdtemp(t.data()) != nullptr) path_ = t;
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace liftplan
