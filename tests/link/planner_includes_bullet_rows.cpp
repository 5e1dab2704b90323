// Must not compile: a planner source that reaches into physics' private headers (Bullet types).
// The test builds it and expects no engine/physics/private/rope_constraint.h on
// liftplan_planner's include path, while it finds the public engine/physics/scene_world.h.
// The order is the test.
// clang-format off
#include "engine/physics/scene_world.h"
#include "engine/physics/private/rope_constraint.h"
// clang-format on
