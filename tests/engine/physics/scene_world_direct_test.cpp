// The direct solve of the world (RowSolver: Newton-Euler on the floating trees with their joints
// as constraints, and the rows' exact mixed LCP) against Bullet's articulated-body pass and
// Gauss-Seidel sweeps on the same lift, and against the laws a free body keeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "planner/run/static_plan.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/";

// The sheer leg's four-hook lift hanging after luff-back (the jacket left out): two hook trees
// (a spreader pinned between two hooks by ball joints) and the topside, on eight tension-only
// rows, under a driven crane.
struct HangingLift {
  SceneModel model;
  Configuration config;
  std::vector<double> tugger;  // per rope: the step's tugger tension
  int topside = -1;
};

HangingLift MakeHangingLift() {
  HangingLift lift;
  lift.model = Compile(kScenes + "sheer_leg_platform.yaml");
  for (Body& b : lift.model.bodies) b.supports.vertices.clear();
  int step = -1;
  for (size_t i = 0; i < lift.model.plan.size(); ++i) {
    if (lift.model.plan[i].name == "luff-back") step = static_cast<int>(i);
  }
  StaticPlan plan(lift.model);
  const std::vector<StepResult> steps = plan.Run(step);
  EXPECT_TRUE(steps.back().statics.converged);
  lift.config = plan.configuration();
  lift.tugger.assign(lift.model.ropes.size(), 0.0);
  for (size_t r = 0; r < lift.model.ropes.size(); ++r) {
    lift.tugger[r] = steps.back().statics.ropes[r].line_tension;
  }
  lift.topside = lift.model.FindBody("topside");
  return lift;
}

std::unique_ptr<SceneWorld> MakeWorld(const HangingLift& lift, bool direct) {
  auto world = std::make_unique<SceneWorld>(lift.model, lift.config, WorldSettings{1e-3});
  world->SetDirectSolve(direct);
  for (size_t r = 0; r < lift.model.ropes.size(); ++r) {
    if (lift.model.ropes[r].kind == Rope::Kind::kTugger) {
      world->SetTuggerTension(static_cast<int>(r), lift.tugger[r]);
    }
  }
  return world;
}

// What the two worlds differ by at most over a run.
struct Apart {
  double position = 0;           // m, over every body
  double tension = 0;            // N, over every rope
  double peak_tension = 0;       // N, the largest tension seen (direct world)
  double least_tension = 1e300;  // N, the smallest sling tension seen (direct world)
};

template <typename Excite>
Apart RunSideBySide(const HangingLift& lift, int steps, Excite excite) {
  std::unique_ptr<SceneWorld> direct = MakeWorld(lift, true);
  std::unique_ptr<SceneWorld> sweeps = MakeWorld(lift, false);
  excite(*direct);
  excite(*sweeps);
  Apart apart;
  for (int n = 0; n < steps; ++n) {
    direct->Step();
    sweeps->Step();
    for (size_t b = 0; b < lift.model.bodies.size(); ++b) {
      const int i = static_cast<int>(b);
      apart.position =
          std::max(apart.position, (direct->BodyPose(i).p - sweeps->BodyPose(i).p).norm());
    }
    for (size_t r = 0; r < lift.model.ropes.size(); ++r) {
      const int i = static_cast<int>(r);
      const double t = direct->RopeLineTension(i);
      apart.tension = std::max(apart.tension, std::abs(t - sweeps->RopeLineTension(i)));
      apart.peak_tension = std::max(apart.peak_tension, t);
      if (lift.model.ropes[r].kind == Rope::Kind::kSling) {
        apart.least_tension = std::min(apart.least_tension, t);
      }
    }
  }
  EXPECT_EQ(direct->Failure(), "");
  EXPECT_EQ(sweeps->Failure(), "");
  // Each world took the path asked of it, every step.
  EXPECT_EQ(direct->DirectSteps(), steps);
  EXPECT_EQ(direct->SolverSweeps(), 0);
  EXPECT_EQ(sweeps->DirectSteps(), 0);
  EXPECT_GT(sweeps->SolverSweeps(), 0);
  return apart;
}

