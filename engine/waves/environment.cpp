#include "engine/waves/environment.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "engine/base/numbers.h"
#include "engine/model/kinematics.h"
#include "engine/waves/box_barge.h"

namespace liftplan {
namespace {

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Periods 1 s to 40 s by 0.25 s, headings 0 to 180 deg by 15 deg (mirrored port to starboard).
RaoTable BargeTable(const BoxBarge& b) {
  std::vector<double> periods, headings;
  for (int i = 0; i <= 156; ++i) periods.push_back(1.0 + 0.25 * i);
  for (int i = 0; i <= 12; ++i) headings.push_back(i * 15.0 * kPi / 180.0);
  RaoTable t = BoxBargeRaos(b, periods, headings);
  t.file = "box_barge";
  t.reference = b.reference;
  return t;
}

RaoTable BoxBargeTable(const SceneModel& model) {
  const Environment& e = model.environment;
  const Vessel& v = model.vessel;
  BoxBarge b;
  b.length = v.hull_size.x();
  b.beam = v.hull_size.y();
  b.draft = -(v.hull_center.z() - 0.5 * v.hull_size.z());
  b.kg = e.kg;
  b.roll_gyradius = e.roll_gyradius;
  b.pitch_gyradius = e.pitch_gyradius;
  b.heave_damping = e.heave_damping;
  b.roll_damping = e.roll_damping;
  b.pitch_damping = e.pitch_damping;
  b.reference = e.reference;
  return BargeTable(b);
}

BoxBarge TargetBarge(const TargetVessel& v) {
  BoxBarge b;
  b.length = v.hull_size.x();
  b.beam = v.hull_size.y();
  b.draft = -(v.hull_center.z() - 0.5 * v.hull_size.z());
  b.kg = v.kg;
  b.roll_gyradius = v.roll_gyradius;
  b.pitch_gyradius = v.pitch_gyradius;
  b.heave_damping = v.heave_damping;
  b.roll_damping = v.roll_damping;
  b.pitch_damping = v.pitch_damping;
  b.reference = Eigen::Vector3d(v.hull_center.x(), v.hull_center.y(), 0.0);
  return b;
}

bool Stable(const BoxBarge& b, const SourceLoc& loc, const std::string& what, Diagnostics& diag) {
  const double gm_t = 0.5 * b.draft + b.beam * b.beam / (12.0 * b.draft) - b.kg;
  if (gm_t > 0.0) return true;
  diag.Error(loc, what + ": kg: the box barge (beam " + Fixed(b.beam, 1) + " m, draft " +
                      Fixed(b.draft, 2) +
                      " m) has a metacentric height GM = KB + BM - KG = " + Fixed(gm_t, 2) +
                      " m with kg " + Fixed(b.kg, 2) + " m: expected a stable hull (GM > 0)");
  return false;
}

bool BoxBargeStable(const SceneModel& model, Diagnostics& diag) {
  const Environment& e = model.environment;
  const Vessel& v = model.vessel;
  BoxBarge b;
  b.beam = v.hull_size.y();
  b.draft = -(v.hull_center.z() - 0.5 * v.hull_size.z());
  b.kg = e.kg;
  return Stable(b, e.rao_loc, "environment: rao", diag);
}

// The 0.5 (1 - cos(pi t / T_b)) build-up of a series sampled at t_k = k dt.
double BuildUp(const Environment& e, double t) {
  return t < e.build_up ? 0.5 * (1.0 - std::cos(kPi * t / e.build_up)) : 1.0;
}

// An RAO table from its file (`kind` kWamit4 or kCsv), about `reference`.
bool ReadRaoTableFile(RaoSource kind, const std::string& file, double ulen,
                      const Eigen::Vector3d& reference, RaoTable& table, Diagnostics& diag) {
  const bool read = kind == RaoSource::kWamit4 ? ReadWamit4(file, ulen, table, diag)
                                               : ReadRaoCsv(file, table, diag);
  table.reference = reference;
  return read;
}

// Refuses a table whose periods do not bracket the environment's governing period, or that does
// not cover `heading` (the waves' heading relative to the vessel's bow; every heading a
// short-crested sea spreads over).
void CheckCoverage(const RaoTable& table, const Environment& e, double heading, Diagnostics& diag) {
  const double tp = e.GoverningPeriod();
  if (tp < table.periods.front() || tp > table.periods.back()) {
    diag.Error(e.waves_loc, "environment: waves: the period " + Fixed(tp, 2) +
                                " s lies outside the RAO table's periods (" +
                                Fixed(table.periods.front(), 2) + " s to " +
                                Fixed(table.periods.back(), 2) + " s of " + table.file + ")");
  }
  bool covered = table.CoversHeading(heading);
  if (e.spreading > 0.0) {
    for (int d = -180; d <= 180 && covered; ++d) {
      covered = table.CoversHeading(heading + d * kPi / 180.0);
    }
  }
  if (!covered) {
    diag.Error(
        e.waves_loc,
        "environment: waves: the RAO table " + table.file + " does not cover the heading " +
            Fixed(heading * 180.0 / kPi, 1) + " deg" +
            (e.spreading > 0.0 ? " and every heading a short-crested sea spreads over" : "") +
            " (it holds " + Fixed(table.headings.front() * 180.0 / kPi, 1) + " to " +
            Fixed(table.headings.back() * 180.0 / kPi, 1) + " deg)");
  }
}

// A target vessel's RAO table: its file, or the box barge of its hull.
bool TargetRaos(const SceneModel& model, const TargetVessel& v, RaoTable& table,
                Diagnostics& diag) {
  const size_t errors = diag.errors().size();
  if (v.rao == RaoSource::kBoxBarge) {
    const BoxBarge b = TargetBarge(v);
    if (!Stable(b, v.rao_loc, "environment: target '" + v.name + "': rao", diag)) return false;
    table = BargeTable(b);
    return true;  // its periods and headings cover every sea
  }
  if (!ReadRaoTableFile(v.rao, v.rao_file, v.ulen, v.reference, table, diag)) return false;
  CheckCoverage(table, model.environment, model.environment.heading - v.heading, diag);
  return diag.errors().size() == errors;
}

}  // namespace

bool TargetPointHeave(const SceneModel& model, int target, const Eigen::Vector3d& point,
                      double max_dt, SampledSeries& out, Diagnostics& diag) {
  const Environment& e = model.environment;
  const TargetVessel& v = e.targets[static_cast<size_t>(target)];
  RaoTable table;
  if (!TargetRaos(model, v, table, diag)) return false;
  // The RAOs are relative to the elevation at their reference point (the box barge's
  // waterplane centre, a file's `reference`): the waves are seen from there, in its axes.
  const double c = std::cos(v.heading), s = std::sin(v.heading);
  const Eigen::Vector3d& r = table.reference;
  const double x = v.at.x() + c * r.x() - s * r.y(), y = v.at.y() + s * r.x() + c * r.y();
  const MotionSeries m =
      VesselMotion(table, SeenFrom(EnvironmentWaves(e), x, y, v.heading), max_dt);
  out.dt = m.time.size() > 1 ? m.time[1] - m.time[0] : max_dt;
  out.values.resize(m.time.size());
  for (size_t k = 0; k < m.time.size(); ++k) {
    const std::array<double, 6>& q = m.q[k];
    // The target's yaw about the crane vessel's z does not change heights: its own frame will do.
    const Eigen::Vector3d p =
        Eigen::Vector3d(q[0], q[1], q[2]) + RotationZYX(Eigen::Vector3d(q[3], q[4], q[5])) * point;
    out.values[k] = BuildUp(e, m.time[k]) * (p.z() - point.z());
  }
  return true;
}

bool EnvironmentRaos(const SceneModel& model, RaoTable& table, Diagnostics& diag) {
  const Environment& e = model.environment;
  const size_t errors = diag.errors().size();
  if (e.rao == RaoSource::kBoxBarge) {
    if (!BoxBargeStable(model, diag)) return false;
    table = BoxBargeTable(model);
  } else if (!ReadRaoTableFile(e.rao, e.rao_file, e.ulen, e.reference, table, diag)) {
    return false;
  }
  CheckCoverage(table, e, e.heading, diag);
  return diag.errors().size() == errors;
}

void CheckEnvironment(const SceneModel& model, Diagnostics& diag) {
  if (!model.environment.present) return;
  RaoTable table;
  EnvironmentRaos(model, table, diag);
  for (const TargetVessel& v : model.environment.targets) {
    RaoTable target;
    TargetRaos(model, v, target, diag);
  }
}

WaveRecord EnvironmentWaves(const Environment& e) {
  if (e.waves == Environment::Waves::kRegular) {
    return Regular(RegularWave{e.height, e.period, e.heading}, e.duration);
  }
  IrregularSea sea;
  sea.spectrum.hs = e.hs;
  sea.spectrum.tp = e.tp;
  sea.spectrum.gamma = e.gamma;
  sea.heading = e.heading;
  sea.spreading = e.spreading;
  return Irregular(sea, e.duration, e.seed);
}

MotionSeries EnvironmentMotion(const SceneModel& model, const RaoTable& table, double max_dt) {
  const Environment& e = model.environment;
  // The RAOs' phases are relative to the wave at the point they are given about (the box
  // barge's waterplane centre, a file's `reference`), so the waves are seen from there.
  const Eigen::Vector3d& r = table.reference;
  MotionSeries m = VesselMotion(table, SeenFrom(EnvironmentWaves(e), r.x(), r.y(), 0.0), max_dt);
  for (size_t k = 0; k < m.time.size() && m.time[k] < e.build_up; ++k) {
    const double ramp = BuildUp(e, m.time[k]);
    for (double& q : m.q[k]) q *= ramp;
  }
  m.file = e.waves == Environment::Waves::kRegular
               ? "regular wave H " + Fixed(e.height, 2) + " m, T " + Fixed(e.period, 2) + " s"
               : "JONSWAP Hs " + Fixed(e.hs, 2) + " m, Tp " + Fixed(e.tp, 2) + " s, seed " +
                     std::to_string(e.seed);
  return m;
}

bool WithEnvironmentMotion(const SceneModel& model, double max_dt, SceneModel& out,
                           Diagnostics& diag) {
  out = model;
  if (!model.environment.present) return true;
  RaoTable table;
  if (!EnvironmentRaos(model, table, diag)) return false;
  out.vessel.motion = EnvironmentMotion(model, table, max_dt);
  out.vessel.has_motion = true;
  for (HeaveCompensation& c : out.heave_compensators) {
    if (c.target < 0) continue;
    SampledSeries heave;
    if (!TargetPointHeave(model, c.target, c.target_point, max_dt, heave, diag)) return false;
    c.reference_dt = heave.dt;
    c.reference_heave = std::move(heave.values);
  }
  return true;
}

}  // namespace liftplan
