// Time-domain results of a step beyond its final state: what a lifting analysis in waves reports
// (DNV-RP-H103 4, DNV-ST-N001 16): the hook loads' extremes and dynamic amplification, slack and
// snap events of every line, the motion of hooks, loads and crane tips in earth axes, the load's
// swing, the actuators' peak loads and, in a sea state, the most probable maxima.
//
// Definitions.
// - Hook load: the pull of the ropes that end at the hook (line tension x the parts of their last
//   span), N, the hook's own weight included. Static: the same of the step's statics equilibrium
//   (calm water). DAF = sample maximum / static; DAF (MPM) = most probable maximum / static.
// - Earth axes: the vessel's mean axes (compile/scene_model.h MotionSeries): a point p of the
//   vessel frame is at o(t) + R(t) p, with the motion as the world takes it (its spline,
//   SceneWorld::VesselMotion; none: the vessel frame itself). Heave: z there; its statistics
//   about the step's mean; amplitude: (max - min) / 2.
// - Crane tip: the sheave a hook's rope runs over last before the hook.
// - Residual heave of a hook or load: its earth height less its planned height, z_A + s (z_B -
//   z_A) along the step's ramp s from the last step's statics equilibrium (A) to this step's (B):
//   what the waves (and a heave compensator's shortfall) leave of the plan.
// - Target deck point: the point a heave compensator holds to (`reference: {target, point}`);
//   its motion entry, named "CONTROLLER.deck_point", is its earth height (the target's origin
//   height plus the point's height on it plus its heave, HeaveCompensation::reference_heave).
// - Relative heave of a hook or load held to a target: its residual heave less the deck point's
//   heave, what is left of the planned height above the moving deck (whether the compensator is
//   active or not: `active: false` gives the uncompensated case).
// - Swing: the horizontal offset (vessel axes) of a hook or load from the crane tip its rope runs
//   from, less its mean over the step; the largest magnitude, m.
// - Extremes (max, min of hook loads, slack spans) are taken at every time step; mean, standard
//   deviation, zero up-crossings and the MPM (engine/waves/statistics.h) from samples every
//   kStatisticsSampleSec of simulated time (or every step when that is longer).
// - Slack: a span of time steps at which a rope's line tension is exactly 0 while it is active
//   (statistics.h SlackEvent); a snap: the largest tension after it, before the next slack span or
//   the step's end.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/control/heave_compensator.h"
#include "engine/waves/statistics.h"
#include "planner/run/static_plan.h"

namespace liftplan {

class SceneWorld;
class JsonWriter;

inline constexpr double kStatisticsSampleSec = 0.02;

struct HookLoadResult {
  int hook = -1;
  double static_load = 0.0;  // N
  double max = 0.0, min = 0.0;
  SeriesStatistics stats;  // of the samples
  double daf = 0.0;        // max / static
  double daf_mpm = 0.0;    // stats.mpm / static
};

struct MotionResult {
  std::string name;              // a hook or load's name, or "BODY.SHEAVE" for a crane tip
  SeriesStatistics heave;        // earth z, m
  double heave_amplitude = 0.0;  // (max - min) / 2, m
  double swing = -1.0;           // m; -1: not a hanging body with a tip
  // Crane tips: the largest magnitude of what the vessel's motion adds to the tip's earth height
  // (TipWaveHeave), m; the plan's own moves of the tip are not in it.
  double tip_wave_heave = 0.0;
  // Hooks and loads: the earth height less the planned one (residual heave), m.
  double residual_sigma = 0.0, residual_max = 0.0;  // standard deviation; largest magnitude
  bool has_residual = false;
  // Hooks and loads held to a target deck point: the residual heave relative to it, m.
  std::string relative_to;      // the controller; empty: none
  std::string relative_target;  // its target vessel
  double relative_sigma = 0.0, relative_max = 0.0, relative_amplitude = 0.0;
};

struct SlackResult {
  int rope = -1;
  SlackEvent event;
};

struct ActuatorPeak {
  int actuator = -1;
  double max_abs_load = 0.0;  // N or N*m, the largest magnitude over the step
};

// A span of time in which a heave compensator's limits held its actuator back.
struct CompensationSaturation {
  std::string controller;
  SaturationSpan span;  // times in s of the run; shortfall in the actuator's units
};

struct StepDynamics {
  double duration = 0.0;  // s, of the step
  std::vector<HookLoadResult> hooks;
  std::vector<MotionResult> motions;  // hooks, loads, crane tips, then target deck points
  std::vector<SlackResult> slack;
  std::vector<ActuatorPeak> actuators;
  std::vector<CompensationSaturation> saturation;
  // The samples behind the statistics (every kStatisticsSampleSec): their times (s of the run),
  // each hook's load (N) in the order of `hooks`, each motion's earth height (m) in the order of
  // `motions`. For the report's plots; not in the JSON.
  std::vector<double> sample_times;
  std::vector<std::vector<double>> hook_load_samples;
  std::vector<std::vector<double>> heave_samples;
};

// A point of the vessel frame in earth axes now: the world's vessel motion (its spline through
// the samples, SceneWorld::VesselMotion).
Eigen::Vector3d EarthPoint(const SceneWorld& world, const Eigen::Vector3d& p_V);

// The hook a body hangs from through its primary couplings (itself for a hook), or -1.
int HookAbove(const SceneModel& model, int body);

// The sheave the rope that ends at `hook` runs over last (its crane tip): false when none.
bool TipOf(const SceneModel& model, int hook, int& body, int& sheave);

// The earth height of a sheave's centre now.
double TipEarthZ(const SceneModel& model, const SceneWorld& world, int body, int sheave);
// What the vessel's motion adds to it: its earth height less its height in the vessel frame (the
// plan moves the tip in the vessel frame; this is the waves' part).
double TipWaveHeave(const SceneModel& model, const SceneWorld& world, int body, int sheave);

// A heave compensator's target deck point heave at t (s of the run), a cubic (Catmull-Rom)
// through its samples;
// 0 for one held to the earth.
double ReferenceHeave(const HeaveCompensation& c, double t);

// Records a step's dynamics from the world, one call per time step.
class DynamicsRecorder {
 public:
  DynamicsRecorder(const SceneModel& model, double time_step);
  // `from`: the last step's statics poses (this step's for the first).
  void Begin(const StepResult& statics, const std::vector<Pose>& from,
             const std::vector<bool>& rope_active, double start_sec);
  // `ramp`: how far the plan's move has been commanded (0 to 1).
  void Record(const SceneWorld& world, double ramp);
  StepDynamics Finish(double end_sec);
  // The last recorded time step's values for the CSV: ",LOAD,...,Z,..." as DynamicsCsvHeader.
  void CsvRow(std::ostream& csv) const;
  void CsvNames(std::ostream& csv) const;

