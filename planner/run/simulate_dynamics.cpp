#include "planner/run/simulate_dynamics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "engine/io/format.h"
#include "engine/io/json_writer.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"

namespace liftplan {
namespace {

bool EndsAt(const RopePoint& p, int body) {
  return p.kind == RopePoint::Kind::kThimble && p.body == body;
}

}  // namespace

int HookAbove(const SceneModel& m, int body) {
  for (int b = body, guard = 0; b >= 0 && guard < 1000; ++guard) {
    if (m.bodies[static_cast<size_t>(b)].role == BodyRole::kHook) return b;
    b = m.bodies[static_cast<size_t>(b)].primary.parent;
  }
  return -1;
}

bool TipOf(const SceneModel& m, int hook, int& body, int& sheave) {
  for (const Rope& rope : m.ropes) {
    const std::vector<RopePoint>& path = rope.path;
    if (rope.kind == Rope::Kind::kTugger || path.size() < 2 || !EndsAt(path.back(), hook)) {
      continue;
    }
    const RopePoint& before = path[path.size() - 2];
    if (before.kind != RopePoint::Kind::kSheave) continue;
    body = before.body;
    sheave = before.index;
    return true;
  }
  return false;
}

double TipEarthZ(const SceneModel& m, const SceneWorld& world, int body, int sheave) {
  const Eigen::Vector3d p_V = world.BodyPose(body).Apply(
      m.bodies[static_cast<size_t>(body)].sheaves[static_cast<size_t>(sheave)].p_B);
  return EarthPoint(world, p_V).z();
}

double TipWaveHeave(const SceneModel& m, const SceneWorld& world, int body, int sheave) {
  const Eigen::Vector3d p_V = world.BodyPose(body).Apply(
      m.bodies[static_cast<size_t>(body)].sheaves[static_cast<size_t>(sheave)].p_B);
  return EarthPoint(world, p_V).z() - p_V.z();
}

Eigen::Vector3d EarthPoint(const SceneWorld& world, const Eigen::Vector3d& p_V) {
  const std::array<double, 6> q = world.VesselMotion();
  return Eigen::Vector3d(q[0], q[1], q[2]) + RotationZYX(Eigen::Vector3d(q[3], q[4], q[5])) * p_V;
}

double ReferenceHeave(const HeaveCompensation& c, double t) {
  const std::vector<double>& v = c.reference_heave;
  if (c.target < 0 || v.empty() || !(c.reference_dt > 0.0)) return 0.0;
  const double u = std::max(0.0, t / c.reference_dt);
  const size_t k = static_cast<size_t>(std::floor(u));
  if (k + 1 >= v.size()) return v.back();
  // Cubic Hermite with central-difference slopes (Catmull-Rom): a continuous rate, so that the
  // compensator's derivative and feed-forward lead see no steps at the samples.
  const double f = u - static_cast<double>(k);
  const double p0 = v[k], p1 = v[k + 1];
  const double m0 = 0.5 * (p1 - (k > 0 ? v[k - 1] : p0 - (p1 - p0)));
  const double m1 = 0.5 * ((k + 2 < v.size() ? v[k + 2] : p1 + (p1 - p0)) - p0);
  const double f2 = f * f, f3 = f2 * f;
  return (2 * f3 - 3 * f2 + 1) * p0 + (f3 - 2 * f2 + f) * m0 + (-2 * f3 + 3 * f2) * p1 +
         (f3 - f2) * m1;
}

double TackleForce(const SceneModel& m, int hook, const std::vector<double>& tension,
                   const std::vector<bool>& active) {
  double load = 0.0;
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    const Rope& rope = m.ropes[r];
    // Crane ropes only: a sling or grommet from the hook's eye hangs below it.
    if (rope.kind != Rope::Kind::kRope || rope.path.empty() || !active[r]) continue;
    if (EndsAt(rope.path.back(), hook) || EndsAt(rope.path.front(), hook)) {
      load += tension[r] * rope.parts;
    }
  }
  return load;
}

