// Slack slings and displaced starts. A four-hook lift (tests/data/statics/statics_four_hook.yaml)
// whose sling goes slack from a taut start, and comes taut again from a slack one, each in at most
// 30 Newton iterations and equal to an independent minimisation of the potential energy
// (tests/engine/statics/statics_four_hook_energy.h). The sheer leg's hanging bodies, each displaced
// 5 m and turned 10 deg from their equilibrium, come back to the same equilibrium within 1e-6 m
// (all seven: the main hook off the pin to the main bar and the main bar itself by way of the
// pseudo-transient steps of engine/statics/solver.cpp). Each fixture solves its
// reference once; under the sanitizers (Debug, -O1) the displaced starts are those of the topside,
// one hook and one spreader bar only.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "planner/run/static_plan.h"
#include "tests/engine/statics/statics_four_hook_energy.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

using Eigen::Vector3d;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCoarse = true;
#else
constexpr bool kCoarse = false;
#endif

constexpr double kPi = 3.14159265358979323846;
const std::string kFourHook =
    std::string(LIFTPLAN_TEST_DATA_DIR) + "/statics/statics_four_hook.yaml";
const char* const kSlings[4] = {"sling_a1", "sling_a2", "sling_b1", "sling_b2"};
const char* const kFourHookBodies[3] = {"spreader_a", "spreader_b", "module"};

