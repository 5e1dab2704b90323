#include "planner/version.h"

namespace liftplan {

const char kVersion[] = LIFTPLAN_VERSION;

}  // namespace liftplan
