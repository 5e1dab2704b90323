// Must not compile: a planner output source that reaches up to the report. The test builds it and
// expects no planner/report/report.h on liftplan_planner_output's include path, while it finds the
// room's own planner/output/results.h. The order is the test.
// clang-format off
#include "planner/output/results.h"
#include "planner/report/report.h"
// clang-format on
