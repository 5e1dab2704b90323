// The load on a hook is one quantity (engine/statics/hook_load.h), whichever way the rigging
// reaches the hook: slings from its eye, a grommet, a shackle, a shackle and master link, a
// spreader bar, the load pinned to it, a load shared by two hooks. In each case the load-chart
// check, the hook's own SWL check, the report's hook loads and the snapshot's labels read the
// weight that hangs below the hook, and a chart that allows less than that weight fails.
#include "engine/statics/hook_load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/io/format.h"
#include "planner/report/report_data.h"
#include "planner/run/static_plan.h"
#include "render/renderer.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

// A pedestal crane on a heeled barge (so the vertical is not the deck's z) with two hooks, each
// on a 4-part tackle from its own tip sheave. The hook's chart allows 52.5 t at the radius the
// plan reaches, its own SWL is 100 t; the load weighs 70.6 t. `rigging` hangs the load.
std::string Scene(const std::string& rigging, bool second_hook_used) {
  std::string s = R"(liftplan: 1
name: hook load
vessel:
  name: barge
  heel: 2 deg
  trim: 1 deg
  deck_height: 0 m
  hull: {length: 80 m, beam: 24 m, depth: 6 m}
cranes:
  crane:
    base: [0 m, 0 m, 0 m]
    bodies:
      pedestal:
        mass: 60 t
        cog: [0 m, 0 m, 4 m]
        shape: {cylinder: {radius: 1.5 m, length: 8 m, axis: z}, center: [0 m, 0 m, 4 m]}
        vertices: {top: [0 m, 0 m, 8 m]}
      house:
        parent: pedestal
        at: top
        joint: {rz: slew_gear}
        mass: 90 t
        cog: [-1 m, 0 m, 2 m]
        shape: {box: [6 m, 4 m, 3 m], center: [-1 m, 0 m, 1.5 m]}
        vertices:
          heel: [1 m, 0 m, 1 m]
          drum_a: [-3 m, 1 m, 2 m]
          drum_b: [-3 m, -1 m, 2 m]
      jib:
        parent: house
        at: heel
        rotation: [0 deg, -50 deg, 0 deg]
        joint: {ry: luff_drive}
        mass: 45 t
        cog: [15 m, 0 m, 0 m]
        shape: {box: [30 m, 1 m, 1 m], center: [15 m, 0 m, 0 m]}
        sheaves:
          tip_a: {position: [30 m, 3 m, 0 m], axis: [0, 1, 0], diameter: 1 m}
          tip_b: {position: [30 m, -3 m, 0 m], axis: [0, 1, 0], diameter: 1 m}
    hooks:
      hook:
        parent: vessel
        offset: [20 m, 3 m, 12 m]
        mass: 4 t
        swl: 100 t
        shape: {box: [1 m, 1 m, 2 m]}
        vertices: {block: [0 m, 0 m, 1 m], eye: [0 m, 0 m, -1 m]}
      hook_b:
        parent: vessel
        offset: [20 m, -3 m, 12 m]
        mass: 4 t
        swl: 100 t
        shape: {box: [1 m, 1 m, 2 m]}
        vertices: {block: [0 m, 0 m, 1 m], eye: [0 m, 0 m, -1 m]}
    actuators:
      slew_gear: {type: slewing_gear, speed: 0.5 deg/s}
      luff_drive: {type: joint_drive, range: [-80 deg, -10 deg], speed: 0.3 deg/s}
      winch_a: {type: winch, body: house, vertex: drum_a, speed: 20 m/min}
      winch_b: {type: winch, body: house, vertex: drum_b, speed: 20 m/min}
    ropes:
      hoist_a:
        path: [{winch: winch_a}, {sheave: tip_a, on: jib}, {thimble: block, on: hook}]
        parts: 4
        ea: 4e8 N
        mbl: 3 MN
      hoist_b:
        path: [{winch: winch_b}, {sheave: tip_b, on: jib}, {thimble: block, on: hook_b}]
        parts: 4
        ea: 4e8 N
        mbl: 3 MN
    controllers:
      slew: {type: slew_angle, actuator: slew_gear}
      luff: {type: luff_angle, body: jib, actuator: luff_drive}
      below_a: {type: hook_below_tip, hook: hook, sheave: {sheave: tip_a, on: jib}, actuator: winch_a}
      below_b: {type: hook_below_tip, hook: hook_b, sheave: {sheave: tip_b, on: jib}, actuator: winch_b}
    load_charts:
      hook: {radius: [5 m, 40 m], swl: [52.5 t, 52.5 t], max_heel: 5 deg, max_trim: 2 deg}
      hook_b: {radius: [5 m, 40 m], swl: [52.5 t, 52.5 t], max_heel: 5 deg, max_trim: 2 deg}
loads:
  box:
    parent: vessel
    offset: [19 m, PLACE_Y, 2 m]
    mass: 70.6 t
    cog: [0 m, 0 m, -1 m]
    shape: {box: [4 m, 3 m, 2 m], center: [0 m, 0 m, -1 m]}
    vertices:
      top: [0 m, 0 m, 0 m]
      a_fwd_ps: [2 m, 1.5 m, 0 m]
      a_fwd_sb: [2 m, -1.5 m, 0 m]
      a_aft_ps: [-2 m, 1.5 m, 0 m]
      a_aft_sb: [-2 m, -1.5 m, 0 m]
      b_fwd: [2 m, 0 m, 0 m]
      b_aft: [-2 m, 0 m, 0 m]
checks: {daf: 1.0, clearance: 0 m}
plan:
  - name: lift
    set: {crane.slew: 0 deg, crane.luff: 50 deg, crane.below_a: 6 m, crane.below_b: 6 m}
)";
  s.replace(s.find("PLACE_Y"), 7, second_hook_used ? "0 m" : "3 m");
  return s + rigging;
}

