// The `liftplan` command line, callable in-process (tests) or from main().
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace liftplan {

// Exit codes of DESIGN section 5.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNotConverged = 3;

// Runs `liftplan ARGS...` (args without the program name). Results go to `out`, errors and
// progress to `err`.
int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace liftplan
