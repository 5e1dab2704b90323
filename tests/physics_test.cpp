// Rope world against analytic solutions: pendulum period, tension-only flight, static stretch,
// parts of line, heave, energy, determinism. Point masses hang from anchors; z is up.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/physics/rope_world.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;  // m/s^2
constexpr double kH = 1e-3;  // s

using Vec3 = Eigen::Vector3d;

// A point mass (tiny inertia, rope at its COG) on one rope from an anchor at the origin or on a
// path.
struct Hanging {
  std::unique_ptr<RopeWorld> world;
  RopeWorld::BodyId load;
  RopeWorld::AnchorId anchor;
  RopeWorld::RopeId rope;
};

struct HangingSpec {
  double mass = 6000;  // kg
  double ea = 5e8;     // N
  double l0 = 20;      // m
  int parts = 1;
  double damping_ratio = 0;
  Vec3 p_WB = Vec3::Zero();
  Vec3 v_WB = Vec3::Zero();
  RopeWorld::AnchorPath path;  // empty: fixed at the origin
};

Hanging MakeHanging(const HangingSpec& s) {
  Hanging h;
  h.world = std::make_unique<RopeWorld>(kH);
  h.world->SetGravity({0, 0, -kG});
  RopeWorld::BodySpec body;
  body.mass = s.mass;
  body.inertia_B = Eigen::Matrix3d::Identity();  // kg m^2: a point mass for 6 t
  body.p_WB = s.p_WB;
  body.v_WB = s.v_WB;
  h.load = h.world->AddBody(body);
  h.anchor = s.path ? h.world->AddMovingAnchor(s.path) : h.world->AddAnchor(Vec3::Zero());
  RopeWorld::RopeSpec rope;
  rope.end_a = RopeWorld::Attachment::OnAnchor(h.anchor);
  rope.end_b = RopeWorld::Attachment::OnBody(h.load, Vec3::Zero());
  rope.ea = s.ea;
  rope.unstretched_length = s.l0;
  rope.parts = s.parts;
  rope.damping_ratio = s.damping_ratio;
  h.rope = h.world->AddRope(rope);
  return h;
}

double Percent(double measured, double expected) { return 100.0 * (measured / expected - 1.0); }