// Four slings from `from` (a body and its vertex names per corner) to the box's corners.
std::string FourSlings(const std::string& body, const std::vector<std::string>& at,
                       double length_m) {
  const char* corners[] = {"a_fwd_ps", "a_fwd_sb", "a_aft_ps", "a_aft_sb"};
  std::string s;
  for (int i = 0; i < 4; ++i) {
    s += "  sling_" + std::to_string(i) + ": {type: sling, from: {body: " + body +
         ", vertex: " + at[i] + "}, to: {body: box, vertex: " + corners[i] +
         "}, length: " + FormatFixed(length_m, 3) + " m, ea: 2e8 N, mbl: 4 MN}\n";
  }
  return s;
}

struct Way {
  const char* name;
  std::string rigging;  // the scene's rigging (and any load coupling)
  bool two_hooks = false;
  double rigging_kg = 0.0;  // mass of rigging bodies below the hooks
};

std::vector<Way> Ways() {
  const std::vector<std::string> eye(4, "eye");
  std::vector<Way> ways;
  ways.push_back({"slings from the hook's eye", "rigging:\n" + FourSlings("crane.hook", eye, 6)});
  ways.push_back({"a grommet from the eye",
                  "rigging:\n  grommet: {type: grommet, from: {body: crane.hook, vertex: eye}, "
                  "to: {body: box, vertex: top}, length: 4 m, ea: 2e8 N, mbl: 4 MN}\n"});
  ways.push_back({"a shackle pinned to the eye",
                  "rigging:\n  shackle: {type: shackle, parent: crane.hook, at: eye, vertex: bow, "
                  "mass: 0.5 t, "
                  "swl: 120 t, shape: {box: [0.3 m, 0.3 m, 0.6 m]}, vertices: {bow: [0 m, 0 m, 0.3 "
                  "m], pin: [0 m, 0 m, -0.3 m]}}\n" +
                      FourSlings("shackle", std::vector<std::string>(4, "pin"), 6),
                  false, 500.0});
  ways.push_back(
      {"a shackle and a master link",
       "rigging:\n  shackle: {type: shackle, parent: crane.hook, at: eye, vertex: bow, mass: 0.5 "
       "t, "
       "shape: {box: [0.3 m, 0.3 m, 0.6 m]}, vertices: {bow: [0 m, 0 m, 0.3 m], pin: [0 m, 0 m, "
       "-0.3 m]}}\n"
       "  master_link: {type: shackle, parent: shackle, at: pin, vertex: top, mass: 0.8 t, "
       "shape: {box: [0.3 m, 0.3 m, 0.8 m]}, vertices: {top: [0 m, 0 m, 0.4 m], bottom: [0 m, 0 m, "
       "-0.4 m]}}\n" +
           FourSlings("master_link", std::vector<std::string>(4, "bottom"), 5.5),
       false, 1300.0});
  ways.push_back(
      {"a spreader bar",
       "rigging:\n  bar: {type: spreader_bar, parent: crane.hook, at: eye, vertex: lug, mass: 3 t, "
       "swl: 150 t, shape: {box: [4.2 m, 0.4 m, 0.4 m]}, vertices: {lug: [0 m, 0 m, 0.5 m], fwd: "
       "[2 m, 0 m, -0.3 m], "
       "aft: [-2 m, 0 m, -0.3 m]}}\n" +
           FourSlings("bar", {"fwd", "fwd", "aft", "aft"}, 4),
       false, 3000.0});
  {
    Way w{"the load pinned to the eye", "", false, 0.0};
    ways.push_back(w);
  }
  ways.push_back({"slings from two hooks",
                  "rigging:\n  sa: {type: sling, from: {body: crane.hook, vertex: eye}, to: {body: "
                  "box, vertex: a_fwd_ps}, length: 7 m, ea: 2e8 N, mbl: 4 MN}\n"
                  "  sb: {type: sling, from: {body: crane.hook, vertex: eye}, to: {body: "
                  "box, vertex: a_aft_ps}, length: 7 m, ea: 2e8 N, mbl: 4 MN}\n"
                  "  sc: {type: sling, from: {body: crane.hook_b, vertex: eye}, to: {body: "
                  "box, vertex: a_fwd_sb}, length: 7 m, ea: 2e8 N, mbl: 4 MN}\n"
                  "  sd: {type: sling, from: {body: crane.hook_b, vertex: eye}, to: {body: "
                  "box, vertex: a_aft_sb}, length: 7 m, ea: 2e8 N, mbl: 4 MN}\n",
                  true, 0.0});
  return ways;
}

