// Must not compile: a planner operability source that reaches across to the report, a room beside
// it. The test builds it and expects no planner/report/report.h on liftplan_planner_operability's
// include path, while it finds the room's own planner/operability/operability.h. The order is the
// test.
// clang-format off
#include "planner/operability/operability.h"
#include "planner/report/report.h"
// clang-format on
