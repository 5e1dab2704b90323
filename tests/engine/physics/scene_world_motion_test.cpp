// SceneWorld under prescribed rotational vessel motion (roll, pitch, yaw): the vessel-frame
// formulation of scene_world.h (gravity turned by the attitude; Euler, centrifugal and Coriolis
// loads on every body) against exact answers. Steps: 20 ms for the settled cases (a settled
// state is a fixed point of the integrator: 10 ms gives the same numbers); 2 ms for the Foucault
// pendulum and 1 ms for the free flight, whose explicit inertial loads give an O(h) trajectory
// error (measured: it halves with the step).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";

// R_MV for roll, pitch, yaw applied z-y-x about the mean axes, built here independently.
Eigen::Matrix3d Attitude(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Hangs the load's COG (its eye) straight below `top` along `down`, at the static stretched
// length of a rope of unstretched length l0 and stiffness EA carrying its weight.
Configuration HangBelow(const SceneModel& m, int load, const Eigen::Vector3d& top,
                        const Eigen::Vector3d& down) {
  const Rope& r = m.ropes[0];
  const double weight = m.bodies[load].mass * m.gravity;
  Configuration c = Kinematics(m).Initial();
  c.translation[load] = top + down.normalized() * r.length * (1.0 + weight / r.ea);
  return c;
}

// 1. Quasi-static roll: the vessel rolls smoothly to 5 deg in 60 s and holds it. Once settled,
// the rope leans in the vessel frame by the roll angle, hangs plumb in the mean axes, carries
// m g, and the load sits where a static heel of -5 deg puts it (positive roll is right-handed
// about x, port up; positive heel puts the port side down).
TEST(SceneWorldMotionRoll, QuasiStaticRollLeansTheRopeByTheRollAngle) {
  const SceneModel m = Compile(kData + "engine/engine_roll_ramp.yaml");
  const int load = m.FindBody("load");
  const Eigen::Vector3d top(0, 0, 30);  // the vessel vertex `top`
  const double weight = m.bodies[load].mass * m.gravity;
  const double roll = 5.0 * kDeg;
  const Configuration c = HangBelow(m, load, top, -Eigen::Vector3d::UnitZ());

  SceneWorld world(m, c, WorldSettings{0.02});
  double largest_lag = 0;  // lean minus roll during the ramp, undamped
  while (world.time_sec() < 60.0 - 1e-9) {
    world.Step();
    const double t = world.time_sec();
    const double roll_t = roll * (t / 60.0 - std::sin(2 * kPi * t / 60.0) / (2 * kPi));
    const Eigen::Vector3d d = world.BodyPose(load).p - top;
    largest_lag = std::max(largest_lag, std::abs(std::atan2(-d.y(), -d.z()) - roll_t));
  }
  world.SetSettlingDamping(1.0);
  while (world.time_sec() < 90.0 - 1e-9) world.Step();
  const Eigen::Vector3d d = world.BodyPose(load).p - top;
  const double lean = std::atan2(-d.y(), -d.z());
  const Eigen::Vector3d d_M = Attitude(roll, 0, 0) * d;
  const double tension = world.RopeLineTension(0);

  // The same scene at a static heel of -5 deg, settled from the same start.
  SceneModel heeled = m;
  heeled.vessel.has_motion = false;
  heeled.vessel.heel = -roll;
  SceneWorld still(heeled, c, WorldSettings{0.02});
  still.SetSettlingDamping(1.0);
  while (still.time_sec() < 60.0 - 1e-9) still.Step();
  const double apart = (still.BodyPose(load).p - world.BodyPose(load).p).norm();

  std::printf(
      "[measured] roll 5 deg: rope lean %.8f deg in the vessel frame (%+.2e deg), off plumb in "
      "the mean axes %.2e m, tension %.3f N vs m g %.3f N (%+.2e %%); load %.2e m from where a "
      "static heel of -5 deg puts it; lean - roll during the 60 s ramp at most %.4f deg\n",
      lean / kDeg, (lean - roll) / kDeg, std::hypot(d_M.x(), d_M.y()), tension, weight,
      100 * (tension - weight) / weight, apart, largest_lag / kDeg);
  EXPECT_NEAR(lean, roll, 1e-6);
  EXPECT_NEAR(d.x(), 0.0, 1e-9);
  EXPECT_LT(std::hypot(d_M.x(), d_M.y()), 1e-5);
  EXPECT_NEAR(tension, weight, 1e-6 * weight);
  EXPECT_LT(apart, 1e-5);
  // A slow roll is followed closely: the pendulum period (9 s) is short against the ramp.
  EXPECT_LT(largest_lag, 0.1 * kDeg);
}

// 2. Centrifugal: the vessel turns at a constant 0.5 rad/s about z; the load hangs from a point
// 10 m off the axis. Settled in the vessel frame it is a conical pendulum: the rope leans
// outward by theta, tan theta = w^2 (r + L sin theta) / g, and carries m g / cos theta.
TEST(SceneWorldMotionYaw, ConstantYawRateGivesTheConicalPendulum) {
  const SceneModel m = Compile(kData + "engine/engine_roll_yaw_rate.yaml");
  const int load = m.FindBody("load");
  const Eigen::Vector3d top(10, 0, 30);  // the vessel vertex `top`
  const double mass = m.bodies[load].mass, g = m.gravity;
  const double omega = 0.5, r = top.x();
  const Rope& rope = m.ropes[0];
  const Configuration c = HangBelow(m, load, top, -Eigen::Vector3d::UnitZ());

  SceneWorld world(m, c, WorldSettings{0.02});
  world.SetSettlingDamping(1.0);  // relative to the vessel: no force in the steady state
  // 30 s of ramp, then 120 s at 0.5 rad/s: the Coriolis load slows the settling (a relative speed
  // of 4e-4 m/s is left after 50 s, 2e-8 m/s after 120 s).
  while (world.time_sec() < 150.0 - 1e-9) world.Step();
  const Eigen::Vector3d d = world.BodyPose(load).p - top;
  const double theta = std::atan2(d.x(), -d.z());
  const double tension = world.RopeLineTension(0);

  // theta and T together with the stretched length L = L0 (1 + T / EA).
  double th = 0, t_exact = mass * g;
  for (int i = 0; i < 200; ++i) {
    const double length = rope.length * (1.0 + t_exact / rope.ea);
    double lo = 0, hi = kPi / 2 - 1e-9;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double f = std::tan(mid) - omega * omega * (r + length * std::sin(mid)) / g;
      (f < 0 ? lo : hi) = mid;
    }
    th = 0.5 * (lo + hi);
    t_exact = mass * g / std::cos(th);
  }
  std::printf(
      "[measured] yaw 0.5 rad/s, r 10 m, L 20 m: rope leans %.6f deg outward vs %.6f deg "
      "(%+.2e deg), %.2e m sideways; tension %.3f N vs m g / cos theta %.3f N (%+.2e %%); "
      "velocity relative to the vessel %.2e m/s\n",
      theta / kDeg, th / kDeg, (theta - th) / kDeg, d.y(), tension, t_exact,
      100 * (tension - t_exact) / t_exact, world.BodyVelocity(load).norm());
  EXPECT_GT(th, 15 * kDeg);  // a large effect: tan theta ~ 0.4
  EXPECT_NEAR(theta, th, 1e-6);
  EXPECT_NEAR(d.y(), 0.0, 1e-5);  // no tangential lean: no Euler or Coriolis load at rest
  EXPECT_NEAR(tension, t_exact, 1e-6 * t_exact);
  EXPECT_LT(world.BodyVelocity(load).norm(), 1e-6);
}

