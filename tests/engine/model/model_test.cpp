// Forward kinematics and rope paths against geometry worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/compile/compiler.h"
#include "engine/model/kinematics.h"
#include "engine/model/rope_path.h"

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

SceneModel CompileText(const std::string& text) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(text, "model_test.yaml", {}, diag);
  EXPECT_TRUE(doc) << diag.Format();
  std::optional<SceneModel> m = CompileDocument(*doc, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

SceneModel E4() {
  Diagnostics diag;
  std::optional<SceneModel> m =
      CompileScene(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml", {}, diag);
  EXPECT_TRUE(m) << diag.Format();
  return *m;
}

TEST(Kinematics, E4JibTipFollowsLuffAndSlew) {
  const SceneModel m = E4();
  const Kinematics kin(m);
  Configuration c = kin.Initial();
  std::vector<Pose> poses;
  kin.ApplyActuators(c);
  kin.Poses(c, poses);
  const int jib = m.FindBody("crane.jib");
  // Heel on the column top at 10 m, 20 m jib at 45 deg.
  const Eigen::Vector3d tip = kin.VertexPosition(poses, jib, 0);
  EXPECT_NEAR(tip.x(), 20.0 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(tip.y(), 0.0, 1e-12);
  EXPECT_NEAR(tip.z(), 10.0 + 20.0 * std::sin(kPi / 4), 1e-12);
  // Slew 90 deg puts the jib to port.
  c.actuator[m.FindActuator("crane.slew_gear")] = kPi / 2;
  kin.ApplyActuators(c);
  kin.Poses(c, poses);
  const Eigen::Vector3d tip90 = kin.VertexPosition(poses, jib, 0);
  EXPECT_NEAR(tip90.x(), 0.0, 1e-12);
  EXPECT_NEAR(tip90.y(), 20.0 * std::cos(kPi / 4), 1e-12);
  EXPECT_TRUE(kin.IsAncestor(m.FindBody("crane.column"), jib));
  EXPECT_FALSE(kin.IsAncestor(jib, m.FindBody("crane.column")));
}

TEST(Kinematics, HeelAndTrimTurnGravityTheWayTheConventionsSay) {
  SceneModel m;
  m.vessel.heel = 5.0 * kPi / 180.0;
  const Eigen::Vector3d g_heel = GravityInVessel(m);
  EXPECT_GT(g_heel.y(), 0.0);  // port side down: gravity pulls to port
  EXPECT_NEAR(g_heel.norm(), m.gravity, 1e-12);
  EXPECT_NEAR(g_heel.y(), m.gravity * std::sin(m.vessel.heel), 1e-12);
  m.vessel.heel = 0.0;
  m.vessel.trim = 5.0 * kPi / 180.0;
  const Eigen::Vector3d g_trim = GravityInVessel(m);
  EXPECT_GT(g_trim.x(), 0.0);  // bow down: gravity pulls to the bow
  EXPECT_NEAR(g_trim.x(), m.gravity * std::sin(m.vessel.trim), 1e-12);
}

// One body carrying a winch drum and two sheaves (axis +y: a rope moving +x over the top wraps
// right-handed), and a hook placed by --set-like edits of its offset.
const char* kTwoSheaves = R"(
liftplan: 1
vessel: {}
cranes:
  c:
    base: [0 m, 0 m, 0 m]
    bodies:
      boom:
        mass: 1 t
        shape: {sphere: 1 m}
        vertices: {drum: [-10 m, 0 m, 10.5 m]}
        sheaves:
          a: {position: [0 m, 0 m, 10 m], axis: [0, 1, 0], diameter: 1 m}
          b: {position: [1.5 m, 0 m, 9 m], axis: [0, 1, 0], diameter: 1 m}
    hooks:
      hook:
        parent: vessel
        offset: [0.5 m, 0 m, 0 m]
        mass: 1 t
        shape: {sphere: 0.2 m}
        vertices: {top: [0 m, 0 m, 0 m]}
    actuators:
      winch: {type: winch, body: boom, vertex: drum, speed: 1 m/s}
    ropes:
      one_sheave:
        path: [{winch: winch}, {sheave: a, on: boom}, {thimble: top, on: hook}]
        ea: 1e8 N
      two_sheaves:
        path: [{winch: winch}, {sheave: a, on: boom}, {sheave: b, on: boom},
               {thimble: top, on: hook}]
        ea: 1e8 N
plan:
  - name: hang
)";

struct Rig {
  SceneModel model;
  Kinematics kin;
  Configuration config;
  std::vector<Pose> poses;
  explicit Rig(const SceneModel& m) : model(m), kin(model), config(kin.Initial()) { Place(); }
  void Place() {
    kin.ApplyActuators(config);
    kin.Poses(config, poses);
  }
  void MoveHook(const Eigen::Vector3d& p) {
    config.translation[model.FindBody("c.hook")] = p;
    Place();
  }
  RopePath Path(const std::string& rope) {
    return ComputeRopePath(model, kin, model.ropes[model.FindRope(rope)], poses, {});
  }
};

TEST(RopePath, OverOneSheaveTheTangentsAndWrapAreExact) {
  Rig rig(CompileText(kTwoSheaves));
  // Horizontal lead onto the top of the sheave, vertical fall from its right side: 90 deg wrap.
  const RopePath path = rig.Path("c.one_sheave");
  ASSERT_EQ(path.spans.size(), 2u);
  EXPECT_NEAR((path.spans[0].p_b - Eigen::Vector3d(0, 0, 10.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.spans[1].p_a - Eigen::Vector3d(0.5, 0, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(path.wrap_length, 0.5 * kPi / 2, 1e-12);
  EXPECT_NEAR(path.length, 10.0 + 0.5 * kPi / 2 + 10.0, 1e-12);
  EXPECT_EQ(path.spans[0].body_a, rig.model.FindBody("c.boom"));
  EXPECT_EQ(path.spans[1].body_b, rig.model.FindBody("c.hook"));
}

TEST(RopePath, TheLastTouchedSheaveSwitchesWithTheOutreach) {
  Rig rig(CompileText(kTwoSheaves));
  const Rope& rope = rig.model.ropes[rig.model.FindRope("c.two_sheaves")];
  // Hook close in, below sheave b: the rope runs over a and then b.
  rig.MoveHook({2.0, 0.0, 0.0});
  const RopePath in = rig.Path("c.two_sheaves");
  EXPECT_EQ(in.LastTouchedSheave(rope), 2);
  EXPECT_EQ(in.spans.size(), 3u);
  // Hook far out and high: the rope leaves a above b and never touches it.
  rig.MoveHook({10.0, 0.0, 5.0});
  const RopePath out = rig.Path("c.two_sheaves");
  EXPECT_EQ(out.LastTouchedSheave(rope), 1);
  EXPECT_EQ(out.spans.size(), 2u);
  EXPECT_FALSE(out.touched[2]);
}

TEST(RopePath, LengthIsContinuousWhereTheContactSwitches) {
  Rig rig(CompileText(kTwoSheaves));
  const Rope& rope = rig.model.ropes[rig.model.FindRope("c.two_sheaves")];
  // Swing the hook on a circle around sheave b's far side; the switch happens on the way.
  int switches = 0;
  int last = -2;
  double previous_length = 0.0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Eigen::Vector3d hook(2.0 + 8.0 * t, 0.0, 5.0 * t);
    rig.MoveHook(hook);
    const RopePath p = rig.Path("c.two_sheaves");
    const int touched = p.LastTouchedSheave(rope);
    if (last != -2 && touched != last) ++switches;
    if (i > 0) {
      // The hook moves 9.43 mm per sample: the rope length cannot change by more.
      EXPECT_LE(std::abs(p.length - previous_length), std::hypot(8.0, 5.0) / n + 1e-9) << t;
    }
    last = touched;
    previous_length = p.length;
  }
  EXPECT_EQ(switches, 1);
}

TEST(RopePath, PartsOfLineMultiplyTheLastSpan) {
  SceneModel m = CompileText(kTwoSheaves);
  m.ropes[m.FindRope("c.one_sheave")].parts = 4;
  Rig rig(m);
  const RopePath path = rig.Path("c.one_sheave");
  EXPECT_EQ(path.spans.back().multiplicity, 4);
  // Lead, quarter wrap, four falls, and the other three falls' wrap at the tangent point
  // (rope_path.h): 3 r psi, the tangent point a quarter turn back from the sheave's downward
  // direction (psi = -pi/2).
  EXPECT_NEAR(path.length, 10.0 + 0.5 * kPi / 2 + 4 * 10.0 - 3 * 0.5 * kPi / 2, 1e-12);
}

// The length of a multi-part tackle is stationary at its tangent point: moving the hook changes
// it by n times the unit span vector (the rope force's direction) to first order, sideways in
// the sheave's plane too, so the rope force is the gradient of the length it stretches.
TEST(RopePath, AMultiPartLengthChangesByNTimesTheSpanDirection) {
  SceneModel m = CompileText(kTwoSheaves);
  m.ropes[m.FindRope("c.one_sheave")].parts = 4;
  Rig rig(m);
  const int hook = rig.model.FindBody("c.hook");
  const Eigen::Vector3d p0 = rig.config.translation[hook] + Eigen::Vector3d(0.7, 0.3, 0.0);
  rig.MoveHook(p0);  // the falls swung out of line
  const RopeSpan last = rig.Path("c.one_sheave").spans.back();
  const Eigen::Vector3d u = (last.p_b - last.p_a).normalized();
  const double d = 1e-6;
  for (int axis = 0; axis < 3; ++axis) {
    rig.MoveHook(p0 + d * Eigen::Vector3d::Unit(axis));
    const double plus = rig.Path("c.one_sheave").length;
    rig.MoveHook(p0 - d * Eigen::Vector3d::Unit(axis));
    const double minus = rig.Path("c.one_sheave").length;
    const double gradient = (plus - minus) / (2 * d);
    std::printf("[measured] axis %d: dL/dx %.9f vs 4 u %.9f\n", axis, gradient, 4.0 * u[axis]);
    // Out of the sheave's plane (y) to the difference quotient's error. In it (x, z) the falls'
    // fleet angle b (0.03 rad here) leaves a second-order term: the lumped tangent point lies in
    // the sheave's plane, so the length is stationary there only to n r (1 - cos b) / s per unit
    // (9e-5 here, s the falls' length). Without the tackle term the lengths differ by (n - 1) r
    // times the tangent point's turn per unit, to first order.
    EXPECT_NEAR(gradient, 4.0 * u[axis], axis == 1 ? 1e-6 : 1.5e-4) << "axis " << axis;
  }
}

TEST(RopePath, WinchPayoutsLeftToTheGeometryStartTaut) {
  Rig rig(CompileText(kTwoSheaves));
  InitializeWinchPayouts(rig.model, rig.kin, rig.config);
  EXPECT_NEAR(rig.config.actuator[rig.model.FindActuator("c.winch")],
              rig.Path("c.one_sheave").length, 1e-12);
}

}  // namespace
}  // namespace liftplan