DynamicsRecorder::DynamicsRecorder(const SceneModel& model, double time_step) : m_(model) {
  sample_every_ = std::max(1, static_cast<int>(std::lround(kStatisticsSampleSec / time_step)));
  for (size_t b = 0; b < m_.bodies.size(); ++b) {
    if (m_.bodies[b].role == BodyRole::kHook) hooks_.push_back(static_cast<int>(b));
    if (m_.bodies[b].role == BodyRole::kLoad) loads_.push_back(static_cast<int>(b));
  }
  for (int h : hooks_) {
    Tip tip{h, -1, -1, -1};
    if (TipOf(m_, h, tip.body, tip.sheave)) tips_.push_back(tip);
  }
  for (int l : loads_) {
    const int h = HookAbove(m_, l);
    int tip = -1;
    for (size_t i = 0; i < tips_.size(); ++i) tip = tips_[i].hook == h ? static_cast<int>(i) : tip;
    load_tip_.push_back(tip);
  }
  for (size_t c = 0; c < m_.heave_compensators.size(); ++c) {
    if (m_.heave_compensators[c].target >= 0) decks_.push_back(static_cast<int>(c));
  }
  for (const std::vector<int>* list : {&hooks_, &loads_}) {
    for (int b : *list) {
      int held = -1;
      for (int c : decks_) {
        if (held < 0 && m_.heave_compensators[static_cast<size_t>(c)].body == b) held = c;
      }
      relative_.push_back(held);
    }
  }
}

void DynamicsRecorder::Begin(const StepResult& statics, const std::vector<Pose>& from,
                             const std::vector<bool>& rope_active, double start_sec) {
  z_from_.clear();
  z_to_.clear();
  for (const std::vector<int>* list : {&hooks_, &loads_}) {
    for (int b : *list) {
      z_from_.push_back(from[static_cast<size_t>(b)].p.z());
      z_to_.push_back(statics.statics.poses[static_cast<size_t>(b)].p.z());
    }
  }
  residual_.assign(z_from_.size(), {});
  residual_max_.assign(z_from_.size(), 0.0);
  rel_.assign(z_from_.size(), {});
  rel_max_.assign(z_from_.size(), 0.0);
  rel_hi_.assign(z_from_.size(), 0.0);
  rel_lo_.assign(z_from_.size(), 0.0);
  last_rel_.assign(z_from_.size(), 0.0);
  start_ = start_sec;
  steps_ = 0;
  active_ = rope_active;
  std::vector<double> tension;
  for (const RopeState& r : statics.statics.ropes) tension.push_back(r.line_tension);
  static_.clear();
  for (int h : hooks_) static_.push_back(TackleForce(m_, h, tension, active_));
  max_.assign(hooks_.size(), 0.0);
  min_.assign(hooks_.size(), 0.0);
  load_samples_.assign(hooks_.size(), {});
  const size_t nm = hooks_.size() + loads_.size() + tips_.size() + decks_.size();
  heave_samples_.assign(nm, {});
  heave_max_.assign(nm, 0.0);
  heave_min_.assign(nm, 0.0);
  tip_wave_max_.assign(tips_.size(), 0.0);
  dx_.assign(hooks_.size() + loads_.size(), {});
  dy_.assign(hooks_.size() + loads_.size(), {});
  times_.clear();
  slack_state_.assign(m_.ropes.size(), {});
  slack_.clear();
  actuator_peak_.assign(m_.actuators.size(), 0.0);
  last_load_.assign(hooks_.size(), 0.0);
  last_z_.assign(nm, 0.0);
}

void DynamicsRecorder::CsvRow(std::ostream& csv) const {
  for (double f : last_load_) csv << "," << FormatFixed(f, 3);
  for (double z : last_z_) csv << "," << FormatFixed(z, 6);
  for (size_t i = 0; i < relative_.size(); ++i) {
    if (relative_[i] >= 0) csv << "," << FormatFixed(last_rel_[i], 6);
  }
}