// The topside pushed sideways and turned: it swings on its slings, the spreaders turn on their
// ball joints between the hooks, the hooks swing on their tackles; every winch hoists 0.5 m.
TEST(SceneWorldDirect, TheFourHookLiftSwingsAsBulletsOwnSolverHasIt) {
  const HangingLift lift = MakeHangingLift();
  const Apart apart = RunSideBySide(lift, 4000, [&](SceneWorld& w) {
    w.SetBodyVelocity(lift.topside, Eigen::Vector3d(0.3, 0.5, 0.0), Eigen::Vector3d(0, 0, 0.02));
    for (size_t a = 0; a < lift.model.actuators.size(); ++a) {
      if (lift.model.actuators[a].kind != Actuator::Kind::kWinch) continue;
      const int i = static_cast<int>(a);
      w.SetActuatorTarget(i, w.ActuatorValue(i) - 0.5);
    }
  });
  // Bullet's sweeps, warm-started, end within 1e-4 m/s of rate per sweep but much closer in a
  // lift that changes little per millisecond: the two agree to about 1e-10 m and 1e-8 of the
  // tensions (measured 8e-11 m, 0.013 N of 3.6 MN).
  EXPECT_LT(apart.position, 1e-8);
  EXPECT_LT(apart.tension, 1e-7 * apart.peak_tension);
  EXPECT_GT(apart.peak_tension, 1e6);
}

// Thrown up at 1.5 m/s, the topside leaves its slings slack, falls back and snaps them taut: rows
// leave and enter the LCP's taut set.
TEST(SceneWorldDirect, SlingsGoingSlackAndSnappingBackMatchBulletsOwnSolver) {
  const HangingLift lift = MakeHangingLift();
  const Apart apart = RunSideBySide(lift, 3000, [&](SceneWorld& w) {
    w.SetBodyVelocity(lift.topside, Eigen::Vector3d(0.0, 0.0, 1.5), Eigen::Vector3d::Zero());
  });
  EXPECT_EQ(apart.least_tension, 0.0);                  // slack: exactly nothing, never a push
  EXPECT_LT(apart.position, 1e-8);                      // measured 5e-10 m
  EXPECT_LT(apart.tension, 1e-7 * apart.peak_tension);  // measured 0.05 N of 9.4 MN
}

// The topside cut loose (slings off, tuggers slack) and spun about a skew axis: in free fall
// its COM falls as semi-implicit Euler has it, exactly, and its angular momentum about the COM
// stays as it was, up to the first-order drift of the explicit gyroscopic term.
TEST(SceneWorldDirect, AFreeBodyFallsAtGAndKeepsItsAngularMomentum) {
  const HangingLift lift = MakeHangingLift();
  std::unique_ptr<SceneWorld> world = MakeWorld(lift, true);
  for (size_t r = 0; r < lift.model.ropes.size(); ++r) {
    const int i = static_cast<int>(r);
    if (lift.model.ropes[r].kind == Rope::Kind::kSling) world->SetRopeActive(i, false);
    if (lift.model.ropes[r].kind == Rope::Kind::kTugger) world->SetTuggerTension(i, 0.0);
  }
  const Body& top = lift.model.bodies[static_cast<size_t>(lift.topside)];
  world->SetBodyVelocity(lift.topside, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, 0.05, 0.2));
  const auto momentum = [&]() {
    const Eigen::Matrix3d R = world->BodyPose(lift.topside).R;
    return Eigen::Vector3d(R * top.inertia_B * R.transpose() *
                           world->BodyAngularVelocity(lift.topside));
  };
  const auto cog = [&]() { return world->BodyPose(lift.topside).Apply(top.cog_B); };
  const Eigen::Vector3d L0 = momentum();
  const Eigen::Vector3d c0 = cog();
  const int steps = 2000;
  for (int n = 0; n < steps; ++n) world->Step();
  EXPECT_EQ(world->DirectSteps(), steps);
  const double h = 1e-3;
  const double g = GravityInVessel(lift.model).norm();
  const Eigen::Vector3d fall = cog() - c0;
  EXPECT_NEAR(fall.z(), -0.5 * g * h * h * steps * (steps + 1.0), 1e-9);
  EXPECT_NEAR(fall.x(), 0.0, 1e-9);
  EXPECT_NEAR(fall.y(), 0.0, 1e-9);
  const Eigen::Vector3d L = momentum();
  EXPECT_GT(L0.norm(), 1e6);
  EXPECT_LT((L - L0).norm(), 2e-4 * L0.norm())  // measured 5e-5
      << L.transpose() << " vs " << L0.transpose();
}

// A world with supports (the jacket) keeps Bullet's solver: its support rows are not the direct
// solve's.
TEST(SceneWorldDirect, AWorldWithSupportsKeepsBulletsSolver) {
  const SceneModel m = Compile(kScenes + "sheer_leg_platform.yaml");
  StaticPlan plan(m);
  plan.Run(0);
  SceneWorld world(m, plan.configuration(), WorldSettings{1e-3});
  for (int n = 0; n < 20; ++n) world.Step();
  EXPECT_EQ(world.DirectSteps(), 0);
  EXPECT_EQ(world.Failure(), "");
}

}  // namespace
}  // namespace liftplan