SceneModel Load(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, overrides, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

// The independent minimum for sling_a1 `a1` m long (the others 8 m), from the same guess as
// the taut case of statics_test.cpp.
Eigen::VectorXd Independent(FourHookEnergy& e, double a1) {
  e.L_sling[0] = a1;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(18);
  x.segment<3>(0) = Vector3d(-6, 0, 20);
  x.segment<3>(6) = Vector3d(6, 0, 20);
  x.segment<3>(12) = Vector3d(0, 0, 11.5);
  return e.Minimize(x);
}

void ExpectEqualsIndependent(const SceneModel& m, const StaticsResult& s, double a1) {
  FourHookEnergy e;
  const Eigen::VectorXd x = Independent(e, a1);
  for (int b = 0; b < 3; ++b) {
    EXPECT_LT((s.poses[m.FindBody(kFourHookBodies[b])].p - x.segment<3>(6 * b)).norm(), 1e-3)
        << kFourHookBodies[b];
  }
  for (int i = 0; i < 4; ++i) {
    const double mine = s.ropes[m.FindRope(kSlings[i])].line_tension;
    const double theirs = e.SlingTension(x, i);
    if (theirs == 0.0) {
      EXPECT_EQ(mine, 0.0) << kSlings[i];
      EXPECT_TRUE(s.ropes[m.FindRope(kSlings[i])].slack) << kSlings[i];
    } else {
      EXPECT_NEAR(mine, theirs, 5e-3 * theirs) << kSlings[i];
    }
  }
}

// sling_a1 300 mm longer than the others: the 200 t module hangs on three slings (it stretches
// about 40 mm under its share), so a1 carries nothing.
constexpr double kLong = 8.3;

// From the taut equilibrium, sling_a1 is paid out by 300 mm: it goes slack.
TEST(StaticsSlack, ASlingGoesSlackFromATautStartWithinThirtyIterations) {
  const SceneModel taut = Load(kFourHook);
  const SceneModel longer = Load(kFourHook, {"rigging.sling_a1.length=8.3 m"});
  StaticPlan plan(taut);
  const StaticsResult start = plan.Run(0).back().statics;
  ASSERT_TRUE(start.converged) << start.failure;
  ASSERT_GT(start.ropes[taut.FindRope("sling_a1")].line_tension, 0.0);
  Configuration config = plan.configuration();
  const StaticsSolver solver(longer);
  const StaticsResult s = solver.Solve(config, {}, {}, {}, start.constraint_forces);
  ASSERT_TRUE(s.converged) << s.failure;
  std::printf("[measured] sling_a1 goes slack in %d iterations\n", s.iterations);
  EXPECT_LE(s.iterations, 30);
  EXPECT_EQ(s.continuation_parts, 0);
  EXPECT_EQ(s.ropes[longer.FindRope("sling_a1")].line_tension, 0.0);
  ExpectEqualsIndependent(longer, s, kLong);
}

// From the equilibrium with sling_a1 slack, it is shortened back to 8 m: it takes up load.
TEST(StaticsSlack, ASlackSlingBecomesTautWithinThirtyIterations) {
  const SceneModel taut = Load(kFourHook);
  const SceneModel longer = Load(kFourHook, {"rigging.sling_a1.length=8.3 m"});
  StaticPlan plan(longer);
  const StaticsResult start = plan.Run(0).back().statics;
  ASSERT_TRUE(start.converged) << start.failure;
  ASSERT_EQ(start.ropes[longer.FindRope("sling_a1")].line_tension, 0.0);
  Configuration config = plan.configuration();
  const StaticsSolver solver(taut);
  const StaticsResult s = solver.Solve(config, {}, {}, {}, start.constraint_forces);
  ASSERT_TRUE(s.converged) << s.failure;
  std::printf("[measured] sling_a1 comes taut in %d iterations\n", s.iterations);
  EXPECT_LE(s.iterations, 30);
  EXPECT_EQ(s.continuation_parts, 0);
  EXPECT_GT(s.ropes[taut.FindRope("sling_a1")].line_tension, 0.0);
  ExpectEqualsIndependent(taut, s, 8.0);
}

// --- The sheer leg from displaced starts ------------------------------------------------------

// The sheer leg at 'hoist-to-clearance' (the topside hanging on four hooks, two spreader bars
// and four slings, held by two tuggers), solved once by the plan; the attachments, tugger
// tensions and supports in force there.
class SheerLegDisplaced : public testing::Test {
 protected:
  struct Reference {
    SceneModel model;
    StepResult step;
    Configuration config;
    std::vector<bool> active;
    std::vector<double> tension, support;
  };
  static void SetUpTestSuite() {
    ref_ = new Reference;
    ref_->model = Load(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/sheer_leg_platform.yaml");
    const SceneModel& m = ref_->model;
    int hoisted = -1;
    for (size_t i = 0; i < m.plan.size(); ++i) {
      if (m.plan[i].name == "hoist-to-clearance") hoisted = static_cast<int>(i);
    }
    ASSERT_GE(hoisted, 0);
    StaticPlan plan(m);
    ref_->step = plan.Run(hoisted).back();
    ref_->config = plan.configuration();
    for (const Rope& r : m.ropes) {
      ref_->active.push_back(r.initially_active);
      ref_->tension.push_back(r.tension);
    }
    for (const Body& b : m.bodies) {
      ref_->support.push_back(b.supports.vertices.empty() ? std::nan("") : b.supports.height);
    }
    for (int i = 0; i <= hoisted; ++i) {
      for (int r : m.plan[i].attach) ref_->active[r] = true;
      for (int r : m.plan[i].detach) ref_->active[r] = false;
      for (const PlanStep::TuggerTension& t : m.plan[i].tuggers) ref_->tension[t.rope] = t.tension;
      for (const PlanStep::SupportHeight& h : m.plan[i].supports) {
        ref_->support[h.body] = h.remove ? std::nan("") : h.height;
      }
    }
  }
  static void TearDownTestSuite() {
    delete ref_;
    ref_ = nullptr;
  }

  // Body `b`'s free coupling coordinates moved by 5 m along (3, 0, 4) / 5 (aft-up: away from
  // the jacket below) and turned by 10 deg about (1, 1, 1) / sqrt 3; then solved.
  static StaticsResult SolveDisplaced(int b, double& moved) {
    const SceneModel& m = ref_->model;
    Configuration config = ref_->config;
    const Coupling& c = m.bodies[b].primary;
    const Vector3d shift = Vector3d(3.0, 0.0, 4.0);
    for (int d = 0; d < 3; ++d) {
      if (!c.dofs[d].Suppressed()) config.translation[b][d] += shift[d];
    }
    const double turn = 10.0 * kPi / 180.0;
    const Vector3d axis = Vector3d(1, 1, 1).normalized();
    if (IsBall(c)) {
      config.ball[b] = config.ball[b] * Eigen::AngleAxisd(turn, axis).toRotationMatrix();
    } else {
      for (int d = 3; d < 6; ++d) {
        if (!c.dofs[d].Suppressed()) config.angles[b][d - 3] += turn * axis[d - 3];
      }
    }
    const StaticsSolver solver(m);
    std::vector<Pose> poses;
    Kinematics kin(m);
    Configuration applied = config;
    kin.ApplyActuators(applied);
    kin.Poses(applied, poses);
    moved = (poses[b].p - ref_->step.statics.poses[b].p).norm();
    return solver.Solve(config, ref_->step.targets, ref_->active, ref_->tension,
                        ref_->step.statics.constraint_forces, ref_->support);
  }

  static Reference* ref_;
};
SheerLegDisplaced::Reference* SheerLegDisplaced::ref_ = nullptr;

TEST_F(SheerLegDisplaced, EveryHangingBodyComesBackToTheSameEquilibrium) {
  const SceneModel& m = ref_->model;
  ASSERT_TRUE(ref_->step.statics.converged) << ref_->step.statics.failure;
  const std::vector<std::string> coarse = {"topside", "sheer_leg.main_ps", "spreader_top"};
  int tried = 0, solved = 0;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].role == BodyRole::kCranePart) continue;
    const std::string& name = m.bodies[b].name;
    if (kCoarse && std::find(coarse.begin(), coarse.end(), name) == coarse.end()) continue;
    double moved = 0.0;
    const StaticsResult s = SolveDisplaced(static_cast<int>(b), moved);
    ++tried;
    // A body pinned to its parent moves only by the turn: its origin then moves 0.68 m.
    EXPECT_GT(moved, 0.5) << name;  // the start really was elsewhere
    ASSERT_TRUE(s.converged) << name << ": " << s.failure;
    ++solved;
    double worst = 0.0;
    for (size_t k = 0; k < m.bodies.size(); ++k) {
      worst = std::max(worst, (s.poses[k].p - ref_->step.statics.poses[k].p).norm());
    }
    std::printf("[measured] %s displaced %.2f m: back within %.1e m in %d iterations\n",
                name.c_str(), moved, worst, s.iterations);
    EXPECT_LT(worst, 1e-6) << name;
  }
  EXPECT_EQ(tried, kCoarse ? 3 : 7);
  EXPECT_EQ(solved, tried);
}

}  // namespace
}  // namespace liftplan