void DynamicsCsvHeader(const SceneModel& m, std::ostream& csv) {
  // The recorder's order: hooks, loads, then the tips it found.
  const DynamicsRecorder probe(m, 1.0);
  probe.CsvNames(csv);
}

void DynamicsRecorder::CsvNames(std::ostream& csv) const {
  for (int h : hooks_) csv << "," << m_.bodies[static_cast<size_t>(h)].name << ".load[N]";
  for (int h : hooks_) csv << "," << m_.bodies[static_cast<size_t>(h)].name << ".earth_z[m]";
  for (int l : loads_) csv << "," << m_.bodies[static_cast<size_t>(l)].name << ".earth_z[m]";
  for (const Tip& tip : tips_) {
    const Body& b = m_.bodies[static_cast<size_t>(tip.body)];
    csv << "," << b.name << "." << b.sheaves[static_cast<size_t>(tip.sheave)].name << ".earth_z[m]";
  }
  for (int c : decks_) {
    csv << "," << m_.heave_compensators[static_cast<size_t>(c)].name << ".deck_point.earth_z[m]";
  }
  size_t i = 0;
  for (const std::vector<int>* list : {&hooks_, &loads_}) {
    for (int b : *list) {
      if (relative_[i++] >= 0)
        csv << "," << m_.bodies[static_cast<size_t>(b)].name << ".relative_z[m]";
    }
  }
}

void DynamicsRecorder::Record(const SceneWorld& world, double ramp) {
  const double t = world.time_sec();
  const bool first = steps_ == 0;
  std::vector<double> tension(m_.ropes.size());
  for (size_t r = 0; r < m_.ropes.size(); ++r) {
    tension[r] = world.RopeLineTension(static_cast<int>(r));
  }
  const bool sample = steps_ % sample_every_ == 0;
  ++steps_;
  if (sample) times_.push_back(t);
  for (size_t i = 0; i < hooks_.size(); ++i) {
    const double f = TackleForce(m_, hooks_[i], tension, active_);
    max_[i] = first ? f : std::max(max_[i], f);
    min_[i] = first ? f : std::min(min_[i], f);
    if (sample) load_samples_[i].push_back(f);
    last_load_[i] = f;
  }
  // Heave of hooks, loads and tips; swing of hooks and loads.
  std::vector<Eigen::Vector3d> tip_V;
  for (const Tip& tip : tips_) {
    const Pose X = world.BodyPose(tip.body);
    tip_V.push_back(X.Apply(m_.bodies[static_cast<size_t>(tip.body)].sheaves[tip.sheave].p_B));
  }
  size_t k = 0;
  const auto heave_z = [&](double z) {
    heave_max_[k] = first ? z : std::max(heave_max_[k], z);
    heave_min_[k] = first ? z : std::min(heave_min_[k], z);
    if (sample) heave_samples_[k].push_back(z);
    last_z_[k] = z;
    ++k;
  };
  const auto heave = [&](const Eigen::Vector3d& p_V) { heave_z(EarthPoint(world, p_V).z()); };
  std::vector<Eigen::Vector3d> hanging;
  for (int h : hooks_) hanging.push_back(world.BodyPose(h).p);
  for (int l : loads_) hanging.push_back(world.BodyPose(l).p);
  for (size_t i = 0; i < hanging.size(); ++i) {
    const double r =
        EarthPoint(world, hanging[i]).z() - (z_from_[i] + ramp * (z_to_[i] - z_from_[i]));
    residual_max_[i] = std::max(residual_max_[i], std::abs(r));
    if (sample) residual_[i].push_back(r);
    if (relative_[i] < 0) continue;
    const double rel =
        r - ReferenceHeave(m_.heave_compensators[static_cast<size_t>(relative_[i])], t);
    rel_max_[i] = std::max(rel_max_[i], std::abs(rel));
    rel_hi_[i] = first ? rel : std::max(rel_hi_[i], rel);
    rel_lo_[i] = first ? rel : std::min(rel_lo_[i], rel);
    if (sample) rel_[i].push_back(rel);
    last_rel_[i] = rel;
  }
  for (const Eigen::Vector3d& p : hanging) heave(p);
  for (const Eigen::Vector3d& p : tip_V) heave(p);
  for (int c : decks_) {
    const HeaveCompensation& hc = m_.heave_compensators[static_cast<size_t>(c)];
    const TargetVessel& target = m_.environment.targets[static_cast<size_t>(hc.target)];
    heave_z(target.at.z() + hc.target_point.z() + ReferenceHeave(hc, t));
  }
  for (size_t j = 0; j < tip_V.size(); ++j) {
    const double wave = EarthPoint(world, tip_V[j]).z() - tip_V[j].z();
    tip_wave_max_[j] = std::max(tip_wave_max_[j], std::abs(wave));
  }
  if (sample) {
    for (size_t i = 0; i < hanging.size(); ++i) {
      int tip = -1;
      if (i < hooks_.size()) {
        for (size_t j = 0; j < tips_.size(); ++j) {
          tip = tips_[j].hook == hooks_[i] ? static_cast<int>(j) : tip;
        }
      } else {
        tip = load_tip_[i - hooks_.size()];
      }
      if (tip < 0) continue;
      dx_[i].push_back(hanging[i].x() - tip_V[static_cast<size_t>(tip)].x());
      dy_[i].push_back(hanging[i].y() - tip_V[static_cast<size_t>(tip)].y());
    }
  }
  // Slack spans and snaps.
  for (size_t r = 0; r < m_.ropes.size(); ++r) {
    if (!active_[r] || m_.ropes[r].kind == Rope::Kind::kTugger) continue;
    SlackState& s = slack_state_[r];
    if (tension[r] == 0.0) {
      if (!s.slack) {
        if (s.have) slack_.push_back({static_cast<int>(r), s.event});
        s.event = SlackEvent{t, t, false, 0.0, 0.0};
        s.have = s.slack = true;
      }
      s.event.end = t;
    } else if (s.slack) {
      s.slack = false;
      s.event.end = t;
      s.event.retensioned = true;
      s.event.snap_tension = tension[r];
      s.event.snap_time = t;
    } else if (s.have && tension[r] > s.event.snap_tension) {
      s.event.snap_tension = tension[r];
      s.event.snap_time = t;
    }
  }
  for (size_t a = 0; a < m_.actuators.size(); ++a) {
    actuator_peak_[a] =
        std::max(actuator_peak_[a], std::abs(world.ActuatorLoad(static_cast<int>(a))));
  }
}

