// Statics from a scene whose initial geometry misses an extra coupling by metres: the warm start
// is assembled onto the coupling first (Problem::AssembleCouplings), so the stiff rows of a
// spreader bar pinned to two hooks do not throw the bodies apart.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

// The main spreader's second lug moved to the bar's origin: the bar then holds the main hooks
// 6 m apart under upper blocks 12 m apart, so both tackles lean in. It used to end in exit 3
// with a residual of 7e10 N.
TEST(StaticsAssembly, ASpreaderCouplingMetresFromItsHookIsClosedBeforeNewton) {
  const SceneModel m =
      Compile(kScenes + "/sheer_leg_platform.yaml",
              {"rigging.spreader_main.couplings.to_main_sb={to: sheer_leg.main_sb, at: eye, "
               "joint: pinned}"});
  ASSERT_FALSE(m.bodies.empty());
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(0);
  ASSERT_EQ(steps.size(), 1u);
  const StaticsResult& s = steps[0].statics;
  ASSERT_TRUE(s.converged) << s.failure;
  const int bar = m.FindBody("spreader_main");
  const int ps = m.FindBody("sheer_leg.main_ps");
  const int sb = m.FindBody("sheer_leg.main_sb");
  const auto eye = [&](int hook) {
    for (const Vertex& v : m.bodies[hook].vertices) {
      if (v.name == "eye") return s.poses[hook].Apply(v.p_B);
    }
    return Eigen::Vector3d(Eigen::Vector3d::Constant(1e9));
  };
  // The starboard hook's eye sits on the bar's origin, 6 m from the port hook's eye.
  EXPECT_NEAR((eye(sb) - s.poses[bar].p).norm(), 0.0, 1e-6);
  EXPECT_NEAR((eye(ps) - eye(sb)).norm(), 6.0 * std::hypot(1.0, 0.5 / 6.0), 1e-3);
  // Both tackles lean in towards each other, so their pulls across cancel: the hooks hang
  // inside the upper blocks at y = +/-6 m. The topside hangs from the bar's ends about its
  // origin, now at the starboard hook, which carries most of it and hangs nearly plumb; the
  // port hook carries little and is drawn far in.
  EXPECT_LT(s.poses[ps].p.y(), 6.0 - 3.0);
  EXPECT_GT(s.poses[sb].p.y(), -6.0);
  EXPECT_LT(s.poses[sb].p.y(), -6.0 + 1.0);
}

}  // namespace
}  // namespace liftplan
