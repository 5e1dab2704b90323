// The MuJoCo model of the benchmark (tests/benchmarks/mujoco_lift.h) is the scene's lift: from
// the sheer leg's luff-back equilibrium, disturbed and damped, MuJoCo settles where liftplan's
// statics put every hook, spreader and the topside, with the same line tensions; and its tendon
// force is EA / L0 times the stretch that MuJoCo's own tendon length gives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planner/run/static_plan.h"
#include "tests/benchmarks/mujoco_lift.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

struct LuffBack {
  SceneModel model;
  StaticsResult statics;
};

// The topside hanging after the plan's luff-back step, its jacket supports left out (as the
// benchmark).
const LuffBack& Hanging() {
  static const LuffBack* s = [] {
    auto* r = new LuffBack;
    r->model = Compile(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml");
    for (Body& b : r->model.bodies) b.supports.vertices.clear();
    int step = -1;
    for (size_t i = 0; i < r->model.plan.size(); ++i) {
      if (r->model.plan[i].name == "luff-back") step = static_cast<int>(i);
    }
    StaticPlan plan(r->model);
    r->statics = plan.Run(step).back().statics;
    return r;
  }();
  return *s;
}

// Disturbed (every tree's root pushed at 0.37 m/s) and settled under viscous damping of 1 / s
// on every DOF for 60 s: where it comes to rest is, to 0.1 micrometres, where 120 s of settling
// from the undisturbed state takes it.
void Settle(MujocoLift& mj) {
  mj.SetSettlingDamping(1.0);
  mj.PushRoots(Eigen::Vector3d(0.3, -0.2, 0.1));
  while (mj.Time() < 60.0) mj.Step();
}

bool Floating(const SceneModel& model, size_t b) {
  return model.bodies[b].role != BodyRole::kCranePart;
}

// Tolerances. At the statics state itself MuJoCo's tendon tensions are the statics' to 2e-8, and
// MuJoCo then settles 1.5 micrometres away, with the tackles' tensions 2.2e-5 (main) and 4e-6
// (top) lower: the rope weight of a tackle's lower span is lumped by SceneWorld, and so by the
// MuJoCo model, over the span from the sheave's tangent point, but by statics over the span from
// the sheave's centre, 89 N more on each main hook (0.02 % of the hook's load); the slings
// agree to 1e-8. Statics itself is converged to 0.1 N. So 10 micrometres and 5e-5 of the
// tension: above that difference, and far below what a wrong mass, COG, stiffness or rope weight
// does (the tackles stretch by 0.3 m, and MuJoCo's default limit stiffness alone moves the
// bodies by 8 cm, the next test).
constexpr double kPositionTolerance = 1e-5;  // m
constexpr double kTensionTolerance = 5e-5;   // relative

TEST(MujocoEquivalence, SheerLegSettlesWhereStaticsPutsIt) {
  const LuffBack& s = Hanging();
  ASSERT_TRUE(s.statics.converged) << s.statics.failure;
  MujocoLift mj(s.model, MujocoLiftStateOf(s.statics), 1e-3);
  Settle(mj);
  int ropes = 0;
  for (size_t r = 0; r < s.model.ropes.size(); ++r) {
    if (s.model.ropes[r].kind == Rope::Kind::kTugger) continue;
    const double expected = s.statics.ropes[r].line_tension;
    ASSERT_GT(expected, 1e5) << s.model.ropes[r].name;
    EXPECT_NEAR(mj.LineTension(static_cast<int>(r)), expected, kTensionTolerance * expected)
        << s.model.ropes[r].name;
    ++ropes;
  }
  EXPECT_EQ(ropes, 8);  // four tackles, four slings
  int bodies = 0;
  for (size_t b = 0; b < s.model.bodies.size(); ++b) {
    if (!Floating(s.model, b)) continue;
    const Eigen::Vector3d mine = mj.BodyPosition(static_cast<int>(b));
    EXPECT_LT((mine - s.statics.poses[b].p).norm(), kPositionTolerance)
        << s.model.bodies[b].name << ": MuJoCo " << mine.transpose() << ", statics "
        << s.statics.poses[b].p.transpose();
    ++bodies;
  }
  EXPECT_EQ(bodies, 7);  // four hooks, two spreader bars, the topside
}

// The rescaled solreflimit is what makes the tendon a rope: with MuJoCo's default (0.02, 1) the
// same model settles 8 cm away, since its limits are far stiffer than EA / L0.
TEST(MujocoEquivalence, MujocoDefaultLimitStiffnessIsNotTheRopes) {
  const LuffBack& s = Hanging();
  ASSERT_TRUE(s.statics.converged) << s.statics.failure;
  MujocoLift mj(s.model, MujocoLiftStateOf(s.statics), 1e-3);
  mj.UseDefaultSolref();
  Settle(mj);
  double furthest = 0.0;
  for (size_t b = 0; b < s.model.bodies.size(); ++b) {
    if (!Floating(s.model, b)) continue;
    furthest =
        std::max(furthest, (mj.BodyPosition(static_cast<int>(b)) - s.statics.poses[b].p).norm());
  }
  EXPECT_GT(furthest, 0.01);  // m
}

// T = k x stretch from MuJoCo's own tendon length l: the main tackle's line length is
// c + m l (c the rest of its path, m = 8 parts), its stretch that less L0, k = EA / L0.
TEST(MujocoEquivalence, TackleTensionIsStiffnessTimesTheTendonsStretch) {
  const LuffBack& s = Hanging();
  ASSERT_TRUE(s.statics.converged) << s.statics.failure;
  MujocoLift mj(s.model, MujocoLiftStateOf(s.statics), 1e-3);
  Settle(mj);
  int rope = -1;
  for (size_t r = 0; r < s.model.ropes.size(); ++r) {
    if (s.model.ropes[r].name == "sheer_leg.main_tackle_ps") rope = static_cast<int>(r);
  }
  ASSERT_GE(rope, 0);
  const MujocoTendon& t = mj.Tendon(rope);
  ASSERT_EQ(t.multiplicity, 8);
  const double ea = s.model.ropes[rope].ea;
  const double stretch = t.fixed + t.multiplicity * mj.TendonLength(rope) - t.unstretched;
  EXPECT_GT(stretch, 0.05);  // m: a real stretch, not a rope at its rest length
  EXPECT_NEAR(mj.LineTension(rope), ea / t.unstretched * stretch,
              1e-6 * ea / t.unstretched * stretch);
}

}  // namespace
}  // namespace liftplan