// 1. Period of a small swing = 2 pi sqrt(L/g), L the stretched length.
TEST(RopePendulum, PeriodMatchesSmallAngleTheory) {
  const double m = 6000, ea = 5e8, theta0 = 2.0 * kPi / 180.0;
  for (double l0 : {42.65, 55.29, 67.0}) {
    const double l_static = l0 * (1 + m * kG / ea);                    // stretched at the bottom
    const double l_start = l0 * (1 + m * kG * std::cos(theta0) / ea);  // at the release angle
    HangingSpec spec;
    spec.l0 = l0;
    spec.p_WB = {l_start * std::sin(theta0), 0, -l_start * std::cos(theta0)};
    Hanging h = MakeHanging(spec);
    // Zero crossings of x, both directions, linearly interpolated; 3 full periods.
    std::vector<double> crossings;
    double x_prev = h.world->BodyPosition(h.load).x();
    while (crossings.size() < 7) {
      h.world->Step();
      const double x = h.world->BodyPosition(h.load).x();
      if ((x_prev > 0) != (x > 0)) crossings.push_back(h.world->time_sec() - kH * x / (x - x_prev));
      x_prev = x;
    }
    const double period = (crossings.back() - crossings.front()) / 3.0;
    const double theory = 2 * kPi * std::sqrt(l_static / kG);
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
  const double l_static = spec.l0 * (1 + spec.mass * kG / spec.ea);
  spec.p_WB = {0, 0, -l_static};
  spec.v_WB = {0.5, 0, 3.0};
  Hanging h = MakeHanging(spec);
  RopeWorld& w = *h.world;
  const Vec3 g_W(0, 0, -kG);

  bool flying = false, caught = false;
  double t_release = 0, t_catch = 0, length_at_catch = 0, peak_after_catch = 0;
  Vec3 p_release = Vec3::Zero(), v_release = Vec3::Zero();
  int slack_steps = 0;
  double max_err_continuous = 0, max_err_discrete = 0;
  while (w.time_sec() < 1.0) {
    const double length_before = w.RopeLength(h.rope);
    const Vec3 p_before = w.BodyPosition(h.load), v_before = w.BodyVelocity(h.load);
    const double t_before = w.time_sec();
    w.Step();
    const double tension = w.RopeLineTension(h.rope);
    const double length_after = w.RopeLength(h.rope);
    ASSERT_GE(tension, 0.0) << "compressive rope force at t=" << w.time_sec();
    EXPECT_EQ(w.RopeSlack(h.rope), tension == 0.0);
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
        EXPECT_EQ(w.RopeTotalTension(h.rope), 0.0);
        EXPECT_TRUE(w.RopeSlack(h.rope));
      }
      // Semi-implicit Euler lands on x0 + v0 t + g h^2 n(n+1)/2, i.e. g h t / 2 off the parabola.
      const double tau = w.time_sec() - t_release;
      const double n = std::round(tau / kH);
      const Vec3 p = w.BodyPosition(h.load);
      const Vec3 parabola = p_release + v_release * tau + 0.5 * g_W * tau * tau;
      const Vec3 discrete = p_release + v_release * tau + 0.5 * g_W * kH * kH * n * (n + 1);
      const double err = (p - parabola).norm();
      max_err_continuous = std::max(max_err_continuous, err);
      max_err_discrete = std::max(max_err_discrete, (p - discrete).norm());
      EXPECT_LE(err, 0.5 * kG * kH * tau + 1e-9) << "t=" << w.time_sec();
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
      0.5 * kG * kH * (t_catch - t_release), max_err_discrete, length_at_catch - spec.l0,
      peak_after_catch);
  EXPECT_LT(max_err_discrete, 1e-9);
  EXPECT_GT(slack_steps, 550);
  EXPECT_NEAR(t_catch, t_catch_theory, 2 * kH);
  EXPECT_NEAR(length_at_catch, spec.l0, speed * kH);
  EXPECT_GT(peak_after_catch, 10 * spec.mass * kG);  // the catch is a snap load
}

// 3. Static stretch m g L0 / EA after damped settling, for a light and a heavy load.
TEST(RopeStretch, SettlesAtStaticExtension) {
  for (double m : {6000.0, 160000.0}) {
    HangingSpec spec;
    spec.mass = m;
    spec.damping_ratio = 0.5;
    spec.p_WB = {0, 0, -spec.l0};  // released unstretched
    Hanging h = MakeHanging(spec);
    while (h.world->time_sec() < 3.0) h.world->Step();
    const double extension = h.world->RopeLength(h.rope) - spec.l0;
    const double theory = m * kG * spec.l0 / spec.ea;
    const double tension = h.world->RopeLineTension(h.rope);
    std::printf(
        "[measured] stretch m=%.0f kg: extension %.6f mm vs %.6f mm (%+.2e %%), "
        "tension %.3f N vs mg (%+.2e %%)\n",
        m, 1e3 * extension, 1e3 * theory, Percent(extension, theory), tension,
        Percent(tension, m * kG));
    EXPECT_LT(std::abs(Percent(extension, theory)), 0.1) << "m " << m;
    EXPECT_LT(std::abs(Percent(tension, m * kG)), 0.1) << "m " << m;
  }
}

