// The scene's environment (compile/scene_model.h Environment) made concrete: its RAO table (read
// from the file, or the box barge's from the hull) and the vessel's motion in its sea state, the
// series the time domain's prescribed-motion path takes.
//
// Build-up. The time domain starts at the statics equilibrium, at rest in the vessel frame; the
// motion is multiplied by 0.5 (1 - cos(pi t / T_b)) for t < T_b (Environment::build_up, one
// period unless the scene says otherwise), as a lifting analysis ramps its waves in, so that the
// start does not kick the load's pendulum with a step in the vessel's acceleration.
#pragma once

#include "engine/compile/diagnostics.h"
#include "engine/compile/scene_model.h"
#include "engine/waves/rao.h"
#include "engine/waves/sea_state.h"
#include "engine/waves/vessel_motion.h"

namespace liftplan {

// The RAO table of the environment; on an error (file:line:col in the RAO file, or where the
// scene wrote the environment) reports it in `diag` and returns false. Refuses a table whose
// periods do not bracket the governing (peak) period, one that does not cover the wave heading
// (every heading for a short-crested sea), and a box barge with no positive metacentric height.
bool EnvironmentRaos(const SceneModel& model, RaoTable& table, Diagnostics& diag);

// What every command runs after compiling: EnvironmentRaos when the scene has an environment.
void CheckEnvironment(const SceneModel& model, Diagnostics& diag);

// The environment's wave record: regular, or JONSWAP from its seed.
WaveRecord EnvironmentWaves(const Environment& environment);

// The vessel's motion over the environment's duration, sampled at a step of at most max_dt,
// with the build-up above.
MotionSeries EnvironmentMotion(const SceneModel& model, const RaoTable& table, double max_dt);

// The heave of a point of a target vessel (environment.targets[target]; the point in its frame)
// over the environment's duration, sampled from t = 0 at a step of at most max_dt, with the
// build-up: the target moves on its RAOs (its file's, about its `reference`, or the box-barge
// RAOs of its hull, waves/box_barge.h, about its waterplane centre) in the environment's waves
// seen from that point, in its axes (SeenFrom: the same components, each one's phase there and
// heading relative to its bow), through VesselMotion; the value is the point's height less its
// height at rest. False (with diag) for an unstable hull, or a file that cannot be read or does
// not cover the sea's governing period or the heading off the target's bow.
bool TargetPointHeave(const SceneModel& model, int target, const Eigen::Vector3d& point,
                      double max_dt, SampledSeries& out, Diagnostics& diag);

// The model with its environment's motion as the vessel's prescribed motion (has_motion set,
// motion.file naming the sea state), for the time domain, and the deck point heave of every
// heave compensator that holds to a target (HeaveCompensation::reference_heave); false (with
// diag) as EnvironmentRaos or TargetPointHeave.
bool WithEnvironmentMotion(const SceneModel& model, double max_dt, SceneModel& out,
                           Diagnostics& diag);

}  // namespace liftplan