// 3. Foucault: a pendulum hung on the yaw axis and released at rest in the mean axes swings in a
// fixed plane of the mean axes, so in the vessel, turning at 0.1 rad/s, its plane turns back at
// 0.1 rad/s (Coriolis, with the centrifugal load).
TEST(SceneWorldMotionYaw, PendulumOnTheYawAxisKeepsItsPlaneInTheMeanAxes) {
  const SceneModel m = Compile(kData + "engine/engine_roll_foucault.yaml");
  const int load = m.FindBody("load");
  const Eigen::Vector3d top(0, 0, 30);  // the vessel vertex `top`, on the yaw axis
  const double omega = 0.1;
  const Configuration c =
      HangBelow(m, load, top, Eigen::Vector3d(std::sin(6 * kDeg), 0, -std::cos(6 * kDeg)));

  SceneWorld world(m, c, WorldSettings{0.002});
  // At rest in the mean axes: relative to the vessel, -w x r.
  const Eigen::Vector3d r0 = world.BodyPose(load).p;
  world.SetBodyVelocity(load, -Eigen::Vector3d(0, 0, omega).cross(r0), Eigen::Vector3d::Zero());
  double largest_out = 0, largest_in = 0, turned = 0, turned_at = 0;
  while (world.time_sec() < 30.0 - 1e-9) {
    world.Step();
    const double t = world.time_sec();
    const Eigen::Vector3d p_M = Attitude(0, 0, omega * t) * world.BodyPose(load).p;
    largest_out = std::max(largest_out, std::abs(p_M.y()));
    largest_in = std::max(largest_in, std::abs(p_M.x()));
    const Eigen::Vector3d p_V = world.BodyPose(load).p;
    if (std::hypot(p_V.x(), p_V.y()) > 1.5) {  // the swing's azimuth in the vessel, mod pi
      turned = std::atan2(p_V.y(), p_V.x());
      turned_at = t;
    }
  }
  const double expected = std::remainder(-omega * turned_at, kPi);
  const double got = std::remainder(turned, kPi);
  std::printf(
      "[measured] Foucault, yaw 0.1 rad/s, 30 s: out of the swing plane (mean axes) at most "
      "%.2e m for a %.3f m swing; swing azimuth in the vessel at t = %.2f s %.3f deg vs -w t "
      "%.3f deg (mod 180)\n",
      largest_out, largest_in, turned_at, got / kDeg, expected / kDeg);
  EXPECT_GT(largest_in, 2.0);
  EXPECT_GT(turned_at, 25.0);
  EXPECT_LT(largest_out, 5e-3 * largest_in);
  EXPECT_NEAR(std::remainder(got - expected, kPi), 0.0, 0.5 * kDeg);
}

