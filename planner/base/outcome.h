// The runtime boundary of a command: every error, failed check and warning of one run goes
// through one Outcome, which writes it in the one format as it happens and, at the end, gives
// the run's exit code (as `liftplan --help` lists them). Scene diagnostics are the compiler's
// (file:line:col).
#pragma once

#include <optional>
#include <ostream>
#include <set>
#include <string>

#include "engine/compile/diagnostics.h"

namespace liftplan {

// The exit codes, as `liftplan --help` and the README list them.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNotConverged = 3;

// What went wrong, and so the exit code it gives.
enum class Fault {
  kCheckFailed,    // 1: a limit check or an expectation failed; the run's results stand
  kBadInput,       // 2: the command line, the scene or an input file; nothing was written
  kNoEquilibrium,  // 3: the solver found no equilibrium or the time domain did not finish
  kIo,             // 2: an output could not be written; nothing was written
};

int ExitCodeOf(Fault fault);

class Outcome {
 public:
  explicit Outcome(std::ostream& err) : err_(err) {}
  Outcome(const Outcome&) = delete;
  Outcome& operator=(const Outcome&) = delete;

  // "liftplan: error: TEXT".
  void Error(Fault fault, const std::string& text);
  // TEXT as it is, one or more whole lines without the last newline: a message that carries
  // its own place ("FILE:LINE: error: ...").
  void ErrorLine(Fault fault, const std::string& text);
  // The compiler's diagnostics, then "N errors; nothing was written".
  void Refuse(const Diagnostics& diagnostics);
  // "liftplan: check failed: TEXT".
  void CheckFailed(const std::string& text);
  // "liftplan: not verified: TEXT": a check the plan needs could not be made (exit 1 as a
  // failed check: the plan is not GO).
  void NotVerified(const std::string& text);
  // "liftplan: differs from EXPECTATION: TEXT" (a regression expectation that failed).
  void Differs(const std::string& expectation, const std::string& text);
  // "liftplan: warning: TEXT", each text once per run.
  void Warning(const std::string& text);
  // A run whose messages went to stream() by code of its own, ended with `exit_code`.
  void Record(int exit_code);

  // Progress lines and sub-runs that write to the same stream.
  std::ostream& stream() { return err_; }
  // The first fault that stopped the run decides; else 1 when a check failed; else 0.
  int ExitCode() const;
  bool Failed() const { return stop_.has_value() || check_failed_; }
  bool Stopped() const { return stop_.has_value(); }

 private:
  void Note(Fault fault);

  std::ostream& err_;
  std::optional<int> stop_;  // the exit code of the first fault other than a failed check
  bool check_failed_ = false;
  std::set<std::string> warned_;
};

}  // namespace liftplan
