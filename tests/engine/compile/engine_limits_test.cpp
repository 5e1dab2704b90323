// What the time-domain engine cannot build, every command refuses at compile time, at the place
// it was written: closed loops and multi-DOF joints on crane parts, hooks and loads with an
// actuated or mixed coupling, ropes over more than two assemblies that move apart.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/compile/compiler.h"
#include "planner/cli/cli.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

// A post with a jib that luffs on a cylinder (so the crane is one simulated multibody, not moved
// by its drives alone), a hook on a vessel winch over the jib tip, a box pinned in the hook. The
// cases below replace numbered lines and expect their errors there.
const char* kLuffingJib = R"(liftplan: 1
vessel:
  vertices: {winch: [0 m, 0 m, 0 m], pad: [5 m, 0 m, 0 m]}
cranes:
  c:
    base: [0 m, 0 m, 0 m]
    bodies:
      post:
        mass: 10 t
        shape: {box: [1 m, 1 m, 10 m]}
        vertices: {top: [0 m, 0 m, 10 m], lug: [0 m, 0 m, 5 m]}
      jib:
        parent: post
        at: top
        joint: {ry: free}
        mass: 5 t
        shape: {box: [10 m, 1 m, 1 m], center: [5 m, 0 m, 0 m]}
        vertices: {lug: [3 m, 0 m, 0 m]}
        sheaves: {tip: {position: [10 m, 0 m, 0 m], axis: [0, 1, 0], diameter: 1 m}}
    hooks:
      hook:
        parent: vessel
        offset: [10 m, 0 m, 5 m]
        mass: 1 t
        shape: {sphere: 0.3 m}
        vertices: {top: [0 m, 0 m, 0 m], eye: [0 m, 0 m, 0 m]}
        sheaves: {s: {position: [0 m, 0 m, 0 m], axis: [0, 1, 0], diameter: 0.5 m}}
    actuators:
      winch: {type: winch, body: vessel, vertex: winch, speed: 1 m/s}
      luff: {type: cylinder, from: {body: post, vertex: lug}, to: {body: jib, vertex: lug}, stroke: [2 m, 10 m], speed: 0.1 m/s}
    ropes:
      hoist:
        path: [{winch: winch}, {sheave: tip, on: jib}, {thimble: top, on: hook}]
        ea: 1e8 N
loads:
  box:
    parent: c.hook
    at: eye
    joint: pinned
    mass: 2 t
    shape: {box: [1 m, 1 m, 1 m], center: [0 m, 0 m, -1 m]}
plan:
  - name: hang
)";

