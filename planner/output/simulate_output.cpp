#include "planner/output/simulate_output.h"

#include <sstream>
#include <string>
#include <vector>

#include "engine/io/format.h"
#include "engine/io/json_writer.h"
#include "engine/model/kinematics.h"
#include "planner/output/results.h"
#include "planner/run/simulate.h"
#include "planner/run/simulate_dynamics.h"

namespace liftplan {
namespace {

bool IsSupported(const Body& b) { return !b.supports.vertices.empty(); }

}  // namespace

std::string SimulatedStepText(const SceneModel& m, int index, const SimulatedStep& s) {
  std::ostringstream o;
  o << "step " << index + 1 << " '" << s.name << "': " << FormatFixed(s.start_sec, 3) << " .. "
    << FormatFixed(s.end_sec, 3) << " s; move " << FormatFixed(s.move_sec, 3) << " s ("
    << (s.governing >= 0 ? m.actuators[s.governing].name : "nothing moves") << ")";
  if (s.wait_sec > 0) o << ", wait " << FormatFixed(s.wait_sec, 3) << " s";
  o << ", settle " << FormatFixed(s.settle_sec, 3) << " s" << (s.settled ? "" : " (NOT SETTLED)");
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].role != BodyRole::kHook) continue;
    const Eigen::Vector3d& p = s.poses[b].p;
    o << "; " << m.bodies[b].name << " [" << FormatFixed(p.x(), 3) << ", " << FormatFixed(p.y(), 3)
      << ", " << FormatFixed(p.z(), 3) << "] m";
  }
  for (size_t b = 0; b < m.bodies.size() && b < s.support_reaction.size(); ++b) {
    if (!IsSupported(m.bodies[b])) continue;
    o << "; " << m.bodies[b].name
      << (s.support_reaction[b] > 0.0
              ? " landed, supports carry " + FormatForce(s.support_reaction[b])
              : std::string(" clear of its supports"));
  }
  int top = -1;
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    if (top < 0 || s.max_rope_tension[r] > s.max_rope_tension[top]) top = static_cast<int>(r);
  }
  if (top >= 0) {
    o << "; max tension " << m.ropes[top].name << " " << FormatForce(s.max_rope_tension[top]);
  }
  return o.str();
}

std::string SimulateText(const SceneModel& model, const SimulateOptions& options,
                         const std::vector<SimulatedStep>& steps) {
  std::ostringstream out;
  out << "scene " << model.file << (model.name.empty() ? "" : ": " + model.name) << "\n";
  out << "simulate: time step " << FormatFixed(options.dt_sec * 1e3, 3) << " ms; settling "
      << "with damping " << FormatFixed(options.settle_damping_per_sec, 3) << " 1/s until every "
      << "hook, load and rigging body is slower than " << options.settle_speed << " m/s and "
      << options.settle_speed << " rad/s for " << FormatFixed(options.settle_hold_sec, 3) << " s\n";
  int failed = 0, failed_steps = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    const SimulatedStep& s = steps[i];
    out << SimulatedStepText(model, static_cast<int>(i), s) << "\n";
    if (model.environment.present) out << StepDynamicsText(model, s.dynamics) << "\n";
    int here = 0;
    for (const CheckResult& c : s.checks) {
      here += c.ok ? 0 : 1;
      out << (c.ok ? "  ok   " : "  FAIL ") << c.kind << " " << c.subject
          << ": worst at t = " << FormatFixed(s.start_sec + c.worst.time, 3) << " s ("
          << FormatFixed(c.worst.time, 3) << " s into the step): " << c.worst.text << "\n";
    }
    failed += here;
    failed_steps += here > 0 ? 1 : 0;
  }
  if (!steps.empty()) {
    out << (failed == 0
                ? std::string("checks: all passed at every time step")
                : "checks: " + std::to_string(failed) + " failed in " +
                      std::to_string(failed_steps) + (failed_steps == 1 ? " step" : " steps"))
        << "\n";
  }
  return out.str();
}

