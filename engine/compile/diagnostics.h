// One sink for every user-facing error of the scene compiler (GNU style: file:line:col: error:).
#pragma once

#include <string>
#include <vector>

namespace liftplan {

// A place in a scene file. Line and column are 1-based; 0 means "whole file".
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  SourceLoc loc;
  std::string message;  // what was expected, what was found; no location, no "error:" prefix
};

// Collects errors so that several can be reported at once. Errors are kept in the order they
// were found, which follows the document order: deterministic output.
class Diagnostics {
 public:
  void Error(const SourceLoc& loc, std::string message);
  bool HasErrors() const { return !errors_.empty(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  // "file:line:col: error: message", one per line.
  std::string Format() const;

 private:
  std::vector<Diagnostic> errors_;
};

std::string FormatDiagnostic(const Diagnostic& diagnostic);

}  // namespace liftplan
