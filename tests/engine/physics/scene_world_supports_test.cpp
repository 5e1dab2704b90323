// SceneWorld supports: a load's support vertices on a horizontal plane (support_rows.h). 10 ms
// steps throughout: the implicit support springs are stable there (h omega ~ 3 for 1e9 N/m under
// 40 t), and every result below is a settled or quasi-static one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";
constexpr double kH = 0.01;

void RunFor(SceneWorld& world, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / world.time_step_sec()));
  for (int i = 0; i < n; ++i) world.Step();
}

// 1. A 40 t box on four corner supports of a 6 m x 3 m rectangle, COG 1 m forward and 0.5 m to
// port of the centre, no rope: the reactions sum to the weight and split by the lever rule of
// equal springs under a rigid body, N_i = W (1/4 + x_i cx / (4 a^2) + y_i cy / (4 b^2)):
// 1/12, 1/4, 5/12, 1/4 of W. The fifth vertex, 5 cm above the bottom, carries exactly nothing.
TEST(SceneWorldSupports, BoxOnFourSupportsSplitsItsWeightByTheLeverRule) {
  const SceneModel m = Compile(kData + "supports/supports_box.yaml");
  const Kinematics kin(m);
  SceneWorld world(m, kin.Initial(), WorldSettings{kH});
  const int box = m.FindBody("box");
  world.SetTuggerTension(m.FindRope("pull"), 0.0);
  world.SetSettlingDamping(1.0);
  RunFor(world, 5.0);
  const double W = m.bodies[box].mass * m.gravity;
  const std::vector<Eigen::Vector3d> f = world.SupportForces(box);
  ASSERT_EQ(f.size(), 5u);
  const double expected[4] = {W / 12, W / 4, 5 * W / 12, W / 4};  // aft_sb fwd_sb fwd_ps aft_ps
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    std::printf("[measured] vertex %d: %.3f N vs lever rule %.3f N (%+.2e); sideways %.3g %.3g N\n",
                k, f[k].z(), expected[k], (f[k].z() - expected[k]) / W, f[k].x(), f[k].y());
    EXPECT_NEAR(f[k].z(), expected[k], 1e-5 * W) << k;
    sum += f[k].z();
  }
  EXPECT_NEAR(world.SupportReaction(box), sum, 1e-9 * W);
  EXPECT_NEAR(sum, W, 1e-6 * W);
  EXPECT_TRUE(world.SupportLanded(box));
  EXPECT_EQ(f[4].x(), 0.0);
  EXPECT_EQ(f[4].y(), 0.0);
  EXPECT_EQ(f[4].z(), 0.0);
  // It stands a compression N / k into the deck, and at rest.
  EXPECT_NEAR(world.BodyPose(box).p.z(), -W / 4 / 1e9, 1e-3 * W / 4 / 1e9);
  EXPECT_LT(world.BodyVelocity(box).norm(), 1e-6);
}

