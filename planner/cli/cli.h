// The `liftplan` command line, callable in-process (tests) or from main().
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "planner/base/outcome.h"  // the exit codes

namespace liftplan {

// Runs `liftplan ARGS...` (args without the program name). Results go to `out`, errors and
// progress to `err`.
int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace liftplan
