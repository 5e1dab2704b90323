// The command line of one `liftplan` run as the command table (cli.cpp) parsed it: what every
// command's handler, `operability` and `merge` included, receives.
#pragma once

#include <string>
#include <vector>

#include "engine/compile/document.h"

namespace liftplan {

struct CliOptions {
  std::vector<std::string> args;  // as given, without the program name (operability's workers)
  std::string command;
  std::string scene;
  std::vector<std::string> folders;  // merge: the study folders
  std::vector<Override> overrides;
  bool json = false;
  bool help = false;
  std::string vary;                // sweep
  std::string step;                // sweep
  std::vector<std::string> steps;  // operability: each --step
  std::string expect;              // solve
  std::string write_expect;        // solve
  std::string dt;                  // simulate, operability
  std::string csv;                 // simulate
  std::string out;                 // report, sweep, operability, merge
  std::string date_option;         // report --date
  std::string date;                // report: --date or SOURCE_DATE_EPOCH, YYYY-MM-DD, or empty
  std::string script;              // gui --script
  // operability: the grid and its settings, as given
  std::string hs, tp, heading, seeds, duration, gamma, max_swing, max_tip_heave, jobs, shard;
  std::string case_index;  // operability: a worker's one case (--case, not in the help)
};

}  // namespace liftplan