class HookLoadWays : public ::testing::TestWithParam<int> {};

TEST_P(HookLoadWays, EveryCheckAndLabelReadsTheWeightBelowTheHook) {
  const Way way = Ways()[static_cast<size_t>(GetParam())];
  SCOPED_TRACE(way.name);
  std::string text = Scene(way.rigging, way.two_hooks);
  if (way.rigging.empty()) {
    // The load hangs in the hook's eye (no rigging at all).
    const std::string from = "    parent: vessel\n    offset: [19 m, 3 m, 2 m]\n";
    text.replace(text.find(from), from.size(),
                 "    parent: crane.hook\n    at: eye\n    vertex: top\n    joint: pinned\n");
  }
  TempFolder dir;
  const std::string path = (dir.path() / "scene.yaml").string();
  std::ofstream(path) << text;
  Diagnostics diag;
  std::optional<SceneModel> compiled = CompileScene(path, {}, diag);
  ASSERT_TRUE(compiled) << diag.Format();
  const SceneModel& m = *compiled;
  StaticPlan plan(m);
  const std::vector<StepResult> steps = plan.Run(0);
  ASSERT_EQ(steps.size(), 1u);
  const StepResult& step = steps[0];
  ASSERT_TRUE(step.statics.converged) << step.statics.failure;

  const double below_kg = 70.6e3 + way.rigging_kg;
  const int hook_a = m.FindBody("crane.hook");
  const int hook_b = m.FindBody("crane.hook_b");
  const SceneState state = StateOf(step.statics);
  const std::vector<RopePath> paths = ActiveRopePaths(m, Kinematics(m), state);
  const Eigen::Vector3d up = -GravityInVessel(m).normalized();
  const double load_a = HookLoadOf(m, state, paths, hook_a, up).load_kg;
  const double load_b = HookLoadOf(m, state, paths, hook_b, up).load_kg;
  // What hangs below the hooks, by the equilibrium of everything below them.
  EXPECT_NEAR(load_a + load_b, below_kg, 1e-6 * below_kg);
  if (way.two_hooks) {
    // Two hooks at the box's ends, the box's COG between them (heel and trim tilt it a little).
    EXPECT_NEAR(load_a, 0.5 * below_kg, 0.05 * below_kg);
    EXPECT_NEAR(load_b, 0.5 * below_kg, 0.05 * below_kg);
  } else {
    EXPECT_NEAR(load_b, 0.0, 1e-6 * below_kg);  // the idle hook hangs on its own tackle
  }

  // Every check of a hook reads that load; the chart allows 52.5 t, so each loaded hook fails.
  int charts = 0, hook_swls = 0;
  for (const CheckResult& c : step.checks) {
    const bool a = c.subject == "crane.hook";
    const bool b = c.subject == "crane.hook_b";
    if (!a && !b) continue;
    const int lift = LiftOfBody(step.lifts, a ? hook_a : hook_b);
    ASSERT_GE(lift, 0);
    const double expected =
        (a ? load_a : load_b) * step.lifts[static_cast<size_t>(lift)].contingency_ratio;
    if (c.kind == "load_chart") {
      ++charts;
      EXPECT_NEAR(c.value, expected, 1e-9 * below_kg) << c.text;
      EXPECT_EQ(c.ok, expected <= 52.5e3) << c.text;
    }
    if (c.kind == "rigging_swl") {
      ++hook_swls;
      EXPECT_NEAR(c.value, expected, 1e-9 * below_kg) << c.text;
    }
  }
  EXPECT_EQ(charts, 2);
  EXPECT_EQ(hook_swls, 2);
  // One hook carries 70.6 t against a chart of 52.5 t: NO-GO; two share it, 35 t each: GO.
  bool any_chart_fails = false;
  for (const CheckResult& c : step.checks) any_chart_fails |= c.kind == "load_chart" && !c.ok;
  EXPECT_EQ(any_chart_fails, !way.two_hooks);

  // The report's hook loads and the snapshot's labels are the same numbers.
  EXPECT_DOUBLE_EQ(StaticHookLoad(m, step.statics, hook_a), load_a);
  EXPECT_DOUBLE_EQ(StaticHookLoad(m, step.statics, hook_b), load_b);
  const RenderState render = MakeRenderState(m, step.statics, "t");
  ASSERT_FALSE(render.lines.empty());
  EXPECT_EQ(render.lines[0],
            "Hook loads: hook " + FormatMass(load_a) + ", hook_b " + FormatMass(load_b));
}