StepDynamics DynamicsRecorder::Finish(double end_sec) {
  StepDynamics d;
  d.duration = end_sec - start_;
  for (size_t r = 0; r < slack_state_.size(); ++r) {
    const SlackState& s = slack_state_[r];
    if (s.have) slack_.push_back({static_cast<int>(r), s.event});
  }
  std::stable_sort(slack_.begin(), slack_.end(), [](const SlackResult& a, const SlackResult& b) {
    return a.event.start < b.event.start;
  });
  d.slack = slack_;
  if (steps_ == 0) return d;
  for (size_t i = 0; i < hooks_.size(); ++i) {
    HookLoadResult h;
    h.hook = hooks_[i];
    h.static_load = static_[i];
    h.max = max_[i];
    h.min = min_[i];
    h.stats = Statistics(load_samples_[i]);
    h.daf = static_[i] > 0.0 ? h.max / static_[i] : 0.0;
    h.daf_mpm = static_[i] > 0.0 ? h.stats.mpm / static_[i] : 0.0;
    d.hooks.push_back(h);
  }
  size_t k = 0;
  const auto motion = [&](const std::string& name, int swing_index) {
    MotionResult mr;
    mr.name = name;
    mr.heave = Statistics(heave_samples_[k]);
    mr.heave.max = heave_max_[k];
    mr.heave.min = heave_min_[k];
    mr.heave_amplitude = 0.5 * (heave_max_[k] - heave_min_[k]);
    ++k;
    if (swing_index >= 0) {
      const size_t j = static_cast<size_t>(swing_index);
      mr.has_residual = true;
      mr.residual_sigma = Statistics(residual_[j]).sigma;
      mr.residual_max = residual_max_[j];
      if (relative_[j] >= 0) {
        const HeaveCompensation& hc = m_.heave_compensators[static_cast<size_t>(relative_[j])];
        mr.relative_to = hc.name;
        mr.relative_target = m_.environment.targets[static_cast<size_t>(hc.target)].name;
        mr.relative_sigma = Statistics(rel_[j]).sigma;
        mr.relative_max = rel_max_[j];
        mr.relative_amplitude = 0.5 * (rel_hi_[j] - rel_lo_[j]);
      }
    }
    if (swing_index >= 0 && !dx_[static_cast<size_t>(swing_index)].empty()) {
      const std::vector<double>& x = dx_[static_cast<size_t>(swing_index)];
      const std::vector<double>& y = dy_[static_cast<size_t>(swing_index)];
      double mx = 0.0, my = 0.0;
      for (size_t j = 0; j < x.size(); ++j) {
        mx += x[j];
        my += y[j];
      }
      mx /= static_cast<double>(x.size());
      my /= static_cast<double>(y.size());
      mr.swing = 0.0;
      for (size_t j = 0; j < x.size(); ++j)
        mr.swing = std::max(mr.swing, std::hypot(x[j] - mx, y[j] - my));
    }
    d.motions.push_back(mr);
  };
  int i = 0;
  for (int h : hooks_) motion(m_.bodies[static_cast<size_t>(h)].name, i++);
  for (int l : loads_) motion(m_.bodies[static_cast<size_t>(l)].name, i++);
  for (size_t j = 0; j < tips_.size(); ++j) {
    const Body& b = m_.bodies[static_cast<size_t>(tips_[j].body)];
    motion(b.name + "." + b.sheaves[static_cast<size_t>(tips_[j].sheave)].name, -1);
    d.motions.back().tip_wave_heave = tip_wave_max_[j];
  }
  for (int c : decks_)
    motion(m_.heave_compensators[static_cast<size_t>(c)].name + ".deck_point", -1);
  for (size_t a = 0; a < actuator_peak_.size(); ++a) {
    d.actuators.push_back({static_cast<int>(a), actuator_peak_[a]});
  }
  d.sample_times = times_;
  d.hook_load_samples = load_samples_;
  d.heave_samples = heave_samples_;
  return d;
}

