#include <iostream>
#include <string>
#include <vector>

#include "planner/cli/cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return liftplan::RunCli(args, std::cout, std::cerr);
}
