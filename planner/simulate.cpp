#include "planner/simulate.h"

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "engine/physics/scene_world.h"
#include "planner/cli.h"
#include "planner/output_files.h"
#include "planner/simulate_player.h"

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

void RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                 Outcome& outcome) {
  // The CSV: opened before the run so that a path that cannot be written fails at once.
  OutputFile csv;
  std::string error;
  if (!options.csv_path.empty() && !csv.Open(options.csv_path, error)) {
    outcome.Error(Fault::kIo, "simulate: --csv " + options.csv_path + ": " + error);
    return;
  }
  std::vector<SimulatedStep> steps;
  SimulatePlan(model, options, steps, options.csv_path.empty() ? nullptr : &csv.stream(), outcome);
  const int code = outcome.ExitCode();
  if (code == kExitBadInput && steps.empty()) return;  // `csv` discards the file
  out << (options.json ? SimulateJson(model, options, steps) : SimulateText(model, options, steps));
  // A check that fails is a result of a complete run: its CSV is written. Any other code, or a
  // run that stopped early, leaves nothing.
  const bool complete = steps.size() == model.plan.size();
  if (code != kExitOk && !(code == kExitCheckFailed && complete)) return;
  if (!options.csv_path.empty() && !csv.Commit(error)) {
    outcome.Error(Fault::kIo, "simulate: --csv " + options.csv_path + ": " + error);
  }
}

int RunSimulate(const SceneModel& model, const SimulateOptions& options, std::ostream& out,
                std::ostream& err) {
  Outcome outcome(err);
  RunSimulate(model, options, out, outcome);
  return outcome.ExitCode();
}

}  // namespace liftplan
