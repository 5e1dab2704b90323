// Coulomb friction at support points by return mapping (engine/statics/diagnosis.cpp ReturnMap,
// the last resort of engine/statics/statics.cpp when the friction active set does not settle):
// the law itself against its closed form, and the two sheer-leg cases it solves.
// - The corner heel +3 deg, trim +2 deg, mass -10 %: at 'lift-off' the topside lifts clear of
//   the jacket. While it leaves, the legs that still touch slide with friction capped at mu N
//   along their slide; the answer is the hanging equilibrium, with every leg above the jacket.
// - sling_main_ps 60 mm short, the topside standing on the jacket at 'rig': a leg that stood on
//   the jacket lifts and lands again during the solve. Its stick spring, uncapped, held it
//   with 680 MN at a normal force of 7e-6 N (the force jumped at the landing and the
//   pseudo-transient steps cycled); capped at mu N it settles. The jacket's friction on the
//   topside is then within mu times its normal force, and the short sling carries more than
//   the nominal one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/statics/problem.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using statics_detail::Contact;
using statics_detail::Friction;
using statics_detail::ReturnMap;

const std::string kSheerLeg = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml";

SceneModel Load(const std::vector<std::string>& sets) { return Compile(kSheerLeg, sets); }

// The plan up to and including step `name`.
std::vector<StepResult> RunTo(StaticPlan& plan, const SceneModel& m, const std::string& name) {
  int last = -1;
  for (size_t i = 0; i < m.plan.size(); ++i) {
    if (m.plan[i].name == name) last = static_cast<int>(i);
  }
  EXPECT_GE(last, 0) << name;
  return plan.Run(last);
}

TEST(StaticsReturnMap, InsideTheConeTheStickSpringHolds) {
  const double kt = 2e9, mu = 0.3, normal = 1e6;  // cone: 3e5 N, 1.5e-4 m of slide
  const Friction f = ReturnMap(Vector2d(1e-4, -0.5e-4), kt, mu, normal, nullptr);
  EXPECT_FALSE(f.slip);
  EXPECT_NEAR(f.force.x(), -2e5, 1e-6);
  EXPECT_NEAR(f.force.y(), 1e5, 1e-6);
  EXPECT_NEAR(f.energy, 0.5 * kt * (1e-8 + 0.25e-8), 1e-9);
}

TEST(StaticsReturnMap, BeyondTheConeItSlidesWithMuNAgainstTheTrialForce) {
  const double kt = 2e9, mu = 0.3, normal = 1e6;
  const Vector2d slide(0.3, 0.4);  // 0.5 m: the trial force is 1e9 N, far outside the cone
  const Friction f = ReturnMap(slide, kt, mu, normal, nullptr);
  EXPECT_TRUE(f.slip);
  EXPECT_NEAR(f.force.norm(), mu * normal, 1e-6);
  EXPECT_NEAR(f.force.x(), -0.6 * mu * normal, 1e-6);  // along -slide, the trial force
  EXPECT_NEAR(f.force.y(), -0.8 * mu * normal, 1e-6);
  // Elastic up to the cone, then the work of mu N over the rest of the slide.
  const double s0 = mu * normal / kt;
  EXPECT_NEAR(f.energy, 0.5 * kt * s0 * s0 + mu * normal * (0.5 - s0), 1e-6);
  // The energy's slope along the slide is the friction force (a gradient at fixed N).
  const double h = 1e-6;
  const double de = ReturnMap(slide * (1.0 + h / 0.5), kt, mu, normal, nullptr).energy -
                    ReturnMap(slide * (1.0 - h / 0.5), kt, mu, normal, nullptr).energy;
  EXPECT_NEAR(de / (2.0 * h), mu * normal, 1e-3 * mu * normal);
}

