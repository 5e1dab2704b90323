// Displacement RAOs of a box-shaped hull from its hydrostatics: a simplified method for
// planning studies and demonstrations, not a substitute for a BEM analysis (WAMIT, HydroD,
// Nemoh...), whose `.4` tables real work should import (waves/rao.h).
//
// Method, for a box L x B x T (draft) in deep water, wave number k = w^2 / g, heading b (the
// direction the waves travel toward, from +x toward +y; waves/sea_state.h):
// - Excitation: the Froude-Krylov pressure of the undisturbed wave over the waterplane, with the
//   Smith correction e^(-k T) for the draft: F3 = rho g e^(-kT) integral(eta dA),
//   F4 = rho g e^(-kT) integral(y eta dA), F5 = -rho g e^(-kT) integral(x eta dA), in closed form
//   for the box (sinc functions of k L cos b / 2 and k B sin b / 2). Diffraction is neglected.
// - Heave, roll, pitch: each one DOF oscillator, H = F / C / (1 - (w / wn)^2 + 2 i z w / wn),
//   with the hydrostatic stiffness C (rho g L B; m g GM_T; m g GM_L), the mass or inertia plus
//   a constant added mass (heave: rho pi B^2 L / 8, a half circle per strip; roll 20 % of the
//   dry inertia; pitch: the heave strips' added mass times L^2 / 12), and the stated damping
//   ratios (default 0.15 heave, 0.10 roll, 0.15 pitch: radiation plus viscous, typical of
//   barges). GM_T = KB + BM - KG with KB = T / 2, BM = B^2 / (12 T); GM_L likewise with L.
// - Surge and sway follow the water particles at mid-draft, projected on the hull axes and
//   averaged over the waterplane like the heave force (the long-wave limit, no hull dynamics);
//   yaw is zero.
// In long waves heave tends to 1 and roll and pitch to the wave slope; at a natural period the
// response peaks at about 1 / (2 z) times the excitation there.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/waves/rao.h"

namespace liftplan {

struct BoxBarge {
  double length = 0.0, beam = 0.0, draft = 0.0;  // m
  double kg = 0.0;                               // centre of gravity above the keel, m
  double roll_gyradius = 0.0;                    // m, about the COG; 0: 0.35 B
  double pitch_gyradius = 0.0;                   // m; 0: 0.25 L
  double heave_damping = 0.15, roll_damping = 0.10, pitch_damping = 0.15;  // of critical
  double water_density = 1025.0;                                           // kg/m^3
  // The point the RAOs are given about: the centre of the waterplane, vessel frame, m.
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
};

// The box's natural periods of heave, roll and pitch (s), as the method above takes them.
Eigen::Vector3d BoxBargeNaturalPeriods(const BoxBarge& barge);

// The RAO table at the given periods (s) and headings (rad).
RaoTable BoxBargeRaos(const BoxBarge& barge, const std::vector<double>& periods,
                      const std::vector<double>& headings);

}  // namespace liftplan
