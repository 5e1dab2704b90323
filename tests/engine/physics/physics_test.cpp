// Elastic, tension-only ropes in SceneWorld against analytic solutions: a point mass on a sling
// (pendulum period, slack flight and catch, static stretch, energy), the stretch of a four-part
// tackle, the tension through a whole heave cycle, a statically indeterminate four-rope box,
// determinism at every step, and the world's refusals. The scenes are small fixtures
// (tests/data/physics/, and the tests/data/engine/ fixtures that scene_world_test.cpp also runs); a
// test changes a compiled model's numbers (mass, length, EA, damping, body frame) where it sweeps
// them. Vessel frame, z up, 1 ms steps unless said otherwise.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kH = 1e-3;  // s
const std::string kData = std::string(LIFTPLAN_TEST_DATA_DIR) + "/";
const std::string kPhysics = kData + "physics/";

using Vec3 = Eigen::Vector3d;

double Percent(double measured, double expected) { return 100.0 * (measured / expected - 1.0); }

// hanging_load.yaml: a point mass on one sling from the vessel point `top`; the start position is
// relative to that point.
struct HangingSpec {
  double mass = 6000;  // kg
  double l0 = 20;      // m
  double damping_ratio = 0;
  Vec3 p_TB = Vec3::Zero();  // m, load COG from the suspension point
  Vec3 v_WB = Vec3::Zero();  // m/s
};

struct Hanging {
  SceneModel model;
  int load = -1, rope = -1;
  double g = 0, ea = 0;
  Vec3 top = Vec3::Zero();
  std::unique_ptr<SceneWorld> world;
  Vec3 Position() const { return world->BodyPose(load).p - top; }  // from the suspension point
};

std::unique_ptr<Hanging> MakeHanging(const HangingSpec& s) {
  auto h = std::make_unique<Hanging>();
  h->model = Compile(kPhysics + "hanging_load.yaml");
  SceneModel& m = h->model;
  h->load = m.FindBody("load");
  h->rope = m.FindRope("sling");
  m.bodies[h->load].mass = s.mass;
  m.ropes[h->rope].length = s.l0;
  m.ropes[h->rope].damping = s.damping_ratio;
  h->g = m.gravity;
  h->ea = m.ropes[h->rope].ea;
  h->top = m.vessel.vertices.at(0).p_B;
  const Kinematics kin(m);
  Configuration c = kin.Initial();
  c.translation[h->load] = h->top + s.p_TB;
  h->world = std::make_unique<SceneWorld>(m, c, WorldSettings{kH});
  h->world->SetBodyVelocity(h->load, s.v_WB, Vec3::Zero());
  return h;
}

// 1. Period of a small swing = 2 pi sqrt(L/g), L the stretched length, and with the amplitude
// correction of the finite swing.
TEST(RopePendulum, PeriodMatchesSmallAngleTheory) {
  const double theta0 = 2.0 * kPi / 180.0;
  for (double l0 : {42.65, 55.29, 67.0}) {
    HangingSpec spec;
    const double g = Compile(kPhysics + "hanging_load.yaml").gravity;
    const double ea = 5e8;
    const double l_static = l0 * (1 + spec.mass * g / ea);                    // at the bottom
    const double l_start = l0 * (1 + spec.mass * g * std::cos(theta0) / ea);  // at the release
    spec.l0 = l0;
    spec.p_TB = {l_start * std::sin(theta0), 0, -l_start * std::cos(theta0)};
    auto h = MakeHanging(spec);
    ASSERT_EQ(h->ea, ea);
    // Zero crossings of x, both directions, linearly interpolated; 3 full periods.
    std::vector<double> crossings;
    double x_prev = h->Position().x();
    while (crossings.size() < 7 && h->world->time_sec() < 100) {
      h->world->Step();
      const double x = h->Position().x();
      if ((x_prev > 0) != (x > 0))
        crossings.push_back(h->world->time_sec() - kH * x / (x - x_prev));
      x_prev = x;
    }
    ASSERT_EQ(crossings.size(), 7u) << "L0 " << l0;
    const double period = (crossings.back() - crossings.front()) / 3.0;
    const double theory = 2 * kPi * std::sqrt(l_static / g);
    const double theory_amplitude =
        theory * (1 + theta0 * theta0 / 16 + 11 * std::pow(theta0, 4) / 3072);
    std::printf(
        "[measured] pendulum L0=%.2f m: period %.5f s, 2pi sqrt(L/g) %.5f s (%+.4f %%), "
        "amplitude-corrected %.5f s (%+.4f %%)\n",
        l0, period, theory, Percent(period, theory), theory_amplitude,
        Percent(period, theory_amplitude));
    EXPECT_LT(std::abs(Percent(period, theory)), 0.2) << "L0 " << l0;
    EXPECT_LT(std::abs(Percent(period, theory_amplitude)), 0.01) << "L0 " << l0;
  }
}

