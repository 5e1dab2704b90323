// Must not compile: a planner run source that reaches up to the writers. The test builds it and
// expects no planner/output/results.h on liftplan_planner_run's include path, while it finds the
// room's own planner/run/static_plan.h. The order is the test.
// clang-format off
#include "planner/run/static_plan.h"
#include "planner/output/results.h"
// clang-format on
