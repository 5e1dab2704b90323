// The plan run in time, one time step after the other: the stepper of `liftplan simulate`.
// SimulatePlan (simulate.h) is a SimulatePlayer advanced until the plan ends; the window
// (planner/gui) advances one as far as a frame's time goes, and shows its state between.
// Method, phases and checks are simulate.h's: the statics of each step, its move, its wait and
// its settling, the StepChecker at every time step. The state after N time steps does not depend
// on how they were split into calls of Advance.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/statics/scene_state.h"
#include "planner/base/outcome.h"
#include "planner/checks/checks.h"
#include "planner/run/simulate.h"

namespace liftplan {

class SimulatePlayer {
 public:
  enum class Phase { kMove, kWait, kSettle, kDone };

  // Checks the options and puts the world at the first step's statics equilibrium, at rest
  // (t = 0), as SimulatePlan does; CSV rows go to `csv` (may be null), its header at once;
  // errors and failed checks go through `outcome` (outcome.h), which must outlive the player. A
  // failure here leaves the player finished() with code() saying why.
  SimulatePlayer(const SceneModel& model, const SimulateOptions& options, std::ostream* csv,
                 Outcome& outcome);
  // The same with an Outcome of the player's own that writes to `err` (which must outlive it).
  SimulatePlayer(const SceneModel& model, const SimulateOptions& options, std::ostream* csv,
                 std::ostream& err);
  ~SimulatePlayer();
  SimulatePlayer(const SimulatePlayer&) = delete;
  SimulatePlayer& operator=(const SimulatePlayer&) = delete;

  // Runs up to `n` time steps (the statics of the next plan step is solved when its first time
  // step is due). Returns how many ran: fewer once the plan has ended or stopped on an error.
  int64_t Advance(int64_t n);

  // True once the plan has ended (every step run, code() 0 or 1 for failed checks) or stopped
  // (code() 1, 2 or 3 as SimulatePlan returns, the message through the outcome).
  bool finished() const;
  int code() const;  // kExitOk until finished; then the outcome's exit code

  // The model the world runs: the scene's, or with a sea state the one with its motion.
  const SceneModel& model() const;
  double time_sec() const;     // simulated, s
  int64_t time_steps() const;  // time steps run
  double dt_sec() const;
  // The plan step and the phase of the last time step run (step 0, kMove before the first);
  // kDone once finished.
  int step_index() const;
  Phase phase() const;
  // The world's state now (SampleWorld, with the running step's ropes active) and the checks
  // at the last time step (the StepChecker with the step's time-domain basis; empty at t = 0).
  SceneState State() const;
  const std::vector<CheckResult>& instant_checks() const;
  // The same checks, each with the worst instant of the running step so far in `worst` (its
  // time s into the step; `along_move` set): what simulate reports for the step when it ends.
  std::vector<CheckResult> checks_so_far() const;
  // The steps done so far, as SimulatePlan returns them.
  const std::vector<SimulatedStep>& steps() const;
  std::vector<SimulatedStep> TakeSteps();

 private:
  struct Impl;
  std::unique_ptr<Outcome> own_outcome_;  // the std::ostream form's; before impl_, which uses it
  std::unique_ptr<Impl> impl_;
};

const char* PhaseName(SimulatePlayer::Phase phase);  // "move", "wait", "settle", "done"

}  // namespace liftplan