// 2. A hanging load thrown upward: slack rope, exactly zero tension, ballistic flight, caught
// again when the distance reaches L0. Never a compressive force.
TEST(RopeTensionOnly, SlackRopeGivesBallisticFlightAndCatches) {
  HangingSpec spec;
  const double g = Compile(kPhysics + "hanging_load.yaml").gravity;
  const double l_static = spec.l0 * (1 + spec.mass * g / 5e8);
  spec.p_TB = {0, 0, -l_static};
  spec.v_WB = {0.5, 0, 3.0};
  auto h = MakeHanging(spec);
  SceneWorld& w = *h->world;
  const Vec3 g_W(0, 0, -g);

  bool flying = false, caught = false;
  double t_release = 0, t_catch = 0, length_at_catch = 0, peak_after_catch = 0;
  Vec3 p_release = Vec3::Zero(), v_release = Vec3::Zero();
  int slack_steps = 0;
  double max_err_continuous = 0, max_err_discrete = 0;
  while (w.time_sec() < 1.0) {
    const double length_before = w.RopeLength(h->rope);
    const Vec3 p_before = h->Position(), v_before = w.BodyVelocity(h->load);
    const double t_before = w.time_sec();
    w.Step();
    const double tension = w.RopeLineTension(h->rope);
    const double length_after = w.RopeLength(h->rope);
    ASSERT_GE(tension, 0.0) << "compressive rope force at t=" << w.time_sec();
    EXPECT_EQ(w.RopeSlack(h->rope), tension == 0.0);
    if (!flying && !caught && tension == 0.0) {
      flying = true;
      t_release = t_before;
      p_release = p_before;
      v_release = v_before;
    }
    if (flying && tension > 0.0) {
      flying = false;
      caught = true;
      t_catch = w.time_sec();
      length_at_catch = length_after;
    }
    if (caught) peak_after_catch = std::max(peak_after_catch, tension);
    if (flying) {
      // Slack over the whole step: nothing may pull.
      if (length_before < spec.l0 && length_after < spec.l0) {
        ++slack_steps;
        EXPECT_EQ(tension, 0.0) << "t=" << w.time_sec();
        EXPECT_TRUE(w.RopeSlack(h->rope));
      }
      // Semi-implicit Euler lands on x0 + v0 t + g h^2 n(n+1)/2, i.e. g h t / 2 off the parabola.
      const double tau = w.time_sec() - t_release;
      const double n = std::round(tau / kH);
      const Vec3 p = h->Position();
      const Vec3 parabola = p_release + v_release * tau + 0.5 * g_W * tau * tau;
      const Vec3 discrete = p_release + v_release * tau + 0.5 * g_W * kH * kH * n * (n + 1);
      const double err = (p - parabola).norm();
      max_err_continuous = std::max(max_err_continuous, err);
      max_err_discrete = std::max(max_err_discrete, (p - discrete).norm());
      EXPECT_LE(err, 0.5 * g * kH * tau + 1e-9) << "t=" << w.time_sec();
    }
  }
  ASSERT_TRUE(caught);

  // When does the parabola from the release state reach the rope length again? Bisection.
  auto distance = [&](double tau) {
    return (p_release + v_release * tau + 0.5 * g_W * tau * tau).norm() - spec.l0;
  };
  double lo = 0.1, hi = 1.0;  // distance(lo) < 0 < distance(hi)
  for (int i = 0; i < 60; ++i) (distance(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  const double t_catch_theory = t_release + lo;
  const double speed = v_release.norm();
  std::printf(
      "[measured] tension-only: release t=%.3f s, %d slack steps, caught t=%.4f s "
      "(parabola %.4f s), |p - parabola| max %.3e m (bound g h t/2 %.3e m), "
      "|p - discrete parabola| max %.1e m, length at catch - L0 = %.2e m, "
      "snap peak %.0f N\n",
      t_release, slack_steps, t_catch, t_catch_theory, max_err_continuous,
      0.5 * g * kH * (t_catch - t_release), max_err_discrete, length_at_catch - spec.l0,
      peak_after_catch);
  EXPECT_LT(max_err_discrete, 1e-9);
  EXPECT_GT(slack_steps, 550);
  EXPECT_NEAR(t_catch, t_catch_theory, 2 * kH);
  EXPECT_NEAR(length_at_catch, spec.l0, speed * kH);
  EXPECT_GT(peak_after_catch, 10 * spec.mass * g);  // the catch is a snap load
}

// 3. Static stretch m g L0 / EA after damped settling, for a light and a heavy load.
TEST(RopeStretch, SettlesAtStaticExtension) {
  for (double m : {6000.0, 160000.0}) {
    HangingSpec spec;
    spec.mass = m;
    spec.damping_ratio = 0.5;
    spec.p_TB = {0, 0, -spec.l0};  // released unstretched
    auto h = MakeHanging(spec);
    while (h->world->time_sec() < 3.0) h->world->Step();
    const double extension = h->world->RopeLength(h->rope) - spec.l0;
    const double theory = m * h->g * spec.l0 / h->ea;
    const double tension = h->world->RopeLineTension(h->rope);
    std::printf(
        "[measured] stretch m=%.0f kg: extension %.6f mm vs %.6f mm (%+.2e %%), "
        "tension %.3f N vs mg (%+.2e %%)\n",
        m, 1e3 * extension, 1e3 * theory, Percent(extension, theory), tension,
        Percent(tension, m * h->g));
    EXPECT_LT(std::abs(Percent(extension, theory)), 0.1) << "m " << m;
    EXPECT_LT(std::abs(Percent(tension, m * h->g)), 0.1) << "m " << m;
  }
}

// 4. Four parts of line: SceneWorldReeving shows that each part carries W/4. Here the hook starts
// on an unstretched tackle (the payout taken from the geometry), drops and settles: the rope's
// whole stretch is that of its unstretched length under the line tension W/4.
TEST(RopePartsOfLine, FourPartsStretchUnderAQuarterOfTheLoad) {
  const SceneModel m = Compile(kData + "engine/engine_reeving.yaml");
  const Kinematics kin(m);
  const int hook = m.FindBody("gantry.hook");
  const int rope = m.FindRope("gantry.tackle");
  ASSERT_EQ(m.ropes[rope].parts, 4);
  SceneWorld world(m, kin.Initial(), WorldSettings{0.01});
  const double l_start = world.RopeLength(rope);
  EXPECT_DOUBLE_EQ(world.RopeUnstretchedLength(rope), l_start);  // unstretched at the start
  world.SetSettlingDamping(2.0);
  for (int i = 0; i < 500; ++i) world.Step();
  const double weight = m.bodies[hook].mass * m.gravity;
  const double l0 = world.RopeUnstretchedLength(rope);
  const double extension = world.RopeLength(rope) - l0;
  const double theory = weight / 4 * l0 / m.ropes[rope].ea;
  std::printf(
      "[measured] 4 parts: rope %.4f m unstretched, extension %.6f mm vs (W/4) L0 / EA %.6f mm "
      "(%+.2e %%)\n",
      l0, 1e3 * extension, 1e3 * theory, Percent(extension, theory));
  EXPECT_LT(std::abs(Percent(extension, theory)), 0.1);
  EXPECT_LT(world.BodyVelocity(hook).norm(), 1e-4);
}

// 5. Heave of the suspension point z = A sin(w t) (engine_heave.yaml, 10 s): the load's periodic
// solution is z = -L_s + A r sin(w t), r = 1 / (1 - (w/wn)^2), with the line tension
// T = m (g - A w^2 r sin(w t)) through the whole cycle. SceneWorldVesselMotion checks the peak
// and the slack interval of a faster heave; this checks the trough and every step.
TEST(RopeHeave, TensionFollowsThePeriodicSolutionThroughTheCycle) {
  const SceneModel m = Compile(kData + "engine/engine_heave.yaml");
  const Rope& r = m.ropes[0];
  const double mass = m.bodies[0].mass, g = m.gravity, amplitude = 1.0;
  const double omega = 2 * kPi / 10.0, k = r.ea / r.length;
  const double ratio = 1 / (1 - omega * omega * mass / k);
  const double l_static = r.length + mass * g / k;
  const Kinematics kin(m);
  Configuration c = kin.Initial();
  c.translation[0] = Vec3(0, 0, 30.0 - l_static);  // static at t = 0 (the point is 30 m up)
  SceneWorld world(m, c, WorldSettings{kH});
  // On the periodic solution: relative to the vessel, A w (r - 1) upward at t = 0.
  world.SetBodyVelocity(0, Vec3(0, 0, amplitude * omega * (ratio - 1)), Vec3::Zero());
  double peak = 0, low = 1e30, max_err = 0;
  while (world.time_sec() < 12.0) {
    world.Step();
    const double t = world.time_sec();
    const double tension = world.RopeLineTension(0);
    peak = std::max(peak, tension);
    low = std::min(low, tension);
    const double periodic = mass * (g - amplitude * omega * omega * ratio * std::sin(omega * t));
    max_err = std::max(max_err, std::abs(tension - periodic));
  }
  const double a_w2 = amplitude * omega * omega;
  const double high_theory = mass * (g + a_w2), low_theory = mass * (g - a_w2);
  std::printf(
      "[measured] heave T=10 s: low %.2f N vs m(g-Aw^2) %.2f N (%+.4f %%), max |T - "
      "T_periodic(t)| %.3f N (%.1e of the peak)\n",
      low, low_theory, Percent(low, low_theory), max_err, max_err / high_theory);
  EXPECT_LT(std::abs(Percent(low, low_theory)), 0.5);
  EXPECT_LT(max_err, 1e-4 * high_theory);
}

// 6. Undamped swing: mechanical energy holds over 60 s. Semi-implicit Euler makes E(x_n, v_n)
// oscillate by O(h) at the swing frequency without drift, so both the maximum deviation and the
// drift of the per-period mean are checked, relative to the swing energy (E0 - E at rest), not
// to E0 itself, which depends on the potential's datum (the vessel origin).
TEST(RopeEnergy, UndampedSwingConservesEnergy) {
  HangingSpec spec;
  const double g = Compile(kPhysics + "hanging_load.yaml").gravity;
  const double theta0 = 20 * kPi / 180, k = 5e8 / spec.l0;
  const double l_start = spec.l0 + spec.mass * g * std::cos(theta0) / k;
  spec.p_TB = {l_start * std::sin(theta0), 0, -l_start * std::cos(theta0)};
  auto h = MakeHanging(spec);
  ASSERT_EQ(h->ea / spec.l0, k);
  SceneWorld& w = *h->world;
  const double e_static = spec.mass * g / k;
  const double energy_rest =
      spec.mass * g * (h->top.z() - spec.l0 - e_static) + 0.5 * k * e_static * e_static;
  const double e0 = w.MechanicalEnergy();
  const double swing = e0 - energy_rest;
  const double swing_theory = spec.mass * g * l_start * (1 - std::cos(theta0));
  const double period = 2 * kPi * std::sqrt(spec.l0 / g) *
                        (1 + theta0 * theta0 / 16 + 11 * std::pow(theta0, 4) / 3072);
  double max_dev = 0, sum_first = 0, sum_last = 0;
  int n_first = 0, n_last = 0;
  while (w.time_sec() < 60.0 - 1e-9) {
    w.Step();
    const double t = w.time_sec();
    const double dev = w.MechanicalEnergy() - e0;
    max_dev = std::max(max_dev, std::abs(dev));
    if (t <= period) sum_first += dev, ++n_first;
    if (t > 60.0 - period) sum_last += dev, ++n_last;
  }
  const double drift = sum_last / n_last - sum_first / n_first;
  std::printf(
      "[measured] energy 60 s: swing energy %.1f J (m g l (1 - cos theta0) %.1f J), max |E-E0| "
      "%.3f J = %.4f %% of swing (%.2e %% of |E0|), per-period mean drift %+.4f J = %+.2e %%\n",
      swing, swing_theory, max_dev, 100 * max_dev / swing, 100 * max_dev / std::abs(e0), drift,
      100 * drift / swing);
  // The swing energy itself is the datum check: the potential of the stretched start less that
  // at rest (the elastic energies differ by O(e^2), 1e-4 of it).
  EXPECT_NEAR(swing, swing_theory, 1e-3 * swing_theory);
  EXPECT_LT(max_dev / swing, 1e-3);
  EXPECT_LT(std::abs(drift) / swing, 1e-5);
}

// four_rope_box.yaml: a 100 t box on four vertical slings of different EA, statically
// indeterminate. The test turns the body frame B against the principal axes P (R_BP): the
// inertia in B is no longer diagonal and the sling eyes are given in B, and the box starts with
// P level with the vessel axes. The result must not care.
struct FourRopeBox {
  static constexpr double kL0 = 10;
  SceneModel model;
  int box = -1;
  std::array<int, 4> ropes{};
  std::array<double, 4> ea{}, x{}, y{};
  double mass = 0, g = 0;
  std::unique_ptr<SceneWorld> world;

  FourRopeBox(const Eigen::Matrix3d& R_BP, const Vec3& offset, double damping_ratio,
              const std::function<std::array<double, 6>(double)>& motion = nullptr)
      : model(Compile(kPhysics + "four_rope_box.yaml")) {
    box = model.FindBody("box");
    Body& b = model.bodies[box];
    mass = b.mass;
    g = model.gravity;
    b.inertia_B = R_BP * b.inertia_B * R_BP.transpose();
    for (Vertex& v : b.vertices) v.p_B = R_BP * v.p_B;
    for (int i = 0; i < 4; ++i) {
      ropes[i] = model.FindRope("s" + std::to_string(i));
      Rope& r = model.ropes[ropes[i]];
      r.damping = damping_ratio;
      ea[i] = r.ea;
      const Vec3 eye = R_BP.transpose() * b.vertices.at(r.path.back().index).p_B;
      x[i] = eye.x();
      y[i] = eye.y();
    }
    if (motion) {
      model.vessel.has_motion = true;
      for (int n = 0; n <= 400; ++n) {
        const double t = 0.01 * n;
        model.vessel.motion.time.push_back(t);
        model.vessel.motion.q.push_back(motion(t));
      }
    }
    const Kinematics kin(model);
    Configuration c = kin.Initial();
    c.ball[box] = R_BP.transpose();  // R_VP = R_VB R_BP = I
    c.translation[box] = offset;
    world = std::make_unique<SceneWorld>(model, c, WorldSettings{kH});
  }
};

// 7. The share of the four ropes matches linear theory of the small displacement to 1e-4.
TEST(RopeFourRopeLoad, IndeterminateShareMatchesLinearTheory) {
  const Eigen::Matrix3d R_BP =
      Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  // The slings are damped at 90 % of critical (a scene may give less than 100 %), as good as
  // critical here: 6 s settle the box far below 1e-4.
  FourRopeBox s(R_BP, Vec3::Zero(), 0.9);
  ASSERT_FALSE(s.model.bodies[s.box].inertia_B.isDiagonal(1e-3));
  while (s.world->time_sec() < 6.0) s.world->Step();
  // Small displacements: rope i stretches by -(z + rx y_i - ry x_i); sum of forces and moments.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const double k = s.ea[i] / s.kL0;
    const Vec3 row(1, s.y[i], s.x[i]), col(-k, -k * s.y[i], k * s.x[i]);
    a += row * col.transpose();
  }
  const Vec3 q = a.lu().solve(Vec3(s.mass * s.g, 0, 0));
  double max_rel = 0;
  for (int i = 0; i < 4; ++i) {
    const double theory = -s.ea[i] / s.kL0 * (q[0] + q[1] * s.y[i] - q[2] * s.x[i]);
    max_rel = std::max(max_rel, std::abs(s.world->RopeLineTension(s.ropes[i]) / theory - 1));
  }
  const Eigen::Matrix3d R_VP = s.world->BodyPose(s.box).R * R_BP;
  const double tilt = Eigen::AngleAxisd(R_VP).angle();
  std::printf(
      "[measured] four ropes: max tension error vs linear theory %.2e, R_VP angle %.2e rad "
      "(theory %.2e)\n",
      max_rel, tilt, std::hypot(q[1], q[2]));
  EXPECT_LT(max_rel, 1e-4);
  EXPECT_NEAR(tilt, std::hypot(q[1], q[2]), 1e-6);
}

// 8. Same calls, same results, to the bit, at every step: the four-rope box started off its
// rest, on a surging and heaving vessel, ropes going slack and taut (SceneWorldDeterminism
// compares the end of a crane run).
TEST(RopeDeterminism, IdenticalRunsAreBitIdenticalAtEveryStep) {
  const Eigen::Matrix3d R_BP =
      Eigen::AngleAxisd(0.3, Vec3(0, 1, 1).normalized()).toRotationMatrix();
  const auto motion = [](double t) {
    return std::array<double, 6>{0.1 * std::sin(1.3 * t), 0, 0.5 * std::sin(2.1 * t), 0, 0, 0};
  };
  FourRopeBox a(R_BP, Vec3(0.3, -0.2, 0.05), 0.02, motion);
  FourRopeBox b(R_BP, Vec3(0.3, -0.2, 0.05), 0.02, motion);
  int slack_steps = 0;
  for (int n = 0; n < 3000; ++n) {
    a.world->Step();
    b.world->Step();
    const Pose pa = a.world->BodyPose(a.box), pb = b.world->BodyPose(b.box);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(pa.p[j], pb.p[j]) << "step " << n;
    for (int j = 0; j < 9; ++j) ASSERT_EQ(pa.R.data()[j], pb.R.data()[j]) << "step " << n;
    const Vec3 va = a.world->BodyVelocity(a.box), vb = b.world->BodyVelocity(b.box);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(va[j], vb[j]) << "step " << n;
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(a.world->RopeLineTension(a.ropes[i]), b.world->RopeLineTension(b.ropes[i]));
      slack_steps += a.world->RopeSlack(a.ropes[i]) ? 1 : 0;
    }
    ASSERT_EQ(a.world->MechanicalEnergy(), b.world->MechanicalEnergy());
  }
  EXPECT_GT(a.world->BodyVelocity(a.box).norm(), 0.01);  // something did happen
  EXPECT_GT(slack_steps, 0);                             // and the ropes went slack
  std::printf("[measured] determinism: 3000 steps bit-identical, %d slack rope-steps\n",
              slack_steps);
}