TEST(StaticsReturnMap, ContinuousAtTheConeAndAtLiftOffAndBackToStick) {
  const double kt = 2e9, mu = 0.3, normal = 1e6;
  const double s0 = mu * normal / kt;
  const Friction in = ReturnMap(Vector2d(s0 * (1.0 - 1e-9), 0.0), kt, mu, normal, nullptr);
  const Friction out = ReturnMap(Vector2d(s0 * (1.0 + 1e-9), 0.0), kt, mu, normal, nullptr);
  EXPECT_FALSE(in.slip);
  EXPECT_TRUE(out.slip);
  EXPECT_NEAR(in.force.x(), out.force.x(), 1e-6 * mu * normal);
  EXPECT_NEAR(in.energy, out.energy, 1e-6 * mu * normal * s0);
  // As the normal force goes to zero (a point lifting off) so does friction: no jump to the
  // open contact's zero.
  const Friction lifting = ReturnMap(Vector2d(0.34, 0.0), kt, mu, 7e-6, nullptr);
  EXPECT_LE(lifting.force.norm(), mu * 7e-6 * (1.0 + 1e-12));
  const Friction off = ReturnMap(Vector2d(0.34, 0.0), kt, mu, -1.0, nullptr);
  EXPECT_EQ(off.force.norm(), 0.0);
  // A point that slid sticks again once its slide from the anchor falls back inside the cone
  // (the law has no memory within a solve but its anchor).
  const Friction back = ReturnMap(Vector2d(0.5 * s0, 0.0), kt, mu, normal, nullptr);
  EXPECT_FALSE(back.slip);
  EXPECT_NEAR(back.force.x(), -0.5 * mu * normal, 1e-6);
}

TEST(StaticsReturnMap, AFrozenBranchKeepsStickOrSlip) {
  const double kt = 2e9, mu = 0.3, normal = 1e6;
  const Contact stick = Contact::kStick, slip = Contact::kSlip;
  const Friction held = ReturnMap(Vector2d(1e-3, 0.0), kt, mu, normal, &stick);
  EXPECT_FALSE(held.slip);
  EXPECT_NEAR(held.force.x(), -kt * 1e-3, 1e-6);
  const Friction sliding = ReturnMap(Vector2d(1e-5, 0.0), kt, mu, normal, &slip);
  EXPECT_TRUE(sliding.slip);
  EXPECT_NEAR(sliding.force.x(), -mu * normal, 1e-6);
}

// The lowest support leg of `body` above its plane (m; negative: it presses in), and the sum of
// the normal forces k d over the legs that press in.
struct Legs {
  double lowest_clearance = std::numeric_limits<double>::infinity();
  double normal = 0.0;
};
Legs LegsOf(const SceneModel& m, const StaticsResult& r, int body, double height) {
  Legs out;
  const Body::Supports& sup = m.bodies[body].supports;
  for (int v : sup.vertices) {
    const Vector3d p = r.poses[body].Apply(m.bodies[body].vertices[v].p_B);
    out.lowest_clearance = std::min(out.lowest_clearance, p.z() - height);
    out.normal += sup.stiffness * std::max(height - p.z(), 0.0);
  }
  return out;
}

// The corner's 'lift-off' solved from the plan's 'rig' (its equilibrium and inputs), as the
// plan's first solve of the step does: the plan's checks along the move are not what this
// tests (the envelope test runs the whole plan).
TEST(StaticsSupportFriction, SheerLegCornerLiftsTheTopsideClearOfTheJacket) {
  const SceneModel base = Load({});
  const int topside = base.FindBody("topside");
  ASSERT_GE(topside, 0);
  char mass[64];
  std::snprintf(mass, sizeof mass, "loads.topside.mass=%.9g kg", 0.9 * base.bodies[topside].mass);
  const SceneModel m = Load({"vessel.heel=3 deg", "vessel.trim=2 deg", mass});
  StaticPlan plan(m);
  const std::vector<StepResult> rig = RunTo(plan, m, "rig");
  ASSERT_EQ(rig.size(), 1u);
  ASSERT_TRUE(rig.back().statics.converged) << rig.back().statics.failure;
  const PlanStep& step = m.plan.at(1);
  ASSERT_EQ(step.name, "lift-off");
  std::vector<StaticsTarget> targets = rig.back().targets;
  for (const PlanStep::Setting& set : step.set) {
    for (StaticsTarget& t : targets) {
      if (t.controller == set.controller) t.value = set.value;
    }
  }
  std::vector<bool> active;
  std::vector<double> tension;
  for (size_t k = 0; k < m.ropes.size(); ++k) {
    active.push_back(rig.back().statics.ropes[k].active);
    tension.push_back(m.ropes[k].tension);
  }
  for (const PlanStep::TuggerTension& t : step.tuggers) tension[t.rope] = t.tension;
  const StaticsSolver solver(m);
  Configuration config = plan.configuration();
  const StaticsResult r =
      solver.Solve(config, targets, active, tension, rig.back().statics.constraint_forces);
  ASSERT_TRUE(r.converged) << r.failure;
  // It hangs clear: the jacket carries nothing and every leg is above its top.
  EXPECT_EQ(r.support_reaction[topside], 0.0);
  const Legs legs = LegsOf(m, r, topside, m.bodies[topside].supports.height);
  EXPECT_GT(legs.lowest_clearance, 0.0);
  std::printf(
      "[measured] lift-off at heel 3, trim 2 deg, 810 t: lowest leg %.3f m above the "
      "jacket, %d iterations\n",
      legs.lowest_clearance, r.iterations);
  // Hanging clear, it is the equilibrium without the jacket: solved again from there with no
  // support plane, nothing moves.
  Configuration again = config;
  const std::vector<double> heights(m.bodies.size(), std::nan(""));
  const StaticsResult free =
      solver.Solve(again, targets, active, tension, r.constraint_forces, heights);
  ASSERT_TRUE(free.converged) << free.failure;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    EXPECT_LT((free.poses[b].p - r.poses[b].p).norm(), 1e-6) << m.bodies[b].name;
  }
}

