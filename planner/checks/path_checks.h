// Every check along the whole move of a plan step, not only at its end.
//
// Parametrisation. A step moves the controller references (and the tuggers' set tensions) from
// their values at the end of the step before to the step's own, all together and linear in one
// ramp parameter s from 0 to 1. Time into the step is t = s * T, where T is the move's duration
// (the step's duration less its wait: how long the slowest actuator takes at its speed limit).
// The step's attachments and support planes hold from its start. At each s the quasi-static
// equilibrium is solved, warm-started from the sub-step before; the step's end (s = 1) is the
// step's own equilibrium, exactly as the step reports it.
//
// Sub-steps. Between two solved sub-steps, no point of a body moves further than
// D = max over hanging bodies (|dp| + |dtheta| r_max) + max over crane parts (the same), where
// dp is the move of the body's origin, dtheta the angle it turns through and r_max the largest
// distance of its shape from its origin. Two bodies' distance changes by at most D between the
// sub-steps. The sub-step is halved until D is at most the clearance margin (0.5 m when the
// margin is 0), and grows again (x1.5) while D stays below half of it: no clash thinner than the
// margin can pass between two sub-steps that both meet it, since in between the distance is at
// least (d0 + d1 - D) / 2 >= margin / 2. Where that bound falls below the margin while both
// ends meet it (a clearance gets close), the sub-step is halved again until the bound clears
// the margin or D is below max(1 cm, margin / 100): the worst instant is then found to within
// half of that. A sub-step whose equilibrium does not converge is halved too, down to 1/1024
// of the move; there the path is taken up again up to 1/16 of the move further on (the bound D
// between the two solved sub-steps still holds), and beyond that the move fails as a check of
// kind `move`.
//
// Each check's worst instant (its time, value and, for clearance, the body it comes nearest)
// is kept: the smallest clearance, the highest utilisation, the least tension of a slack check,
// the least margin to an actuator's range; a failing instant is worse than any passing one.
#pragma once

#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/statics/statics.h"
#include "planner/checks/checks.h"
#include "planner/checks/lifts.h"

namespace liftplan {

// Where a move starts and where it is going.
struct MoveInputs {
  const StaticsResult* start = nullptr;  // the equilibrium at the end of the step before
  Configuration start_config;
  std::vector<double> start_constraint_forces;
  Configuration end_config;                     // the step's equilibrium
  std::vector<StaticsTarget> previous_targets;  // in force before the step
  std::vector<StaticsTarget> targets;           // in force at the end of the step
  std::vector<double> previous_tugger_tension;  // per rope
  std::vector<double> tugger_tension;
  std::vector<bool> rope_active;       // the step's
  std::vector<double> support_height;  // the step's
  double move_duration = 0.0;          // s
};

// One solved instant of a move: its time into the move (s) and every rope's line tension (N, one
// part; NaN while the rope is not in the lift).
struct MoveSample {
  double time = 0.0;
  std::vector<double> line_tension;
  // With MoveChecker::RecordStates: the instant's equilibrium and every check at it (the end's
  // are the step's own). Empty otherwise.
  StaticsResult statics;
  std::vector<CheckResult> checks;
};

// Largest distance of a body's shape from its origin, m (0: no shape).
double ShapeReach(const Shape& shape);

// The bound D above between two sets of poses.
double MoveBound(const SceneModel& model, const std::vector<double>& reach,
                 const std::vector<Pose>& from, const std::vector<Pose>& to);

// How bad an instant of a check is, for keeping the worst: failing above passing, then the
// kind's measure (smaller clearance, larger utilisation, ...).
double Severity(const CheckResult& check);

class MoveChecker {
 public:
  MoveChecker(const SceneModel& model, const StaticsSolver& solver, const StepChecker& checker);

  // Solves the move's path and folds every sub-step's checks into `checks` (the step's checks at
  // its end, `end`): each gets along_move and its worst instant, and fails when that instant
  // fails. Returns the number of instants checked, the end included. `path`, when given,
  // receives every solved instant from the start (0 s) to the end, in order.
  int Check(const MoveInputs& in, const StaticsResult& end, const std::vector<LiftBasis>& lifts,
            std::vector<CheckResult>& checks, std::vector<MoveSample>* path = nullptr) const;
  // Makes `path` keep each instant's whole equilibrium and checks (MoveSample), for a window
  // that plays the move; off by default (a few kB per instant).
  void RecordStates(bool on) { record_states_ = on; }

 private:
  const SceneModel& model_;
  const StaticsSolver& solver_;
  const StepChecker& checker_;
  std::vector<double> reach_;  // per body
  bool record_states_ = false;
};

}  // namespace liftplan
