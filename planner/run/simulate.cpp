#include "planner/run/simulate.h"

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "engine/physics/scene_world.h"
#include "planner/run/simulate_player.h"

namespace liftplan {

SceneState SampleWorld(const SceneModel& m, const SceneWorld& world,
                       const std::vector<bool>& rope_active) {
  SceneState s;
  s.time_sec = world.time_sec();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const int bi = static_cast<int>(b);
    s.poses.push_back(world.BodyPose(bi));
    s.couplings.push_back(world.CouplingReaction(bi));
    s.support_reaction.push_back(world.SupportReaction(bi));
  }
  size_t extra = 0;
  for (const Body& b : m.bodies) extra += b.extra.size();
  for (size_t e = 0; e < extra; ++e) {
    s.extra_couplings.push_back(world.ExtraCouplingReaction(static_cast<int>(e)));
  }
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    const int ri = static_cast<int>(r);
    RopeState rs;
    rs.active = r < rope_active.size() ? rope_active[r] : m.ropes[r].initially_active;
    rs.line_tension = world.RopeLineTension(ri);
    rs.length = world.RopeLength(ri);
    rs.unstretched = world.RopeUnstretchedLength(ri);
    rs.slack = world.RopeSlack(ri);
    rs.touched = world.RopeTouched(ri);
    s.ropes.push_back(std::move(rs));
  }
  for (size_t c = 0; c < m.cranes.size(); ++c) {
    s.bases.push_back(world.BaseReaction(static_cast<int>(c)));
  }
  for (size_t a = 0; a < m.actuators.size(); ++a) {
    s.actuator_value.push_back(world.ActuatorValue(static_cast<int>(a)));
    s.actuator_load.push_back(world.ActuatorLoad(static_cast<int>(a)));
  }
  return s;
}

void SimulatePlan(const SceneModel& model, const SimulateOptions& o,
                  std::vector<SimulatedStep>& steps, std::ostream* csv, Outcome& outcome) {
  steps.clear();
  SimulatePlayer player(model, o, csv, outcome);
  while (!player.finished()) player.Advance(std::numeric_limits<int64_t>::max());
  steps = player.TakeSteps();
}

int SimulatePlan(const SceneModel& model, const SimulateOptions& o,
                 std::vector<SimulatedStep>& steps, std::ostream* csv, std::ostream& err) {
  Outcome outcome(err);
  SimulatePlan(model, o, steps, csv, outcome);
  return outcome.ExitCode();
}

}  // namespace liftplan
