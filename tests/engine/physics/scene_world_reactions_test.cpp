// SceneWorld's joint and base reactions (Newton-Euler over each multibody tree, scene_world.h):
// against hand calculations at rest and against statics for the four-hook sheer leg.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/";
const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";

// How far a wrench is from a reference, relative to the reference's size.
double Relative(const Eigen::Vector3d& value, const Eigen::Vector3d& reference) {
  return (value - reference).norm() / reference.norm();
}

// A box fixed to the vessel by a bracket 2 m aft of its COG (a Bullet fixed constraint) and a
// ball hanging at rest from a pin 5 m above its COG (three pin rows).
TEST(SceneWorldReactions, FixedAndPinnedToTheVesselCarryWeightAndMoment) {
  const SceneModel m = Compile(kData + "engine/engine_fixed_bracket.yaml");
  const Kinematics kin(m);
  SceneWorld world(m, kin.Initial(), WorldSettings{1e-3});
  for (int i = 0; i < 200; ++i) world.Step();
  const int box = m.FindBody("box");
  const int ball = m.FindBody("ball");
  const double g = m.gravity;

  const Wrench bracket = world.CouplingReaction(box);
  const double w_box = 10000.0 * g;
  EXPECT_LT((bracket.point - Eigen::Vector3d(0, 0, 10)).norm(), 1e-6);
  EXPECT_LT(Relative(bracket.force, Eigen::Vector3d(0, 0, w_box)), 1e-6);
  // The bracket holds the weight's moment about itself: (r_cog - o) x (0, 0, -W) = (0, 2 W, 0).
  EXPECT_LT(Relative(bracket.moment, Eigen::Vector3d(0, -2.0 * w_box, 0)), 1e-6);

  const Wrench pin = world.CouplingReaction(ball);
  const double w_ball = 4000.0 * g;
  EXPECT_LT((pin.point - Eigen::Vector3d(10, 0, 20)).norm(), 1e-6);
  EXPECT_LT(Relative(pin.force, Eigen::Vector3d(0, 0, w_ball)), 1e-6);
  EXPECT_LT(pin.moment.norm(), 1e-6 * w_ball);
  std::printf("[measured] bracket %.3f N, %.3f N*m; pin %.3f N (weights %.3f, %.3f N)\n",
              bracket.force.z(), bracket.moment.y(), pin.force.z(), w_box, w_ball);
}

// The sheer leg hanging after luff-back, settled in the time domain from the statics
// equilibrium: the spreader bars' pins, the A-frame's and jib's couplings (drive moments
// included) and the crane's base reaction agree with statics.
TEST(SceneWorldReactions, SheerLegPinsDrivesAndBaseMatchStatics) {
  SceneModel m = Compile(kScenes + "sheer_leg_platform.yaml");
  for (Body& b : m.bodies) b.supports.vertices.clear();  // the topside hangs in this step
  int step = -1;
  for (size_t i = 0; i < m.plan.size(); ++i) {
    if (m.plan[i].name == "luff-back") step = static_cast<int>(i);
  }
  ASSERT_GE(step, 0);
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(step);
  ASSERT_TRUE(steps.back().statics.converged);
  const StaticsResult& st = steps.back().statics;

  SceneWorld world(m, plan.configuration(), WorldSettings{1e-3});
  for (const PlanStep::TuggerTension& t : m.plan[1].tuggers) {
    world.SetTuggerTension(t.rope, t.tension);  // the lift-off step's tugger tensions hold
  }
  world.SetSettlingDamping(2.0);
  for (int i = 0; i < 4000; ++i) world.Step();

  for (const char* name : {"spreader_main", "spreader_top", "sheer_leg.aframe", "sheer_leg.jib"}) {
    const int b = m.FindBody(name);
    const Wrench w = world.CouplingReaction(b);
    const Wrench& s = st.couplings[static_cast<size_t>(b)];
    std::printf("[measured] %s: force %.4f %% off statics (%.0f kN), moment %.4f %% off\n", name,
                100 * Relative(w.force, s.force), s.force.norm() / 1e3,
                s.moment.norm() > 1 ? 100 * Relative(w.moment, s.moment) : 0.0);
    EXPECT_LT((w.point - s.point).norm(), 1e-3) << name;
    EXPECT_LT(Relative(w.force, s.force), 2e-3) << name;
    if (s.moment.norm() > 1e-3 * s.force.norm()) {
      EXPECT_LT(Relative(w.moment, s.moment), 2e-3) << name;
    }
  }
  for (size_t i = 0; i < st.extra_couplings.size(); ++i) {
    const Wrench w = world.ExtraCouplingReaction(static_cast<int>(i));
    const Wrench& s = st.extra_couplings[i];
    std::printf("[measured] extra coupling %zu: force %.4f %% off statics (%.0f kN)\n", i,
                100 * Relative(w.force, s.force), s.force.norm() / 1e3);
    EXPECT_LT(Relative(w.force, s.force), 2e-3);
  }
  // The A-frame and jib drives (the crane is driven: its parts move by their drives alone) hold
  // the moments statics finds.
  for (const char* name : {"sheer_leg.aframe_luff", "sheer_leg.jib_luff"}) {
    const int a = m.FindActuator(name);
    ASSERT_GE(a, 0) << name;
    const double statics = st.actuator_load[static_cast<size_t>(a)];
    std::printf("[measured] %s: %.1f kN*m vs statics %.1f kN*m\n", name,
                world.ActuatorLoad(a) / 1e3, statics / 1e3);
    EXPECT_LT(std::abs(world.ActuatorLoad(a) - statics), 2e-3 * std::abs(statics)) << name;
  }
  const Wrench base = world.BaseReaction(0);
  const Wrench& sb = st.bases[0];
  EXPECT_LT(Relative(base.force, sb.force), 2e-3);
  EXPECT_LT(Relative(base.moment, sb.moment), 2e-3);
}

}  // namespace
}  // namespace liftplan