namespace {

void SimulatedStepJson(const SceneModel& m, const SimulatedStep& s, JsonWriter& w) {
  w.BeginObject();
  w.Key("name").String(s.name);
  w.Key("start").Number(s.start_sec);
  w.Key("end").Number(s.end_sec);
  w.Key("duration").Number(s.move_sec);
  w.Key("governing_actuator");
  if (s.governing >= 0) {
    w.String(m.actuators[s.governing].name);
  } else {
    w.Null();
  }
  w.Key("wait").Number(s.wait_sec);
  w.Key("settle").Number(s.settle_sec);
  w.Key("settled").Bool(s.settled);

  const auto bodies_of = [&](const char* key, auto keep) {
    w.Key(key).BeginObject();
    for (size_t b = 0; b < m.bodies.size() && b < s.poses.size(); ++b) {
      if (!keep(m.bodies[b].role)) continue;
      w.Key(m.bodies[b].name);
      PoseJson(w, s.poses[b]);
    }
    w.EndObject();
  };
  bodies_of("bodies", [](BodyRole r) { return r != BodyRole::kHook && r != BodyRole::kLoad; });
  bodies_of("hooks", [](BodyRole r) { return r == BodyRole::kHook; });
  bodies_of("loads", [](BodyRole r) { return r == BodyRole::kLoad; });

  w.Key("supports").BeginObject();
  for (size_t b = 0; b < m.bodies.size() && b < s.support_reaction.size(); ++b) {
    if (!IsSupported(m.bodies[b])) continue;
    w.Key(m.bodies[b].name).BeginObject();
    w.Key("reaction").Number(s.support_reaction[b]);
    w.Key("landed").Bool(s.support_reaction[b] > 0.0);
    w.EndObject();
  }
  w.EndObject();

  w.Key("ropes").BeginObject();
  for (size_t r = 0; r < m.ropes.size() && r < s.rope_tension.size(); ++r) {
    w.Key(m.ropes[r].name).BeginObject();
    w.Key("active").Bool(s.statics.statics.ropes[r].active);
    w.Key("tension").Number(s.rope_tension[r]);
    w.Key("max_tension").Number(s.max_rope_tension[r]);
    w.EndObject();
  }
  w.EndObject();

  w.Key("reactions").BeginObject();
  for (size_t k = 0; k < m.cranes.size() && k < s.bases.size(); ++k) {
    const Wrench& x = s.bases[k];
    w.Key(m.cranes[k].name + ".base").BeginObject();
    const auto vec = [&w](const char* key, const Eigen::Vector3d& v) {
      w.Key(key).BeginArray();
      for (int i = 0; i < 3; ++i) w.Number(v[i]);
      w.EndArray();
    };
    vec("force", x.force);
    vec("moment", x.moment);
    vec("point", x.point);
    w.EndObject();
  }
  w.EndObject();

  w.Key("actuators").BeginObject();
  for (size_t a = 0; a < m.actuators.size() && a < s.actuator_value.size(); ++a) {
    w.Key(m.actuators[a].name).BeginObject();
    w.Key("value").Number(s.actuator_value[a]);
    w.EndObject();
  }
  w.EndObject();

  w.Key("checks").BeginArray();
  for (const CheckResult& c : s.checks) {
    w.BeginObject();
    w.Key("kind").String(c.kind);
    w.Key("subject").String(c.subject);
    w.Key("ok").Bool(c.ok);
    if (!c.verified) w.Key("verified").Bool(false);
    w.Key("value").Number(c.value);
    w.Key("limit").Number(c.limit);
    w.Key("utilisation").Number(c.utilisation);
    w.Key("worst").BeginObject();
    w.Key("time").Number(s.start_sec + c.worst.time);
    w.Key("time_in_step").Number(c.worst.time);
    w.Key("value").Number(c.worst.value);
    w.Key("limit").Number(c.worst.limit);
    w.Key("utilisation").Number(c.worst.utilisation);
    w.Key("ok").Bool(c.worst.ok);
    w.Key("other").String(c.worst.other);
    w.Key("text").String(c.worst.text);
    w.EndObject();
    w.EndObject();
  }
  w.EndArray();
  w.Key("dynamics");
  StepDynamicsJson(m, s.dynamics, w);
  w.EndObject();
}

}  // namespace

std::string SimulateJson(const SceneModel& model, const SimulateOptions& options,
                         const std::vector<SimulatedStep>& steps) {
  JsonWriter w;
  w.BeginObject();
  w.Key("time_step").Number(options.dt_sec);
  w.Key("settling").BeginObject();
  w.Key("damping").Number(options.settle_damping_per_sec);
  w.Key("speed").Number(options.settle_speed);
  w.Key("hold").Number(options.settle_hold_sec);
  w.EndObject();
  bool checks_ok = true;
  for (const SimulatedStep& s : steps) {
    for (const CheckResult& c : s.checks) checks_ok = checks_ok && c.ok;
  }
  w.Key("checks_ok").Bool(checks_ok);
  w.Key("steps").BeginArray();
  for (const SimulatedStep& s : steps) SimulatedStepJson(model, s, w);
  w.EndArray();
  w.EndObject();
  return w.str() + "\n";
}

}  // namespace liftplan
