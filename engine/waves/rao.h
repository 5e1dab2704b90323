// Displacement RAOs of a vessel: per wave heading and period, the complex amplitude of surge,
// sway, heave (m per m of wave amplitude), roll, pitch and yaw (rad per m) about a reference
// point, relative to the wave elevation at the vessel origin: a wave eta = A cos(w t) moves DOF
// j by A |H_j| cos(w t + arg H_j) (WAMIT's convention, Re(H A e^(i w t))).
//
// Files:
// - WAMIT's `.4` output: lines `PER BETA I MOD PHA RE IM` (period s, heading deg, DOF 1-6,
//   modulus, phase deg, real and imaginary parts), non-dimensional as WAMIT writes them:
//   rotations times ULEN (the length scale of the WAMIT run, given with the file).
// - CSV: a header `period_s,heading_deg,surge,surge_phase_deg,sway,sway_phase_deg,heave,
//   heave_phase_deg,roll_deg,roll_phase_deg,pitch_deg,pitch_phase_deg,yaw_deg,yaw_phase_deg`
//   (translations in m/m, rotations in deg/m), one row per period and heading.
// Either must give every DOF at every pair of its periods and headings (a full grid).
//
// Interpolation: linear in period and heading, on the modulus and on the phase (the shorter way
// round). Headings outside the table are refused unless the table spans 0 to 180 deg, where the
// vessel is taken as symmetric port to starboard: H(-b) is H(b) with sway, roll and yaw negated.
// Periods beyond the table's are held at its end values; the compiler refuses a sea state whose
// peak period lies outside the table.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "engine/compile/diagnostics.h"

namespace liftplan {

struct RaoTable {
  std::string file;
  std::vector<double> periods;   // s, increasing
  std::vector<double> headings;  // rad, increasing
  // values[dof][h * periods.size() + p]
  std::array<std::vector<std::complex<double>>, 6> values;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  // vessel frame, m

  // Whether the heading (rad) can be evaluated: inside the table's headings, on the full circle,
  // or mirrored for a table of 0 to 180 deg.
  bool CoversHeading(double heading) const;
  std::complex<double> At(int dof, double period, double heading) const;
};

// Reads a WAMIT `.4` file (ulen: WAMIT's length scale, m) or a CSV file. On an error, reports
// `file:line:col` in `diag` and returns false.
bool ReadWamit4(const std::string& path, double ulen, RaoTable& table, Diagnostics& diag);
bool ReadRaoCsv(const std::string& path, RaoTable& table, Diagnostics& diag);
// The same from text already read (`file` names it in messages).
bool ParseWamit4(const std::string& text, const std::string& file, double ulen, RaoTable& table,
                 Diagnostics& diag);
bool ParseRaoCsv(const std::string& text, const std::string& file, RaoTable& table,
                 Diagnostics& diag);

}  // namespace liftplan