// 2. A load lowered onto its supports by a winch (0.02 m/s of wire, one part): the support
// reaction is the weight less the wire's tension throughout (quasi-static within 1 % of W, the
// inertia of the slow lowering and the settling damping, outside the two transients: the first
// second of the move, which starts at full speed within a step, and the first second after
// the first contact, where the box, still moving down at 0.02 m/s, is stopped on the stiff
// supports), the wire goes slack (exactly 0) once the supports carry everything, and they then
// carry exactly W. Hauling in again lifts it off: every vertex then carries exactly nothing.
TEST(SceneWorldSupports, LoweredByAWinchUntilTheWireIsSlackThenLiftedOff) {
  const SceneModel m = Compile(kData + "supports/supports_winch.yaml");
  const Kinematics kin(m);
  const int box = m.FindBody("box");
  const int winch = m.FindActuator("gantry.winch");
  const int rope = m.FindRope("gantry.hoist");
  const double W = m.bodies[box].mass * m.gravity;
  SceneWorld world(m, kin.Initial(), WorldSettings{kH});
  world.SetSettlingDamping(1.0);
  RunFor(world, 20.0);  // hanging 0.2 m above the deck (0.3 m less the wire's stretch), settled
  EXPECT_EQ(world.SupportReaction(box), 0.0);
  EXPECT_NEAR(world.RopeLineTension(rope), W, 1e-4 * W);
  const double hanging = world.ActuatorValue(winch);
  const double z_hanging = world.BodyPose(box).p.z();

  // Pay out to the deck, the wire's stretch W / k, and 0.2 m more.
  const double stretch = W * world.RopeUnstretchedLength(rope) / m.ropes[rope].ea;
  world.SetActuatorTarget(winch, hanging + z_hanging + stretch + 0.2);
  const double start = world.time_sec();
  double worst = 0, worst_anywhere = 0, first_contact = -1, slack_at = -1;
  while (world.ActuatorValue(winch) != world.ActuatorTarget(winch)) {
    world.Step();
    const double R = world.SupportReaction(box), T = world.RopeLineTension(rope);
    const double t = world.time_sec();
    if (R > 0 && first_contact < 0) first_contact = t;
    if (T == 0.0 && slack_at < 0) slack_at = t;
    const double e = std::abs(W - R - T);
    worst_anywhere = std::max(worst_anywhere, e);
    const bool transient = t < start + 1.0 || (first_contact >= 0 && t < first_contact + 1.0);
    if (!transient) worst = std::max(worst, e);
  }
  RunFor(world, 5.0);
  std::printf(
      "[measured] lowering: first contact %.2f s, wire slack from %.2f s after the start; |W - R "
      "- T| at most %.3f %% of W outside the transients (%.3f %% anywhere)\n",
      first_contact - start, slack_at - start, 100 * worst / W, 100 * worst_anywhere / W);
  EXPECT_GT(first_contact, start);
  EXPECT_GT(slack_at, first_contact + 1.0);  // the supports take the load over gradually
  EXPECT_LT(worst, 1e-2 * W);
  EXPECT_EQ(world.RopeLineTension(rope), 0.0);
  EXPECT_TRUE(world.RopeSlack(rope));
  EXPECT_NEAR(world.SupportReaction(box), W, 1e-6 * W);

  // Haul in to where it hung: the wire takes it all again and the supports nothing.
  world.SetActuatorTarget(winch, hanging);
  RunFor(world, 60.0);
  std::printf("[measured] lifted off: reaction %.3f N, tension %.1f N (W %.1f N), z %.4f m\n",
              world.SupportReaction(box), world.RopeLineTension(rope), W,
              world.BodyPose(box).p.z());
  EXPECT_FALSE(world.SupportLanded(box));
  for (const Eigen::Vector3d& f : world.SupportForces(box)) EXPECT_EQ(f, Eigen::Vector3d::Zero());
  EXPECT_NEAR(world.RopeLineTension(rope), W, 1e-4 * W);
  EXPECT_NEAR(world.BodyPose(box).p.z(), z_hanging, 1e-3);
}

// 3. Friction: a horizontal tugger pull of 0.2 W (below mu W = 0.3 W) holds the landed box at an
// elastic offset F / (4 k) and it does not creep; a pull of 0.4 W slides it.
TEST(SceneWorldSupports, APullBelowMuNHoldsAndAboveSlides) {
  const SceneModel m = Compile(kData + "supports/supports_box.yaml");
  const Kinematics kin(m);
  const int box = m.FindBody("box");
  const int tugger = m.FindRope("pull");
  const double W = m.bodies[box].mass * m.gravity;
  SceneWorld world(m, kin.Initial(), WorldSettings{kH});
  world.SetTuggerTension(tugger, 0.0);
  world.SetSettlingDamping(1.0);
  RunFor(world, 2.0);
  const double x0 = world.BodyPose(box).p.x();
  world.SetTuggerTension(tugger, 0.2 * W);
  RunFor(world, 5.0);
  const double x5 = world.BodyPose(box).p.x();
  RunFor(world, 15.0);
  const double x20 = world.BodyPose(box).p.x();
  const double elastic = 0.2 * W / (4 * 1e9);
  double friction = 0;
  for (const Eigen::Vector3d& f : world.SupportForces(box)) friction += f.x();
  std::printf(
      "[measured] pull 0.2 W: offset %.3f um after 5 s, %.3f um after 20 s (F / 4k = %.3f um); "
      "friction %.1f N vs pull %.1f N\n",
      1e6 * (x5 - x0), 1e6 * (x20 - x0), 1e6 * elastic, friction, 0.2 * W);
  EXPECT_GT(x20 - x0, 0.0);
  EXPECT_LT(x20 - x0, 2 * elastic);
  EXPECT_LT(std::abs(x20 - x5), 1e-9);  // no creep
  EXPECT_NEAR(friction, -0.2 * W, 1e-4 * W);

  world.SetSettlingDamping(0.0);
  world.SetTuggerTension(tugger, 0.4 * W);
  RunFor(world, 2.0);
  const double slid = world.BodyPose(box).p.x() - x20;
  // Net 0.1 W: a = 0.1 g, 0.5 a t^2 = 1.96 m in 2 s (less while the friction limit lags).
  std::printf("[measured] pull 0.4 W: slid %.3f m in 2 s (0.1 g t^2 / 2 = %.3f m)\n", slid,
              0.5 * 0.1 * m.gravity * 4.0);
  EXPECT_GT(slid, 1.5);
  EXPECT_TRUE(world.SupportLanded(box));
}

