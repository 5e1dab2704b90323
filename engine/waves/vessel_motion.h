// The vessel's six-DOF motion in a sea state, from its displacement RAOs: the time series the
// prescribed-motion path of the time domain takes (compile/scene_model.h, MotionSeries).
#pragma once

#include "engine/compile/scene_model.h"
#include "engine/waves/rao.h"
#include "engine/waves/sea_state.h"

namespace liftplan {

// Samples surge, sway, heave of the vessel origin and roll, pitch, yaw from the RAOs (taken
// about table.reference) of every wave component, at a step of at most max_dt. The RAOs give
// the motion of the reference point r; the origin, at -r from it, moves by r + xi - R r, where
// R is the rotation of the sampled roll, pitch and yaw (z-y-x, as the motion file).
MotionSeries VesselMotion(const RaoTable& table, const WaveRecord& record, double max_dt);

}  // namespace liftplan
