// SceneWorld reports a step that leaves its state non-finite, and stops there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScene = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml";

TEST(SceneWorldFailure, FiniteStepsReportNothing) {
  const SceneModel m = Compile(kScene);
  SceneWorld world(m, Kinematics(m).Initial(), WorldSettings{1e-3});
  for (int i = 0; i < 100; ++i) world.Step();
  EXPECT_EQ(world.Failure(), "");
  EXPECT_EQ(world.step_count(), 100);
}

// A hook spun at 1e300 rad/s about a skew axis: its gyroscopic moment w x I w (1e600 N m)
// overflows. The step is reported, and nothing steps on from there.
TEST(SceneWorldFailure, ANonFiniteStateIsReportedAndFreezesTheWorld) {
  const SceneModel m = Compile(kScene);
  const int hook = m.FindBody("crane.main_hook");
  ASSERT_GE(hook, 0);
  SceneWorld world(m, Kinematics(m).Initial(), WorldSettings{1e-3});
  world.Step();
  ASSERT_EQ(world.Failure(), "");
  world.SetBodyVelocity(hook, Eigen::Vector3d::Zero(), Eigen::Vector3d(1e300, 1e300, 0));
  world.Step();
  world.Step();
  const std::string failure = world.Failure();
  EXPECT_EQ(failure.rfind("the state became non-finite at t = 0.002000 s (", 0), 0u) << failure;
  const int64_t steps = world.step_count();
  world.Step();
  EXPECT_EQ(world.step_count(), steps);
  EXPECT_EQ(world.Failure(), failure);
}

}  // namespace
}  // namespace liftplan
