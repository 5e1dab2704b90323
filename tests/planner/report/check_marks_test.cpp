// One marking of what fails a check, for the report's views, the sweep report and the window.
#include "planner/report/check_marks.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/test_support.h"

namespace liftplan {
namespace {

TEST(MarkFailedChecks, MarksTheSubjectAndAClearancesPartnerOfFailedChecksOnly) {
  const SceneModel m = Compile(std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml");
  ASSERT_FALSE(m.bodies.empty());
  RenderState state;
  state.body_highlight.assign(m.bodies.size(), false);
  state.rope_highlight.assign(m.ropes.size(), false);
  CheckResult clearance;
  clearance.kind = "clearance";
  clearance.subject = "payload";
  clearance.other = "crane.column";
  clearance.ok = false;
  CheckResult rope;
  rope.kind = "rope_mbl";
  rope.subject = "crane.hoist";
  rope.ok = false;
  CheckResult passed;
  passed.kind = "load_tilt";
  passed.subject = "crane.jib";  // not a real pairing: a check that passed marks nothing
  passed.ok = true;
  MarkFailedChecks(m, {clearance, rope, passed}, state);
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const bool marked = m.bodies[b].name == "payload" || m.bodies[b].name == "crane.column";
    EXPECT_EQ(state.body_highlight[b], marked) << m.bodies[b].name;
  }
  ASSERT_EQ(m.ropes.size(), 1u);
  EXPECT_TRUE(state.rope_highlight[0]);
}

}  // namespace
}  // namespace liftplan