// 4. All six DOF at once: a box flying free (its sling taken off) moves in the mean axes on the
// parabola of its start, and its angular momentum there stays constant, while the vessel
// surges, sways, heaves, rolls, pitches and yaws under it. Each of the gravity, Euler,
// centrifugal and Coriolis loads (and the torques) moves it by metres in 5 s if wrong.
struct SixDof {
  // surge, sway, heave (m), roll, pitch, yaw (rad) and their rates, as engine_roll_six_dof.csv.
  static void Eval(double t, double q[6], double qd[6]) {
    const double amp[6] = {2.0, 1.0, 1.5, 10 * kDeg, 4 * kDeg, 20 * kDeg};
    const double period[6] = {6, 3, 2, 6, 3, 6};
    for (int i = 0; i < 6; ++i) {
      const double w = 2 * kPi / period[i];
      q[i] = amp[i] * std::sin(w * t);
      qd[i] = amp[i] * w * std::cos(w * t);
    }
  }
  static Eigen::Matrix3d R(double t) {
    double q[6], qd[6];
    Eval(t, q, qd);
    return Attitude(q[3], q[4], q[5]);
  }
  static Eigen::Vector3d Origin(double t) {
    double q[6], qd[6];
    Eval(t, q, qd);
    return Eigen::Vector3d(q[0], q[1], q[2]);
  }
  // The vessel's angular velocity, V axes, from R^T dR/dt by central differences.
  static Eigen::Vector3d Omega(double t) {
    const double dt = 1e-6;
    const Eigen::Matrix3d W = R(t).transpose() * (R(t + dt) - R(t - dt)) / (2 * dt);
    return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
  }
};

TEST(SceneWorldMotionSixDof, FreeFlightIsInertialInTheMeanAxes) {
  const SceneModel m = Compile(kData + "engine/engine_roll_six_dof.yaml");
  const int load = m.FindBody("load");
  const Body& body = m.bodies[load];
  const Eigen::Vector3d g_M(0, 0, -m.gravity);
  SceneWorld world(m, Kinematics(m).Initial(), WorldSettings{1e-3});
  world.SetRopeActive(0, false);
  world.SetBodyVelocity(load, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());

  // At t = 0 the vessel's attitude and origin are zero, so V = M there.
  const auto cog = [&]() { return world.BodyPose(load).Apply(body.cog_B); };
  const auto momentum = [&](double t) {  // angular momentum about the COG, mean axes
    const Eigen::Matrix3d R_VB = world.BodyPose(load).R;
    const Eigen::Matrix3d I_V = R_VB * body.inertia_B * R_VB.transpose();
    return Eigen::Vector3d(SixDof::R(t) * I_V *
                           (SixDof::Omega(t) + world.BodyAngularVelocity(load)));
  };
  double q[6], qd[6];
  SixDof::Eval(0, q, qd);
  const Eigen::Vector3d p0 = cog();
  const Eigen::Vector3d v0 = Eigen::Vector3d(qd[0], qd[1], qd[2]) + SixDof::Omega(0).cross(p0);
  const Eigen::Vector3d h0 = momentum(0);

  double largest_miss = 0, largest_momentum = 0, largest_frame_path = 0;
  while (world.time_sec() < 5.0 - 1e-9) {
    world.Step();
    const double t = world.time_sec();
    const Eigen::Vector3d p_M = p0 + v0 * t + 0.5 * g_M * t * t;
    const Eigen::Vector3d expected = SixDof::R(t).transpose() * (p_M - SixDof::Origin(t));
    largest_miss = std::max(largest_miss, (cog() - expected).norm());
    // How far the exact path leaves a straight fall in the vessel frame: the size of the
    // inertial loads' effect.
    largest_frame_path = std::max(largest_frame_path, (expected - (p0 + 0.5 * g_M * t * t)).norm());
    largest_momentum = std::max(largest_momentum, (momentum(t) - h0).norm() / h0.norm());
  }
  std::printf(
      "[measured] free flight 5 s in six-DOF motion: COG at most %.3e m from the inertial "
      "parabola (which leaves a plain fall in the vessel frame by up to %.2f m); angular "
      "momentum in the mean axes constant to %.2e (|H| %.1f N m s)\n",
      largest_miss, largest_frame_path, largest_momentum, h0.norm());
  EXPECT_GT(largest_frame_path, 5.0);
  EXPECT_LT(largest_miss, 0.06);  // O(h): 0.081, 0.040, 0.020 m at 2, 1, 0.5 ms
  EXPECT_LT(largest_momentum, 1e-3);
}

}  // namespace
}  // namespace liftplan
