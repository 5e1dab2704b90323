// Must not compile: a planner checks source that reaches up to the plan run. The test builds it and
// expects no planner/run/static_plan.h on liftplan_planner_checks's include path, while it finds
// the room's own planner/checks/checks.h. The order is the test.
// clang-format off
#include "planner/checks/checks.h"
#include "planner/run/static_plan.h"
// clang-format on