// A charted hook hung below a block that is rigging, not from its crane's tackle, would read no
// load and pass its chart: the scene is refused where the chart is written.
TEST(HookLoad, AChartedHookThatTheCraneDoesNotCarryIsRefused) {
  std::string text = Scene(
      "rigging:\n  swivel: {type: shackle, parent: vessel, offset: [20 m, 3 m, 13.5 m], joint: "
      "free, mass: 1 t, shape: {box: [0.5 m, 0.5 m, 1 m]}, vertices: {top: [0 m, 0 m, 0.5 m], "
      "bottom: [0 m, 0 m, -0.5 m]}}\n" +
          FourSlings("crane.hook", std::vector<std::string>(4, "eye"), 6),
      false);
  const auto edit = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  edit("{thimble: block, on: hook}", "{thimble: top, on: swivel}");
  edit(
      "        parent: vessel\n        offset: [20 m, 3 m, 12 m]\n",
      "        parent: swivel\n        at: bottom\n        vertex: block\n        joint: pinned\n");
  TempFolder dir;
  const std::string path = (dir.path() / "scene.yaml").string();
  std::ofstream(path) << text;
  Diagnostics diag;
  EXPECT_FALSE(CompileScene(path, {}, diag));
  const std::string message = diag.Format();
  EXPECT_NE(message.find("load chart 'crane.hook': expected a hook that hangs from its crane (a "
                         "crane rope over a crane part, or a coupling to one), found none: the "
                         "chart would read no load"),
            std::string::npos)
      << message;
}

std::string WayName(const ::testing::TestParamInfo<int>& info) {
  const char* names[] = {"Eye",         "Grommet",    "Shackle", "MasterLink",
                         "SpreaderBar", "PinnedLoad", "TwoHooks"};
  return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(EveryWayToAHook, HookLoadWays, ::testing::Range(0, 7), WayName);

}  // namespace
}  // namespace liftplan