// 9. Refusals that name what is wrong; the read-outs before the first step.
void ExpectRefusal(const std::function<void()>& call, const std::string& message) {
  try {
    call();
    ADD_FAILURE() << "expected the refusal '" << message << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(RopeApi, RefusesBadInputAndReadsZeroBeforeTheFirstStep) {
  const SceneModel m = Compile(kPhysics + "hanging_load.yaml");
  const Kinematics kin(m);
  const int load = m.FindBody("load"), rope = m.FindRope("sling");
  Configuration c = kin.Initial();
  c.translation[load] = m.vessel.vertices.at(0).p_B - Vec3(0, 0, 20);  // just taut
  ExpectRefusal([&] { SceneWorld w(m, c, WorldSettings{0.0}); },
                "SceneWorld: time step must be > 0 s");
  ExpectRefusal([&] { SceneWorld w(m, c, WorldSettings{-1e-3}); },
                "SceneWorld: time step must be > 0 s");
  ExpectRefusal([&] { SceneWorld w(m, Configuration{}, WorldSettings{kH}); },
                "SceneWorld: the configuration does not match the model");
  SceneModel no_ea = m;
  no_ea.ropes[rope].ea = 0;
  ExpectRefusal([&] { SceneWorld w(no_ea, c, WorldSettings{kH}); },
                "SceneWorld: rope 'sling': EA must be > 0");
  SceneModel on_vessel = m;
  on_vessel.ropes[rope].path.back() = on_vessel.ropes[rope].path.front();
  ExpectRefusal([&] { SceneWorld w(on_vessel, c, WorldSettings{kH}); },
                "SceneWorld: rope 'sling': both ends and every sheave are on the vessel");

  SceneWorld world(m, c, WorldSettings{kH});
  ExpectRefusal([&] { world.RopeLineTension(3); }, "SceneWorld: unknown rope");
  ExpectRefusal([&] { world.RopeLength(-1); }, "SceneWorld: unknown rope");
  ExpectRefusal([&] { world.BodyPose(7); }, "SceneWorld: unknown body");
  ExpectRefusal(
      [&] {
        world.SetBodyVelocity(load, Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0),
                              Vec3::Zero());
      },
      "SceneWorld: velocities must be finite");
  EXPECT_EQ(world.RopeLineTension(rope), 0.0);  // before the first step
  EXPECT_TRUE(world.RopeSlack(rope));
  EXPECT_DOUBLE_EQ(world.RopeLength(rope), 20.0);
  EXPECT_DOUBLE_EQ(world.RopeUnstretchedLength(rope), 20.0);
  EXPECT_EQ(world.step_count(), 0);
  EXPECT_EQ(world.time_step_sec(), kH);
}

// A rope without stiffness or length does not reach the world: the scene compiler refuses it
// where it was written.
TEST(RopeApi, ASlingWithoutLengthOrStiffnessIsRefusedWhereItIsWritten) {
  std::ifstream in(kPhysics + "hanging_load.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const struct {
    std::string from, to, error;
  } cases[] = {
      {"length: 20 m", "length: 0 m",
       ":21:13: error: sling 'sling': length: expected a positive length such as '12 m', got "
       "'0 m'"},
      {"ea: 5e8 N", "ea: 0 N",
       ":22:9: error: sling 'sling': ea: expected a positive force such as '500 kN', got '0 N'"},
  };
  for (const auto& c : cases) {
    std::string changed = text;
    const size_t at = changed.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    changed.replace(at, c.from.size(), c.to);
    const std::string path = ::testing::TempDir() + "physics_bad_sling.yaml";
    std::ofstream(path) << changed;
    Diagnostics diag;
    EXPECT_FALSE(CompileScene(path, {}, diag)) << c.to;
    EXPECT_NE(diag.Format().find(path + c.error), std::string::npos) << diag.Format();
  }
}

}  // namespace
}  // namespace liftplan