TEST(StaticsSupportFriction, SheerLegShortSlingRigsWithFrictionWithinTheCone) {
  const SceneModel nominal = Load({});
  const SceneModel m = Load({"rigging.sling_main_ps.length=10.94 m"});
  StaticPlan plan(m), nominal_plan(nominal);
  const std::vector<StepResult> steps = RunTo(plan, m, "rig");
  const std::vector<StepResult> reference = RunTo(nominal_plan, nominal, "rig");
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_EQ(reference.size(), 1u);
  const StaticsResult& r = steps.back().statics;
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_TRUE(reference.back().statics.converged);
  const int topside = m.FindBody("topside");
  const double height = m.bodies[topside].supports.height;
  // It stands on the jacket: the normal forces of the legs that press in are its reaction.
  const Legs legs = LegsOf(m, r, topside, height);
  EXPECT_GT(r.support_reaction[topside], 0.0);
  EXPECT_NEAR(legs.normal, r.support_reaction[topside], 1e-9 * r.support_reaction[topside]);
  // What the jacket holds sideways is what gravity, slings and tuggers leave on the topside:
  // within mu times the normal force (Coulomb, summed over the legs).
  const Kinematics kin(m);
  Vector3d applied = m.bodies[topside].mass * GravityInVessel(m);
  for (size_t k = 0; k < m.ropes.size(); ++k) {
    const Rope& rope = m.ropes[k];
    const RopePoint& end = rope.path.back();
    if (end.body != topside || end.kind != RopePoint::Kind::kThimble) continue;
    const RopePoint& from = rope.path[rope.path.size() - 2];
    const Vector3d pad = kin.VertexPosition(r.poses, topside, end.index);
    const Vector3d towards = kin.VertexPosition(r.poses, from.body, from.index);
    applied += r.ropes[k].line_tension * (towards - pad).normalized();
    // Half of the sling's weight hangs at the pad (the rope-weight lumps of problem.h).
    applied += 0.5 * rope.weight * rope.parts * (towards - pad).norm() * GravityInVessel(m);
  }
  const double sideways = std::hypot(applied.x(), applied.y());
  const double mu = StaticsSettings{}.support_friction;
  EXPECT_LE(sideways, mu * r.support_reaction[topside] * (1.0 + 1e-6));
  // Vertically too the jacket carries what the rest leaves (to the force tolerance).
  EXPECT_NEAR(applied.z() + r.support_reaction[topside], 0.0, 1e-6 * r.support_reaction[topside]);
  // The sling 60 mm short takes more of the topside than the nominal one.
  const int sling = m.FindRope("sling_main_ps");
  ASSERT_GE(sling, 0);
  EXPECT_GT(r.ropes[sling].line_tension, reference.back().statics.ropes[sling].line_tension);
  std::printf(
      "[measured] rig with sling_main_ps 10.94 m: %.0f kN (nominal %.0f kN), jacket "
      "%.0f kN sideways of %.0f kN normal, %d iterations\n",
      r.ropes[sling].line_tension / 1e3, reference.back().statics.ropes[sling].line_tension / 1e3,
      sideways / 1e3, r.support_reaction[topside] / 1e3, r.iterations);
}

}  // namespace
}  // namespace liftplan
