#include "engine/compile/diagnostics.h"

namespace liftplan {

void Diagnostics::Error(const SourceLoc& loc, std::string message) {
  errors_.push_back(Diagnostic{loc, std::move(message)});
}

std::string FormatDiagnostic(const Diagnostic& d) {
  std::string out = d.loc.file;
  if (d.loc.line > 0) {
    out += ":" + std::to_string(d.loc.line);
    if (d.loc.column > 0) out += ":" + std::to_string(d.loc.column);
  }
  out += ": error: " + d.message;
  return out;
}

std::string Diagnostics::Format() const {
  std::string out;
  for (const Diagnostic& d : errors_) out += FormatDiagnostic(d) + "\n";
  return out;
}

}  // namespace liftplan
