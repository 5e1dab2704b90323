// Active heave compensation in `simulate` (compile/scene_model.h HeaveCompensation): each active
// compensator adds to its actuator's planned target (the plan's ramp) the output of a
// HeaveCompensator (engine/control/heave_compensator.h), every time step, from
// - the measured height z: the hook's or load's origin in earth axes (simulate_dynamics.h
//   EarthPoint),
// - the reference: its planned height, z_A + s (z_B - z_A) along the step's ramp s from the last
//   step's statics equilibrium (A) to this step's (B), calm water, so that a lift the plan makes
//   is followed and only the waves' part is taken out; held to a target vessel's deck point
//   (HeaveCompensation::target), plus that point's heave (ReferenceHeave): the hook follows the
//   deck,
// - for the feed-forward, the heave the vessel's motion gives the crane tip (the sheave the hook's
//   rope runs over last; for a load, its hook's): its earth height less its vessel-frame height,
//   so that the tip's planned motion (a luff) is not taken out; held to a target, less the deck
//   point's heave (what the tip moves relative to the deck),
// - the actuator's load for the power limit.
// Its limits: the actuator's speed at the load it holds at the start of the run (its speed table
// read there), its acceleration, and the compensator's max_power. The world then moves the
// actuator toward the sum at its own speed limit as for any target. Saturation spans (when, by
// how much, which limit) go to the step's dynamics.
#pragma once

#include <memory>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/control/heave_compensator.h"
#include "engine/model/kinematics.h"
#include "planner/run/simulate_dynamics.h"

namespace liftplan {

class SceneWorld;

class CompensationRunner {
 public:
  CompensationRunner(const SceneModel& model, const SceneWorld& world);
  bool Drives(int actuator) const;
  // The planned poses the step drives from and to (statics, vessel frame).
  void BeginStep(const std::vector<Pose>& from, const std::vector<Pose>& to);
  // Before a world step: every compensated actuator's target = planned + compensation.
  void Apply(SceneWorld& world, const std::vector<double>& planned, double ramp);
  // The saturation spans that began in [start, end] (s of the run).
  std::vector<CompensationSaturation> Saturation(double start, double end) const;

 private:
  struct Unit {
    const HeaveCompensation* spec = nullptr;
    int tip_body = -1, tip_sheave = -1;
    double z_from = 0.0, z_to = 0.0;
    std::unique_ptr<HeaveCompensator> control;
  };
  const SceneModel& m_;
  std::vector<Unit> units_;
};

}  // namespace liftplan