void StepDynamicsJson(const SceneModel& m, const StepDynamics& d, JsonWriter& w) {
  const bool waves = m.environment.present;
  w.BeginObject();
  w.Key("hooks").BeginObject();
  for (const HookLoadResult& h : d.hooks) {
    w.Key(m.bodies[static_cast<size_t>(h.hook)].name).BeginObject();
    w.Key("static").Number(h.static_load);
    w.Key("max").Number(h.max);
    w.Key("min").Number(h.min);
    w.Key("mean").Number(h.stats.mean);
    w.Key("sigma").Number(h.stats.sigma);
    w.Key("daf").Number(h.daf);
    if (waves) {
      w.Key("upcrossings").Int(static_cast<long long>(h.stats.upcrossings));
      w.Key("mpm").Number(h.stats.mpm);
      w.Key("daf_mpm").Number(h.daf_mpm);
    }
    w.EndObject();
  }
  w.EndObject();
  w.Key("motion").BeginObject();
  for (const MotionResult& mr : d.motions) {
    w.Key(mr.name).BeginObject();
    w.Key("heave").BeginObject();
    w.Key("mean").Number(mr.heave.mean);
    w.Key("sigma").Number(mr.heave.sigma);
    w.Key("max").Number(mr.heave.max);
    w.Key("min").Number(mr.heave.min);
    w.Key("amplitude").Number(mr.heave_amplitude);
    if (waves) w.Key("mpm").Number(mr.heave.mpm);
    w.EndObject();
    if (mr.has_residual) {
      w.Key("residual_heave").BeginObject();
      w.Key("sigma").Number(mr.residual_sigma);
      w.Key("max_abs").Number(mr.residual_max);
      w.EndObject();
    }
    if (!mr.relative_to.empty()) {
      w.Key("relative_heave").BeginObject();
      w.Key("controller").String(mr.relative_to);
      w.Key("target").String(mr.relative_target);
      w.Key("sigma").Number(mr.relative_sigma);
      w.Key("max_abs").Number(mr.relative_max);
      w.Key("amplitude").Number(mr.relative_amplitude);
      w.EndObject();
    }
    if (mr.swing >= 0.0) w.Key("swing").Number(mr.swing);
    w.EndObject();
  }
  w.EndObject();
  w.Key("slack_events").BeginArray();
  for (const SlackResult& s : d.slack) {
    w.BeginObject();
    w.Key("rope").String(m.ropes[static_cast<size_t>(s.rope)].name);
    w.Key("start").Number(s.event.start);
    w.Key("end").Number(s.event.end);
    w.Key("retensioned").Bool(s.event.retensioned);
    w.Key("snap_tension").Number(s.event.snap_tension);
    w.Key("snap_time").Number(s.event.snap_time);
    w.EndObject();
  }
  w.EndArray();
  w.Key("saturation").BeginArray();
  for (const CompensationSaturation& c : d.saturation) {
    w.BeginObject();
    w.Key("controller").String(c.controller);
    w.Key("start").Number(c.span.start);
    w.Key("end").Number(c.span.end);
    w.Key("max_shortfall").Number(c.span.max_shortfall);
    w.Key("limits").BeginArray();
    if (c.span.speed) w.String("speed");
    if (c.span.accel) w.String("acceleration");
    if (c.span.power) w.String("power");
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.Key("actuators").BeginObject();
  for (const ActuatorPeak& a : d.actuators) {
    w.Key(m.actuators[static_cast<size_t>(a.actuator)].name).BeginObject();
    w.Key("max_load").Number(a.max_abs_load);
    w.EndObject();
  }
  w.EndObject();
  w.EndObject();
}

std::string StepDynamicsText(const SceneModel& m, const StepDynamics& d) {
  std::ostringstream o;
  o << "  dynamics:";
  const char* sep = " ";
  for (const HookLoadResult& h : d.hooks) {
    o << sep << m.bodies[static_cast<size_t>(h.hook)].name << " load " << FormatForce(h.min)
      << " .. " << FormatForce(h.max) << " (static " << FormatForce(h.static_load) << ", DAF "
      << FormatFixed(h.daf, 3);
    if (m.environment.present) {
      o << "; MPM " << FormatForce(h.stats.mpm) << ", DAF " << FormatFixed(h.daf_mpm, 3);
    }
    o << ")";
    sep = "; ";
  }
  for (const MotionResult& mr : d.motions) {
    o << sep << mr.name << " heave +/-" << FormatFixed(mr.heave_amplitude, 3) << " m";
    if (mr.has_residual) o << ", residual " << FormatFixed(mr.residual_max, 3) << " m";
    if (!mr.relative_to.empty()) {
      o << ", relative to " << mr.relative_to << "'s deck point " << FormatFixed(mr.relative_max, 3)
        << " m";
    }
    if (mr.swing >= 0.0) o << ", swing " << FormatFixed(mr.swing, 3) << " m";
    sep = "; ";
  }
  o << sep << d.slack.size() << (d.slack.size() == 1 ? " slack event" : " slack events");
  if (!d.saturation.empty()) {
    double worst = 0.0, total = 0.0;
    for (const CompensationSaturation& c : d.saturation) {
      worst = std::max(worst, c.span.max_shortfall);
      total += c.span.end - c.span.start;
    }
    o << "; heave compensation saturated " << d.saturation.size()
      << (d.saturation.size() == 1 ? " time" : " times")
      << " from t = " << FormatFixed(d.saturation.front().span.start, 3) << " s, "
      << FormatFixed(total, 3) << " s in all, shortfall up to " << FormatFixed(worst, 4);
  }
  return o.str();
}

}  // namespace liftplan