// 4. Four parts of line: each carries W/4, the stretch is that of one part under W/4.
TEST(RopePartsOfLine, FourPartsShareTheLoad) {
  HangingSpec spec;
  spec.mass = 40000;
  spec.parts = 4;
  spec.damping_ratio = 0.5;
  spec.p_WB = {0, 0, -spec.l0};
  Hanging h = MakeHanging(spec);
  while (h.world->time_sec() < 2.0) h.world->Step();
  const double weight = spec.mass * kG;
  const double line = h.world->RopeLineTension(h.rope);
  const double total = h.world->RopeTotalTension(h.rope);
  const double extension = h.world->RopeLength(h.rope) - spec.l0;
  const double theory = weight * spec.l0 / (spec.parts * spec.ea);
  std::printf(
      "[measured] 4 parts: line tension %.3f N vs W/4 %.3f N (%+.2e %%), total %.3f N, "
      "extension %.6f mm vs %.6f mm (%+.2e %%)\n",
      line, weight / 4, Percent(line, weight / 4), total, 1e3 * extension, 1e3 * theory,
      Percent(extension, theory));
  EXPECT_LT(std::abs(Percent(line, weight / 4)), 0.1);
  EXPECT_DOUBLE_EQ(total, 4 * line);
  EXPECT_LT(std::abs(Percent(extension, theory)), 0.1);
}

// Heave of the suspension point z_A = A sin(w t); the load's periodic (forced) solution is
// z = -L_s + A r sin(w t), r = 1 / (1 - (w/wn)^2), tension T = m (g - A w^2 r sin(w t)).
struct Heave {
  double mass = 6000, ea = 5e8, l0 = 20, amplitude = 1, omega = 0;
  double Wn() const { return std::sqrt(ea / l0 / mass); }
  double R() const { return 1 / (1 - (omega / Wn()) * (omega / Wn())); }
  double LStatic() const { return l0 + mass * kG * l0 / ea; }
  double Tension(double t) const {
    return mass * (kG - amplitude * omega * omega * R() * std::sin(omega * t));
  }
  Hanging Make() const {
    HangingSpec spec;
    spec.mass = mass;
    spec.ea = ea;
    spec.l0 = l0;
    spec.p_WB = {0, 0, -LStatic()};
    spec.v_WB = {0, 0, amplitude * omega * R()};
    const double a = amplitude, w = omega;
    spec.path = [a, w](double t) { return Vec3(0, 0, a * std::sin(w * t)); };
    return MakeHanging(spec);
  }
};

// 5a. Peak tension m (g + A w^2) for a 10 s heave.
TEST(RopeHeave, PeakTensionMatchesPeriodicSolution) {
  Heave heave;
  heave.omega = 2 * kPi / 10.0;
  Hanging h = heave.Make();
  double peak = 0, low = 1e30, max_err = 0;
  while (h.world->time_sec() < 12.0) {
    h.world->Step();
    const double tension = h.world->RopeLineTension(h.rope);
    peak = std::max(peak, tension);
    low = std::min(low, tension);
    max_err = std::max(max_err, std::abs(tension - heave.Tension(h.world->time_sec())));
  }
  const double a_w2 = heave.amplitude * heave.omega * heave.omega;
  const double theory = heave.mass * (kG + a_w2);
  std::printf(
      "[measured] heave T=10 s: peak %.2f N vs m(g+Aw^2) %.2f N (%+.4f %%), low %.2f N vs "
      "m(g-Aw^2) %.2f N (%+.4f %%), max |T - T_periodic(t)| %.2f N\n",
      peak, theory, Percent(peak, theory), low, heave.mass * (kG - a_w2),
      Percent(low, heave.mass * (kG - a_w2)), max_err);
  EXPECT_LT(std::abs(Percent(peak, theory)), 0.5);
  EXPECT_LT(std::abs(Percent(low, heave.mass * (kG - a_w2))), 0.5);
  EXPECT_LT(max_err, 1e-4 * theory);
}

