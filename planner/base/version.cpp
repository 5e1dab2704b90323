#include "planner/base/version.h"

namespace liftplan {

const char kVersion[] = LIFTPLAN_VERSION;

}  // namespace liftplan
