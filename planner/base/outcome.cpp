#include "planner/base/outcome.h"

namespace liftplan {

int ExitCodeOf(Fault fault) {
  switch (fault) {
    case Fault::kCheckFailed:
      return kExitCheckFailed;
    case Fault::kNoEquilibrium:
      return kExitNotConverged;
    case Fault::kBadInput:
    case Fault::kIo:
      break;
  }
  return kExitBadInput;
}

void Outcome::Note(Fault fault) {
  if (fault == Fault::kCheckFailed) {
    check_failed_ = true;
  } else if (!stop_) {
    stop_ = ExitCodeOf(fault);
  }
}

void Outcome::Error(Fault fault, const std::string& text) {
  err_ << "liftplan: error: " << text << "\n";
  Note(fault);
}

void Outcome::ErrorLine(Fault fault, const std::string& text) {
  err_ << text << "\n";
  Note(fault);
}

void Outcome::Refuse(const Diagnostics& diagnostics) {
  err_ << diagnostics.Format();
  const size_t n = diagnostics.errors().size();
  err_ << n << (n == 1 ? " error" : " errors") << "; nothing was written\n";
  Note(Fault::kBadInput);
}

void Outcome::CheckFailed(const std::string& text) {
  err_ << "liftplan: check failed: " << text << "\n";
  Note(Fault::kCheckFailed);
}

void Outcome::NotVerified(const std::string& text) {
  err_ << "liftplan: not verified: " << text << "\n";
  Note(Fault::kCheckFailed);
}

void Outcome::Differs(const std::string& expectation, const std::string& text) {
  err_ << "liftplan: differs from " << expectation << ": " << text << "\n";
  Note(Fault::kCheckFailed);
}

void Outcome::Warning(const std::string& text) {
  if (!warned_.insert(text).second) return;
  err_ << "liftplan: warning: " << text << "\n";
}

void Outcome::Record(int exit_code) {
  if (exit_code == kExitOk) return;
  if (exit_code == kExitCheckFailed) {
    check_failed_ = true;
  } else if (!stop_) {
    stop_ = exit_code;
  }
}

int Outcome::ExitCode() const {
  if (stop_) return *stop_;
  return check_failed_ ? kExitCheckFailed : kExitOk;
}

}  // namespace liftplan
