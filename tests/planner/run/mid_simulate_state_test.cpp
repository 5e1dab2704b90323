// A state taken from the middle of a time-domain run goes through the very functions a statics
// equilibrium goes through: the limit checks (planner/checks/checks.h) and the renderer
// (render/renderer.h), by way of the one state type (engine/statics/scene_state.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/physics/scene_world.h"
#include "planner/checks/checks.h"
#include "planner/run/simulate.h"
#include "planner/run/static_plan.h"
#include "render/renderer.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

TEST(MidSimulateState, IsCheckedAndRenderedLikeAStaticsEquilibrium) {
  const SceneModel model = Compile(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/knuckle_boom.yaml");
  ASSERT_GE(model.plan.size(), 2u);
  StaticPlan plan(model);
  const StepResult first = plan.RunStep(0);
  ASSERT_TRUE(first.statics.converged);
  SceneWorld world(model, plan.configuration(), WorldSettings{1e-3});
  const StepResult second = plan.RunStep(1);
  ASSERT_TRUE(second.statics.converged);
  // The second step's move, half done: every actuator on its way to the step's value.
  for (size_t a = 0; a < model.actuators.size(); ++a) {
    world.SetActuatorTarget(static_cast<int>(a), second.statics.actuator_value[a]);
  }
  for (int n = 0; n < 1500; ++n) world.Step();
  ASSERT_EQ(world.Failure(), "");
  std::vector<bool> active;
  for (const RopeState& r : second.statics.ropes) active.push_back(r.active);
  const SceneState mid = SampleWorld(model, world, active);
  EXPECT_DOUBLE_EQ(mid.time_sec, world.time_sec());
  int moving = 0;
  for (size_t a = 0; a < model.actuators.size(); ++a) {
    const double from = first.statics.actuator_value[a], to = second.statics.actuator_value[a];
    if (from != to && mid.actuator_value[a] != to) ++moving;
  }
  ASSERT_GT(moving, 0) << "the sample is not in the middle of the move";

  // Checks: the same checks as the step's equilibrium, on the world's own numbers.
  const StepChecker checker(model);
  const std::vector<CheckResult> at_mid = checker.Check(mid, second.lifts);
  const std::vector<CheckResult> at_end = checker.Check(StateOf(second.statics), second.lifts);
  ASSERT_EQ(at_mid.size(), at_end.size());
  for (size_t i = 0; i < at_mid.size(); ++i) {
    EXPECT_EQ(at_mid[i].kind, at_end[i].kind);
    EXPECT_EQ(at_mid[i].subject, at_end[i].subject);
    EXPECT_TRUE(std::isfinite(at_mid[i].value)) << at_mid[i].kind << " " << at_mid[i].subject;
    if (at_mid[i].kind == "slack_rope") {
      const int r = model.FindRope(at_mid[i].subject);
      ASSERT_GE(r, 0);
      EXPECT_EQ(at_mid[i].value, world.RopeLineTension(r));
    }
  }
  // The statics path gives the very numbers the step reported.
  ASSERT_EQ(at_end.size(), second.checks.size());
  for (size_t i = 0; i < at_end.size(); ++i) EXPECT_EQ(at_end[i].value, second.checks[i].value);

  // Rendering: the rope spans follow the world's poses, and the picture differs from the
  // step's end state.
  const RenderState rs_mid = MakeRenderState(model, mid, "mid-move");
  const RenderState rs_end = MakeRenderState(model, second.statics, "end of step");
  ASSERT_EQ(rs_mid.poses.size(), model.bodies.size());
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    EXPECT_EQ(rs_mid.poses[b].p, world.BodyPose(static_cast<int>(b)).p);
  }
  Renderer renderer(model);
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.labels = false;
  o.fixed_camera = true;
  o.camera = renderer.AutoCamera(rs_end, o);
  Image a, b;
  std::string error;
  ASSERT_TRUE(renderer.Render(rs_mid, o, a, error)) << error;
  ASSERT_TRUE(renderer.Render(rs_end, o, b, error)) << error;
  EXPECT_NE(a.rgb, b.rgb);
}

}  // namespace
}  // namespace liftplan
