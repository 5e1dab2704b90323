// Must not compile: a planner gui source that reaches up to the command line. The test builds it
// and expects no planner/cli/cli.h on liftplan_planner_gui's include path, while it finds the
// room's own planner/gui/gui.h. The order is the test.
// clang-format off
#include "planner/gui/gui.h"
#include "planner/cli/cli.h"
// clang-format on
