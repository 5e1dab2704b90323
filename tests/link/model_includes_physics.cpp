// Must not compile: a model source that reaches up to physics. The test builds it and expects
// the compiler to find no engine/physics/scene_world.h on liftplan_model's include path, while
// it finds the model's own header.
// The order is the test.
// clang-format off
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
// clang-format on