 private:
  struct Tip {
    int hook = -1, rope = -1, body = -1, sheave = -1;
  };

  const SceneModel& m_;
  int sample_every_ = 1;
  long long steps_ = 0;
  double start_ = 0.0;
  std::vector<int> hooks_, loads_;
  std::vector<Tip> tips_;          // per hook with a tip sheave
  std::vector<int> load_tip_;      // per load: index into tips_ of the hook it hangs from, or -1
  std::vector<double> static_;     // per hook
  std::vector<double> max_, min_;  // per hook
  std::vector<std::vector<double>> load_samples_;   // per hook
  std::vector<std::vector<double>> heave_samples_;  // hooks, loads, tips
  std::vector<std::vector<double>> dx_, dy_;        // hooks, loads: offset from their tip
  std::vector<double> heave_max_, heave_min_;
  std::vector<double> tip_wave_max_;  // per tip
  std::vector<bool> active_;
  std::vector<double> times_;  // of the samples
  // Slack spans per rope, found as they happen.
  struct SlackState {
    bool slack = false;  // at the last step
    bool have = false;   // an event not yet pushed
    SlackEvent event;
  };
  std::vector<SlackState> slack_state_;
  std::vector<SlackResult> slack_;
  std::vector<double> actuator_peak_;
  std::vector<double> last_load_, last_z_;
  std::vector<double> z_from_, z_to_;          // hooks, loads: planned heights
  std::vector<std::vector<double>> residual_;  // hooks, loads: samples
  std::vector<double> residual_max_;
  std::vector<int> decks_;                // heave compensators held to a target
  std::vector<int> relative_;             // hooks, loads: such a compensator of theirs, or -1
  std::vector<std::vector<double>> rel_;  // hooks, loads: relative heave samples
  std::vector<double> rel_max_, rel_hi_, rel_lo_, last_rel_;
};

// The CSV columns of a run in a sea state, after the checks: HOOK.load[N] per hook, then
// NAME.earth_z[m] per hook, load and crane tip (earth axes, as above), then with targets
// CONTROLLER.deck_point.earth_z[m] per compensator held to one and NAME.relative_z[m] per hook or
// load so held (its relative heave).
void DynamicsCsvHeader(const SceneModel& model, std::ostream& csv);

// The force of the crane's tackle on `hook`, N: line tension times parts of every crane rope
// (not a sling, grommet or tugger) that ends on it, from line tensions (per rope) and which ropes
// are active; cheap enough for every time step. It carries the hook block too; the checks' hook
// load (engine/statics/hook_load.h) is its vertical part less the block.
double TackleForce(const SceneModel& model, int hook, const std::vector<double>& tension,
                   const std::vector<bool>& active);

// The "dynamics" object of a step in `simulate --json`: {"hooks": {NAME: {"static", "max",
// "min", "mean", "sigma", "daf", and in a sea state "upcrossings", "mpm", "daf_mpm"}}, "motion":
// {NAME: {"heave": {"mean", "sigma", "max", "min", "amplitude", ["mpm"]}, ["residual_heave":
// {"sigma", "max_abs"}], ["relative_heave": {"controller", "target", "sigma", "max_abs",
// "amplitude"}], ["swing"]}},
// "slack_events": [{"rope", "start", "end", "retensioned", "snap_tension", "snap_time"}],
// "saturation": [{"controller", "start", "end", "max_shortfall" (actuator units), "limits":
// ["speed", "acceleration", "power"]}],
// "actuators": {NAME: {"max_load"}}}. Times in s of the run.
void StepDynamicsJson(const SceneModel& model, const StepDynamics& d, JsonWriter& w);

// One line of text per step: the hook loads' DAF, slack events, heave amplitudes and swing.
std::string StepDynamicsText(const SceneModel& model, const StepDynamics& d);

}  // namespace liftplan
