// The release of this build, as `liftplan --version` prints it, e.g. "0.1.0". Defined once, from
// project(liftplan VERSION ...) in the top-level CMakeLists.txt.
#pragma once

namespace liftplan {

extern const char kVersion[];

}  // namespace liftplan