// 5b. With A w^2 > g the rope goes slack where the periodic solution would need T < 0, and the
// load flies ballistically until the distance to the (still heaving) anchor reaches L0 again.
TEST(RopeHeave, SlackIntervalWhereTensionWouldBeNegative) {
  Heave heave;
  heave.omega = 2 * kPi / 1.5;  // A w^2 = 17.5 m/s^2 > g
  ASSERT_GT(heave.amplitude * heave.omega * heave.omega, kG);
  const double w = heave.omega, a = heave.amplitude, r = heave.R();

  // Onset: T(t) = 0 on the way up, sin(w t_s) = g / (A w^2 r).
  const double t_slack = std::asin(kG / (a * w * w * r)) / w;
  // End: ballistic load from the periodic state at t_s, distance to the anchor back to L0.
  const double z_s = -heave.LStatic() + a * r * std::sin(w * t_slack);
  const double vz_s = a * w * r * std::cos(w * t_slack);
  auto gap = [&](double t) {  // distance - L0
    const double tau = t - t_slack;
    return a * std::sin(w * t) - (z_s + vz_s * tau - 0.5 * kG * tau * tau) - heave.l0;
  };
  double lo = t_slack + 1e-3, hi = lo;
  while (gap(hi) < 0) hi += 1e-4;  // first crossing back to taut
  lo = hi - 1e-4;
  for (int i = 0; i < 60; ++i) (gap(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  const double t_taut = hi;

  // The per-step slack flag, collected into intervals [start of first slack step, end of last].
  Hanging h = heave.Make();
  struct Interval {
    double begin, end;
  };
  std::vector<Interval> intervals;
  bool slack_before = false;
  while (h.world->time_sec() < t_taut + 0.3) {
    const double t_before = h.world->time_sec();
    h.world->Step();
    ASSERT_GE(h.world->RopeLineTension(h.rope), 0.0);
    const bool slack = h.world->RopeSlack(h.rope);
    if (slack) {
      EXPECT_EQ(h.world->RopeLineTension(h.rope), 0.0);
    }
    if (slack && !slack_before) intervals.push_back({t_before, h.world->time_sec()});
    if (slack) intervals.back().end = h.world->time_sec();
    slack_before = slack;
  }
  ASSERT_FALSE(intervals.empty());
  std::printf(
      "[measured] heave T=1.5 s: first slack interval %.4f .. %.4f s, theory %.4f .. %.4f "
      "s (periodic T < 0 until %.4f s); %zu interval(s) in %.2f s\n",
      intervals[0].begin, intervals[0].end, t_slack, t_taut,
      (kPi - std::asin(kG / (a * w * w * r))) / w, intervals.size(), h.world->time_sec());
  EXPECT_NEAR(intervals[0].begin, t_slack, 3 * kH);
  EXPECT_NEAR(intervals[0].end, t_taut, 3 * kH);
}

// 6. Undamped swing: mechanical energy holds over 60 s. Semi-implicit Euler makes E(x_n, v_n)
// oscillate by O(h) at the swing frequency without drift, so both the maximum deviation and the
// drift of the per-period mean are checked, relative to the swing energy (E0 - E at rest), not
// to E0 itself, which depends on the potential's datum.
TEST(RopeEnergy, UndampedSwingConservesEnergy) {
  HangingSpec spec;
  const double theta0 = 20 * kPi / 180, k = spec.ea / spec.l0;
  const double l_start = spec.l0 + spec.mass * kG * std::cos(theta0) / k;
  spec.p_WB = {l_start * std::sin(theta0), 0, -l_start * std::cos(theta0)};
  Hanging h = MakeHanging(spec);
  const double e_static = spec.mass * kG / k;
  const double energy_rest = -spec.mass * kG * (spec.l0 + e_static) + 0.5 * k * e_static * e_static;
  const double e0 = h.world->MechanicalEnergy();
  const double swing = e0 - energy_rest;
  const double period = 2 * kPi * std::sqrt(spec.l0 / kG) *
                        (1 + theta0 * theta0 / 16 + 11 * std::pow(theta0, 4) / 3072);
  double max_dev = 0, sum_first = 0, sum_last = 0;
  int n_first = 0, n_last = 0;
  while (h.world->time_sec() < 60.0 - 1e-9) {
    h.world->Step();
    const double t = h.world->time_sec();
    const double dev = h.world->MechanicalEnergy() - e0;
    max_dev = std::max(max_dev, std::abs(dev));
    if (t <= period) sum_first += dev, ++n_first;
    if (t > 60.0 - period) sum_last += dev, ++n_last;
  }
  const double drift = sum_last / n_last - sum_first / n_first;
  std::printf(
      "[measured] energy 60 s: swing energy %.1f J, max |E-E0| %.3f J = %.4f %% of swing "
      "(%.2e %% of |E0|), per-period mean drift %+.4f J = %+.2e %%\n",
      swing, max_dev, 100 * max_dev / swing, 100 * max_dev / std::abs(e0), drift,
      100 * drift / swing);
  EXPECT_LT(max_dev / swing, 1e-3);
  EXPECT_LT(std::abs(drift) / swing, 1e-5);
}

// A 100 t box (10 x 4 x 2 m) on four vertical ropes of different EA: statically indeterminate.
// The body frame B is turned against the principal axes P, so inertia_B is not diagonal and the
// attachment points are given in B: the result must not care.
struct FourRopeLoad {
  static constexpr double kMass = 1e5, kL0 = 10;
  RopeWorld world{kH};
  RopeWorld::BodyId load;
  std::vector<RopeWorld::RopeId> ropes;
  const double ea[4] = {1e8, 2e8, 3e8, 4e8}, x[4] = {5, -5, -5, 5}, y[4] = {2, 2, -2, -2};

  FourRopeLoad(const Eigen::Matrix3d& R_BP, const Vec3& offset, double damping_ratio,
               const RopeWorld::AnchorPath& heave) {
    world.SetGravity({0, 0, -kG});
    const Vec3 inertia_P = kMass / 12 * Vec3(4 * 4 + 2 * 2, 10 * 10 + 2 * 2, 10 * 10 + 4 * 4);
    RopeWorld::BodySpec body;
    body.mass = kMass;
    body.inertia_B = R_BP * inertia_P.asDiagonal() * R_BP.transpose();
    body.R_WB = R_BP.transpose();  // P level with W
    body.p_WB = offset;
    load = world.AddBody(body);
    for (int i = 0; i < 4; ++i) {
      const Vec3 p_WH(x[i], y[i], kL0);
      const auto hook =
          heave ? world.AddMovingAnchor([heave, p_WH](double t) -> Vec3 { return p_WH + heave(t); })
                : world.AddAnchor(p_WH);
      RopeWorld::RopeSpec rope;
      rope.end_a = RopeWorld::Attachment::OnAnchor(hook);
      rope.end_b = RopeWorld::Attachment::OnBody(load, R_BP * Vec3(x[i], y[i], 0));
      rope.ea = ea[i];
      rope.unstretched_length = kL0;
      rope.damping_ratio = damping_ratio;
      ropes.push_back(world.AddRope(rope));
    }
  }
};

TEST(RopeFourRopeLoad, IndeterminateShareMatchesLinearTheory) {
  const Eigen::Matrix3d R_BP =
      Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  FourRopeLoad s(R_BP, Vec3::Zero(), 1.0, nullptr);
  while (s.world.time_sec() < 6.0) s.world.Step();
  // Small displacements: rope i stretches by -(z + rx y_i - ry x_i); sum of forces and moments.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const double k = s.ea[i] / s.kL0;
    const Vec3 row(1, s.y[i], s.x[i]), col(-k, -k * s.y[i], k * s.x[i]);
    a += row * col.transpose();
  }
  const Vec3 q = a.lu().solve(Vec3(s.kMass * kG, 0, 0));
  double max_rel = 0;
  for (int i = 0; i < 4; ++i) {
    const double theory = -s.ea[i] / s.kL0 * (q[0] + q[1] * s.y[i] - q[2] * s.x[i]);
    max_rel = std::max(max_rel, std::abs(s.world.RopeLineTension(s.ropes[i]) / theory - 1));
  }
  const Eigen::Matrix3d R_WP = s.world.BodyOrientation(s.load) * R_BP;
  const double tilt = Eigen::AngleAxisd(R_WP).angle();
  std::printf(
      "[measured] four ropes: max tension error vs linear theory %.2e, R_WP angle %.2e rad "
      "(theory %.2e)\n",
      max_rel, tilt, std::hypot(q[1], q[2]));
  EXPECT_LT(max_rel, 1e-4);
  EXPECT_NEAR(tilt, std::hypot(q[1], q[2]), 1e-6);
}

// 7. Same calls, same results, to the bit: positions, orientations and tensions at every step.
TEST(RopeDeterminism, IdenticalRunsAreBitIdentical) {
  const Eigen::Matrix3d R_BP =
      Eigen::AngleAxisd(0.3, Vec3(0, 1, 1).normalized()).toRotationMatrix();
  auto heave = [](double t) { return Vec3(0.1 * std::sin(1.3 * t), 0, 0.5 * std::sin(2.1 * t)); };
  FourRopeLoad a(R_BP, Vec3(0.3, -0.2, 0.05), 0.02, heave);
  FourRopeLoad b(R_BP, Vec3(0.3, -0.2, 0.05), 0.02, heave);
  int slack_steps = 0;
  for (int n = 0; n < 3000; ++n) {
    a.world.Step();
    b.world.Step();
    const Vec3 pa = a.world.BodyPosition(a.load), pb = b.world.BodyPosition(b.load);
    const Eigen::Matrix3d ra = a.world.BodyOrientation(a.load),
                          rb = b.world.BodyOrientation(b.load);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(pa[j], pb[j]) << "step " << n;
    for (int j = 0; j < 9; ++j) ASSERT_EQ(ra.data()[j], rb.data()[j]) << "step " << n;
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(a.world.RopeLineTension(a.ropes[i]), b.world.RopeLineTension(b.ropes[i]));
      slack_steps += a.world.RopeSlack(a.ropes[i]) ? 1 : 0;
    }
    ASSERT_EQ(a.world.MechanicalEnergy(), b.world.MechanicalEnergy());
  }
  EXPECT_GT(a.world.BodyVelocity(a.load).norm(), 0.01);  // something did happen
  std::printf("[measured] determinism: 3000 steps bit-identical, %d slack rope-steps\n",
              slack_steps);
}