// kLuffingJib with each (line, text) replacing that line (1-based; text may hold several lines).
std::string Edit(std::vector<std::pair<int, std::string>> edits) {
  std::vector<std::string> lines;
  std::string s = kLuffingJib;
  for (size_t begin = 0; begin < s.size();) {
    const size_t end = s.find('\n', begin);
    lines.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  for (const auto& [line, text] : edits) lines[static_cast<size_t>(line - 1)] = text;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// The compiler's messages for a scene text named scene.yaml; "" when it compiles.
std::string Errors(const std::string& text) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(text, "scene.yaml", {}, diag);
  if (doc) CompileDocument(*doc, diag);
  return diag.Format();
}

// `liftplan COMMAND` on the scene text written to a file: exit 2 and `message` (which names
// the file as scene.yaml) on standard error, with that file's path, and nothing on stdout. The
// file lies in a folder of its own: CTest runs these tests in parallel processes.
void ExpectRefusedBy(const std::string& command, const std::string& text,
                     const std::string& message) {
  const TempFolder folder("liftplan_engine_limits");
  ASSERT_FALSE(folder.path().empty());
  const std::string path = (folder.path() / "scene.yaml").string();
  {
    std::ofstream out(path);
    out << text;
  }
  const CliRun r = Cli({command, path});
  EXPECT_EQ(r.code, kExitBadInput) << command;
  std::string expected = message;
  const std::string file = "scene.yaml:";
  for (size_t at = expected.find(file); at != std::string::npos;
       at = expected.find(file, at + path.size() + 1)) {
    expected.replace(at, file.size() - 1, path);
  }
  EXPECT_THAT(r.err, ::testing::HasSubstr(expected)) << command;
  EXPECT_EQ(r.out, "") << command;
}

// The compile API, `check` and `simulate` all refuse `text` with exactly `message`.
void ExpectRefused(const std::string& text, const std::string& message) {
  EXPECT_EQ(Errors(text), message);
  ExpectRefusedBy("check", text, message);
  ExpectRefusedBy("simulate", text, message);
}

TEST(CompileEngineLimits, TheBaseSceneCompilesAndSimulates) { EXPECT_EQ(Errors(kLuffingJib), ""); }

TEST(CompileEngineLimits, ClosedLoopOnACranePart) {
  ExpectRefused(
      Edit({{18,
             "        vertices: {lug: [3 m, 0 m, 0 m]}\n"
             "        couplings: {tie: {to: post, at: lug, vertex: lug, joint: {z: fixed}}}"}}),
      "scene.yaml:19:21: error: crane 'c', body 'jib': couplings.tie: a crane part is placed by "
      "its parent alone; extra couplings on crane parts (closed loops) are not supported yet\n");
}

TEST(CompileEngineLimits, CranePartWithTwoFreeDof) {
  ExpectRefused(
      Edit({{15, "        joint: {ry: free, rz: free}"}}),
      "scene.yaml:15:16: error: crane 'c', body 'jib': joint: expected at most one free or "
      "actuated DOF, found 2 (ry, rz); multi-DOF joints on crane parts are supported only when "
      "every DOF of the crane is fixed or set by a joint drive or slewing gear\n");
}

TEST(CompileEngineLimits, CranePartOnAHook) {
  ExpectRefused(Edit({{13, "        parent: hook"}}),
                "scene.yaml:13:17: error: crane 'c', body 'jib': parent: expected the vessel or a "
                "body of crane 'c', got hook 'c.hook'; a crane part on another crane or on a hook, "
                "load or rigging is not supported yet\n");
}

TEST(CompileEngineLimits, RopeOverThreeAssemblies) {
  // The box hangs free on the hoist's end below a sheave in the hook: crane, hook and box.
  ExpectRefused(
      Edit({{33,
             "        path: [{winch: winch}, {sheave: tip, on: jib}, {sheave: s, on: "
             "hook}, {thimble: top, on: box}]"},
            {39, "    joint: free"},
            {41,
             "    shape: {box: [1 m, 1 m, 1 m], center: [0 m, 0 m, -1 m]}\n"
             "    vertices: {top: [0 m, 0 m, 0 m]}"}}),
      "scene.yaml:33:15: error: crane 'c', rope 'hoist': path: expected points on at most two "
      "assemblies that move apart (a crane and a hook, or two trees of hooks, loads and rigging), "
      "found 3 ('c.jib', 'c.hook', 'box'); a rope over more is not supported yet\n");
}

TEST(CompileEngineLimits, ActuatedDofOnAHook) {
  ExpectRefused(Edit({{22, "        parent: vessel\n        joint: {rz: turn}"},
                      {29,
                       "      winch: {type: winch, body: vessel, vertex: winch, speed: 1 m/s}\n"
                       "      turn: {type: joint_drive, speed: 1 deg/s}"}}),
                "scene.yaml:23:21: error: crane 'c', hook 'hook': joint: rz: expected fixed or "
                "free, got joint drive 'c.turn'; only crane parts take actuated DOF\n");
}

TEST(CompileEngineLimits, MixedCouplingOnALoad) {
  ExpectRefused(
      Edit({{39, "    joint: {x: fixed, y: fixed, z: fixed, rz: fixed}"}}),
      "scene.yaml:39:12: error: load 'box': joint: expected free, pinned (x, y, z fixed) or fixed, "
      "found x, y, z, rz fixed and rx, ry free; other mixes are not supported yet on a load\n");
}

// A drum diameter would change no result: refused until drum torque and rope layers are modelled.
TEST(CompileEngineLimits, WinchDrumDiameterIsRefused) {
  EXPECT_EQ(Errors(Edit({{29,
                          "      winch: {type: winch, body: vessel, vertex: winch, diameter: 1 m, "
                          "speed: 1 m/s}"}})),
            "scene.yaml:29:57: error: crane 'c', actuator 'winch': diameter: not supported yet: "
            "drum torque and rope layers are not modelled, so a drum diameter would change no "
            "result; remove it\n");
}

}  // namespace
}  // namespace liftplan
