#include "engine/waves/environment.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/base/numbers.h"
#include "engine/waves/box_barge.h"

namespace liftplan {
namespace {

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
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
  // Periods 1 s to 40 s by 0.25 s, headings 0 to 180 deg by 15 deg (mirrored port to starboard).
  std::vector<double> periods, headings;
  for (int i = 0; i <= 156; ++i) periods.push_back(1.0 + 0.25 * i);
  for (int i = 0; i <= 12; ++i) headings.push_back(i * 15.0 * kPi / 180.0);
  RaoTable t = BoxBargeRaos(b, periods, headings);
  t.file = "box_barge";
  t.reference = e.reference;
  return t;
}

bool BoxBargeStable(const SceneModel& model, Diagnostics& diag) {
  const Environment& e = model.environment;
  const Vessel& v = model.vessel;
  const double draft = -(v.hull_center.z() - 0.5 * v.hull_size.z());
  const double bm_t = v.hull_size.y() * v.hull_size.y() / (12.0 * draft);
  const double gm_t = 0.5 * draft + bm_t - e.kg;
  if (gm_t > 0.0) return true;
  diag.Error(e.rao_loc, "environment: rao: kg: the box barge (beam " + Fixed(v.hull_size.y(), 1) +
                            " m, draft " + Fixed(draft, 2) +
                            " m) has a metacentric height GM = KB + BM - KG = " + Fixed(gm_t, 2) +
                            " m with kg " + Fixed(e.kg, 2) + " m: expected a stable hull (GM > 0)");
  return false;
}

}  // namespace

bool EnvironmentRaos(const SceneModel& model, RaoTable& table, Diagnostics& diag) {
  const Environment& e = model.environment;
  const size_t errors = diag.errors().size();
  switch (e.rao) {
    case Environment::RaoSource::kWamit4:
      if (!ReadWamit4(e.rao_file, e.ulen, table, diag)) return false;
      break;
    case Environment::RaoSource::kCsv:
      if (!ReadRaoCsv(e.rao_file, table, diag)) return false;
      break;
    case Environment::RaoSource::kBoxBarge:
      if (!BoxBargeStable(model, diag)) return false;
      table = BoxBargeTable(model);
      break;
  }
  if (e.rao != Environment::RaoSource::kBoxBarge) table.reference = e.reference;
  const double tp = e.GoverningPeriod();
  if (tp < table.periods.front() || tp > table.periods.back()) {
    diag.Error(e.waves_loc, "environment: waves: the period " + Fixed(tp, 2) +
                                " s lies outside the RAO table's periods (" +
                                Fixed(table.periods.front(), 2) + " s to " +
                                Fixed(table.periods.back(), 2) + " s of " + table.file + ")");
  }
  bool covered = table.CoversHeading(e.heading);
  if (e.spreading > 0.0) {
    for (int d = -180; d <= 180 && covered; ++d) {
      covered = table.CoversHeading(e.heading + d * kPi / 180.0);
    }
  }
  if (!covered) {
    diag.Error(
        e.waves_loc,
        "environment: waves: the RAO table " + table.file + " does not cover the heading " +
            Fixed(e.heading * 180.0 / kPi, 1) + " deg" +
            (e.spreading > 0.0 ? " and every heading a short-crested sea spreads over" : "") +
            " (it holds " + Fixed(table.headings.front() * 180.0 / kPi, 1) + " to " +
            Fixed(table.headings.back() * 180.0 / kPi, 1) + " deg)");
  }
  return diag.errors().size() == errors;
}

void CheckEnvironment(const SceneModel& model, Diagnostics& diag) {
  if (!model.environment.present) return;
  RaoTable table;
  EnvironmentRaos(model, table, diag);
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
  MotionSeries m = VesselMotion(table, EnvironmentWaves(e), max_dt);
  for (size_t k = 0; k < m.time.size(); ++k) {
    const double t = m.time[k];
    if (!(t < e.build_up)) break;
    const double ramp = 0.5 * (1.0 - std::cos(kPi * t / e.build_up));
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
  return true;
}

}  // namespace liftplan