TEST(RopeWorldApi, RejectsBadInput) {
  EXPECT_THROW(RopeWorld(0.0), std::invalid_argument);
  RopeWorld world;
  RopeWorld::BodySpec body;
  EXPECT_THROW(world.AddBody(body), std::invalid_argument);  // mass 0
  body.mass = 1;
  body.inertia_B = Eigen::Matrix3d::Zero();
  EXPECT_THROW(world.AddBody(body), std::invalid_argument);
  body.inertia_B = Eigen::Matrix3d::Identity();
  body.R_WB = 2 * Eigen::Matrix3d::Identity();
  EXPECT_THROW(world.AddBody(body), std::invalid_argument);
  body.R_WB = Eigen::Matrix3d::Identity();
  const auto load = world.AddBody(body);
  const auto anchor = world.AddAnchor(Vec3(0, 0, 1));
  RopeWorld::RopeSpec rope;
  rope.end_a = RopeWorld::Attachment::OnAnchor(anchor);
  rope.end_b = RopeWorld::Attachment::OnBody(load, Vec3::Zero());
  EXPECT_THROW(world.AddRope(rope), std::invalid_argument);  // EA, L0 unset
  rope.ea = 1e6;
  rope.unstretched_length = 1;
  rope.end_b = RopeWorld::Attachment::OnAnchor(anchor);
  EXPECT_THROW(world.AddRope(rope), std::invalid_argument);  // anchor to anchor
  rope.end_b = RopeWorld::Attachment::OnBody(RopeWorld::BodyId{7}, Vec3::Zero());
  EXPECT_THROW(world.AddRope(rope), std::invalid_argument);  // unknown body
  rope.end_b = RopeWorld::Attachment::OnBody(load, Vec3::Zero());
  const auto id = world.AddRope(rope);
  EXPECT_EQ(world.RopeLineTension(id), 0.0);  // before the first step
  EXPECT_DOUBLE_EQ(world.RopeLength(id), 1.0);
  EXPECT_THROW(world.RopeLength(RopeWorld::RopeId{3}), std::invalid_argument);
}

}  // namespace
}  // namespace liftplan