// 3b. The friction coefficient is the world's setting (WorldSettings::support_friction, by
// default statics' own kSupportFriction): on mu = 0.1 the pull of 0.2 W that held above slides
// the box at a net 0.1 g, the distance of 0.4 W on mu 0.3; a negative mu is refused.
TEST(SceneWorldSupports, TheSupportFrictionIsTheWorldsSetting) {
  const SceneModel m = Compile(kData + "supports/supports_box.yaml");
  const Kinematics kin(m);
  const int box = m.FindBody("box");
  const int tugger = m.FindRope("pull");
  const double W = m.bodies[box].mass * m.gravity;
  EXPECT_EQ(WorldSettings{}.support_friction, StaticsSettings{}.support_friction);
  SceneWorld world(m, kin.Initial(), WorldSettings{kH, 0.1});
  world.SetTuggerTension(tugger, 0.0);
  world.SetSettlingDamping(1.0);
  RunFor(world, 2.0);
  const double x0 = world.BodyPose(box).p.x();
  world.SetSettlingDamping(0.0);
  world.SetTuggerTension(tugger, 0.2 * W);
  RunFor(world, 2.0);
  const double slid = world.BodyPose(box).p.x() - x0;
  std::printf("[measured] mu 0.1, pull 0.2 W: slid %.3f m in 2 s (0.1 g t^2 / 2 = %.3f m)\n", slid,
              0.5 * 0.1 * m.gravity * 4.0);
  EXPECT_GT(slid, 1.5);
  EXPECT_LT(slid, 0.5 * 0.1 * m.gravity * 4.0 * 1.01);
  EXPECT_TRUE(world.SupportLanded(box));
  try {
    SceneWorld refused(m, kin.Initial(), WorldSettings{kH, -0.1});
    ADD_FAILURE() << "a negative friction coefficient was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SceneWorld: support friction must be >= 0");
  }
}

// 4. The plane moves and goes: a plan step's `supports: {load: h}` and `none`.
TEST(SceneWorldSupports, ThePlaneIsSetAndRemoved) {
  const SceneModel m = Compile(kData + "supports/supports_box.yaml");
  const Kinematics kin(m);
  const int box = m.FindBody("box");
  SceneWorld world(m, kin.Initial(), WorldSettings{kH});
  world.SetTuggerTension(m.FindRope("pull"), 0.0);
  EXPECT_EQ(world.SupportHeight(box), 0.0);
  world.SetSettlingDamping(1.0);
  world.SetSupportHeight(box, -0.5);  // 0.5 m lower: the box falls onto it
  RunFor(world, 5.0);
  EXPECT_NEAR(world.SupportReaction(box), m.bodies[box].mass * m.gravity, 1e-6 * 4e5);
  EXPECT_NEAR(world.BodyPose(box).p.z(), -0.5, 1e-3);
  world.RemoveSupportPlane(box);
  EXPECT_TRUE(std::isnan(world.SupportHeight(box)));
  RunFor(world, 0.5);
  EXPECT_EQ(world.SupportReaction(box), 0.0);
  EXPECT_LT(world.BodyPose(box).p.z(), -1.0);  // falling freely
  EXPECT_THROW(world.SetSupportHeight(m.FindBody("box") + 1, 0.0), std::invalid_argument);
  EXPECT_THROW(world.SetSupportHeight(box, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace liftplan
