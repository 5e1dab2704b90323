#include "planner/output/results.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "engine/io/format.h"

namespace liftplan {
namespace {

void Vec(JsonWriter& w, const Eigen::Vector3d& v) {
  w.BeginArray();
  for (int i = 0; i < 3; ++i) w.Number(v[i]);
  w.EndArray();
}

}  // namespace

void PoseJson(JsonWriter& w, const Pose& X) {
  w.BeginObject();
  w.Key("position");
  Vec(w, X.p);
  w.Key("quaternion").BeginArray();
  const Eigen::Vector4d q = QuaternionWxyz(X.R);
  for (int i = 0; i < 4; ++i) w.Number(q[i]);
  w.EndArray();
  w.EndObject();
}

namespace {

void WrenchJson(JsonWriter& w, const Wrench& x) {
  w.BeginObject();
  w.Key("force");
  Vec(w, x.force);
  w.Key("moment");
  Vec(w, x.moment);
  w.Key("point");
  Vec(w, x.point);
  w.EndObject();
}

std::string SheaveName(const SceneModel& m, const Rope& rope, int path_index) {
  if (path_index < 0) return "";
  const RopePoint& p = rope.path[path_index];
  return m.bodies[p.body].name + "." + m.bodies[p.body].sheaves[p.index].name;
}

bool IsLinear(const Actuator& a) {
  return a.kind == Actuator::Kind::kWinch || a.kind == Actuator::Kind::kCylinder;
}

std::string Pad(const std::string& s, size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string Triple(const Eigen::Vector3d& v, double scale, int decimals) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    std::string x = FormatFixed(v[i] / scale, decimals);
    out += std::string(x.size() < 10 ? 10 - x.size() : 1, ' ') + x;
  }
  return out;
}

// The limits and factors every step is checked with, and where each comes from.
void WriteDesignBasisJson(const SceneModel& m, JsonWriter& w) {
  const CheckSettings& c = m.checks;
  const auto basis = [](bool stated, const char* guideline) {
    return stated ? std::string("stated") : std::string(guideline);
  };
  w.Key("design_basis").BeginObject();
  w.Key("clearance").Number(c.clearance);
  w.Key("clearance_basis").String(basis(c.clearance_stated, "0027/ND 16.2.1"));
  w.Key("max_tilt").Number(c.max_tilt);
  w.Key("max_tilt_basis").String(basis(c.max_tilt_stated, "0027/ND 5.3.2"));
  w.Key("weight_contingency").Number(c.weight_contingency);
  w.Key("weight_contingency_basis")
      .String(basis(c.weight_contingency_stated, "0027/ND 6.2.1, 0001/ND 8"));
  w.Key("daf").String(c.daf_offshore ? "offshore" : FormatFixed(c.daf, 3));
  w.Key("rope_safety_factor").Number(c.rope_safety_factor);
  w.Key("sling_safety_factor").Number(c.sling_safety_factor);
  w.Key("tugger_safety_factor").Number(c.tugger_safety_factor);
  w.Key("sheave_efficiency").Number(c.sheave_efficiency);
  w.Key("hs").Number(c.hs);
  w.EndObject();
}

std::string DesignBasisText(const SceneModel& m) {
  const CheckSettings& c = m.checks;
  const auto basis = [](bool stated, const char* guideline) {
    return stated ? std::string(" (stated)") : " (" + std::string(guideline) + ")";
  };
  return "  design basis: clearance " + FormatLength(c.clearance) +
         basis(c.clearance_stated, "0027/ND 16.2.1") + ", load tilt " + FormatAngle(c.max_tilt) +
         basis(c.max_tilt_stated, "0027/ND 5.3.2") + ", weight contingency " +
         FormatFixed(c.weight_contingency, 3) +
         basis(c.weight_contingency_stated, "0027/ND 6.2.1") + ", DAF " +
         (c.daf_offshore ? std::string("offshore rule (0027/ND 5.5)") : FormatFixed(c.daf, 2)) +
         ", safety factors rope " + FormatFixed(c.rope_safety_factor, 2) + ", sling " +
         FormatFixed(c.sling_safety_factor, 2) + ", tugger " +
         FormatFixed(c.tugger_safety_factor, 2) + ", sheave efficiency " +
         FormatFixed(c.sheave_efficiency, 2) + (c.sheave_efficiency_stated ? " (stated)" : "") +
         "\n" +
         (m.environment.present
              ? "  in calm water: the environment's sea state acts in simulate only; statics "
                "take the DAF above\n"
              : "");
}

// "at 12.3 s (45 % of the move)"
std::string When(const CheckInstant& x) {
  return "at " + FormatFixed(x.time, 1) + " s (" + FormatFixed(100.0 * x.fraction, 0) +
         " % of the move)";
}

}  // namespace

std::vector<std::string> StepWarnings(const SceneModel& m, const StepResult& step) {
  std::vector<std::string> out;
  const StaticsResult& s = step.statics;
  for (size_t r = 0; r < m.ropes.size() && r < s.ropes.size(); ++r) {
    if (s.ropes[r].active && s.ropes[r].slack && m.ropes[r].kind != Rope::Kind::kTugger) {
      out.push_back("rope '" + m.ropes[r].name + "' is slack");
    }
  }
  return out;
}

namespace {

// Each lift's design basis: its bodies and slings, masses, static hook load, DAF and skew
// load factor with their bases.
void WriteLiftsJson(const SceneModel& m, const std::vector<LiftBasis>& lifts, JsonWriter& w) {
  w.Key("lifts").BeginArray();
  for (const LiftBasis& lift : lifts) {
    w.BeginObject();
    w.Key("name").String(lift.name);
    const auto names = [&](const char* key, const std::vector<int>& bodies) {
      w.Key(key).BeginArray();
      for (int b : bodies) w.String(m.bodies[b].name);
      w.EndArray();
    };
    names("hooks", lift.hooks);
    names("loads", lift.loads);
    names("rigging", lift.rigging);
    w.Key("slings").BeginArray();
    for (int r : lift.slings) w.String(m.ropes[r].name);
    w.EndArray();
    w.Key("net_mass").Number(lift.net_mass);
    w.Key("rigging_mass").Number(lift.rigging_mass);
    w.Key("static_hook_load").Number(lift.static_hook_load);
    w.Key("daf").Number(lift.daf);
    w.Key("daf_basis").String(lift.daf_basis);
    w.Key("indeterminate").Bool(lift.indeterminate);
    w.Key("skew_load_factor").Number(lift.skew);
    w.Key("skew_computed");
    if (lift.skew_computed > 0.0) {
      w.Number(lift.skew_computed);
    } else {
      w.Null();
    }
    w.Key("skew_basis").String(lift.skew_basis);
    w.EndObject();
  }
  w.EndArray();
}

}  // namespace

void WriteStepJson(const SceneModel& m, const StepResult& step, JsonWriter& w) {
  const StaticsResult& s = step.statics;
  w.BeginObject();
  w.Key("name").String(step.name);
  w.Key("converged").Bool(s.converged);
  w.Key("iterations").Int(s.iterations);
  if (!s.converged) {
    w.Key("failure").String(s.failure);
    w.Key("unsettled").BeginArray();
    for (const std::string& b : s.unsettled) w.String(b);
    w.EndArray();
  }
  w.Key("residual").BeginObject();
  w.Key("force").Number(s.force_residual);
  w.Key("moment").Number(s.moment_residual);
  w.Key("constraint").Number(s.constraint_residual);
  w.Key("controller").Number(s.controller_residual);
  w.Key("force_tolerance").Number(s.force_tolerance);
  w.Key("moment_tolerance").Number(s.moment_tolerance);
  w.EndObject();

  const auto bodies_of = [&](const char* key, auto keep) {
    w.Key(key).BeginObject();
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      if (!keep(m.bodies[b].role)) continue;
      w.Key(m.bodies[b].name);
      PoseJson(w, s.poses[b]);
    }
    w.EndObject();
  };
  bodies_of("bodies", [](BodyRole r) { return r != BodyRole::kHook && r != BodyRole::kLoad; });
  bodies_of("hooks", [](BodyRole r) { return r == BodyRole::kHook; });
  bodies_of("loads", [](BodyRole r) { return r == BodyRole::kLoad; });
  // Hook heights as the plan sets them: the hook's origin above the deck (vessel z less
  // deck_height), m.
  w.Key("hook_heights").BeginObject();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].role != BodyRole::kHook) continue;
    w.Key(m.bodies[b].name).Number(s.poses[b].p.z() - m.vessel.deck_height);
  }
  w.EndObject();

  w.Key("supports").BeginObject();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].supports.vertices.empty()) continue;
    const double reaction = b < s.support_reaction.size() ? s.support_reaction[b] : 0.0;
    w.Key(m.bodies[b].name).BeginObject();
    w.Key("reaction").Number(reaction);
    w.Key("landed").Bool(reaction > 0.0);
    w.EndObject();
  }
  w.EndObject();

  w.Key("ropes").BeginObject();
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    const RopeState& rs = s.ropes[r];
    w.Key(m.ropes[r].name).BeginObject();
    w.Key("active").Bool(rs.active);
    w.Key("tension").Number(rs.line_tension);
    w.Key("length").Number(rs.length);
    w.Key("unstretched").Number(rs.unstretched);
    w.Key("slack").Bool(rs.slack);
    w.Key("last_sheave");
    if (rs.last_sheave >= 0) {
      w.String(SheaveName(m, m.ropes[r], rs.last_sheave));
    } else {
      w.Null();
    }
    w.EndObject();
  }
  w.EndObject();

  w.Key("reactions").BeginObject();
  for (size_t k = 0; k < m.cranes.size(); ++k) {
    w.Key(m.cranes[k].name + ".base");
    WrenchJson(w, s.bases[k]);
  }
  w.EndObject();

  w.Key("couplings").BeginObject();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    w.Key(m.bodies[b].name);
    WrenchJson(w, s.couplings[b]);
  }
  size_t e = 0;
  for (const Body& b : m.bodies) {
    for (const Coupling& c : b.extra) {
      w.Key(c.name);
      WrenchJson(w, s.extra_couplings[e++]);
    }
  }
  w.EndObject();

  w.Key("actuators").BeginObject();
  for (size_t a = 0; a < m.actuators.size(); ++a) {
    w.Key(m.actuators[a].name).BeginObject();
    w.Key("value").Number(s.actuator_value[a]);
    w.Key("load").Number(s.actuator_load[a]);
    w.EndObject();
  }
  w.EndObject();

  w.Key("warnings").BeginArray();
  for (const std::string& text : StepWarnings(m, step)) w.String(text);
  w.EndArray();
  w.Key("duration").Number(step.duration);
  w.Key("governing_actuator");
  if (step.governing_actuator >= 0) {
    w.String(m.actuators[step.governing_actuator].name);
  } else {
    w.Null();
  }
  WriteDesignBasisJson(m, w);
  WriteLiftsJson(m, step.lifts, w);
  w.Key("move_instants").Int(step.move_instants);
  w.Key("checks").BeginArray();
  for (const CheckResult& c : step.checks) {
    w.BeginObject();
    w.Key("kind").String(c.kind);
    w.Key("subject").String(c.subject);
    w.Key("value").Number(c.value);
    w.Key("limit").Number(c.limit);
    w.Key("ok").Bool(c.ok);
    if (!c.verified) w.Key("verified").Bool(false);
    w.Key("utilisation").Number(c.utilisation);
    if (!c.other.empty()) w.Key("other").String(c.other);
    w.Key("text").String(c.text);
    if (c.along_move) {
      const CheckInstant& x = c.worst;
      w.Key("worst").BeginObject();
      w.Key("time").Number(x.time);
      w.Key("fraction").Number(x.fraction);
      w.Key("value").Number(x.value);
      w.Key("limit").Number(x.limit);
      w.Key("utilisation").Number(x.utilisation);
      w.Key("ok").Bool(x.ok);
      if (!x.other.empty()) w.Key("other").String(x.other);
      w.Key("text").String(x.text);
      w.EndObject();
    }
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
}

std::string SweepJson(const SceneModel& m, int controller, const std::vector<double>& values,
                      const std::vector<StepResult>& points) {
  JsonWriter w;
  w.BeginObject();
  w.Key("vary").BeginObject();
  w.Key("name").String(m.controllers[controller].name);
  w.Key("values").BeginArray();
  for (double v : values) w.Number(v);
  w.EndArray();
  w.EndObject();
  w.Key("points").BeginArray();
  for (const StepResult& p : points) WriteStepJson(m, p, w);
  w.EndArray();
  w.EndObject();
  return w.str() + "\n";
}

std::string StepText(const SceneModel& m, int index, const StepResult& step) {
  const StaticsResult& s = step.statics;
  std::ostringstream o;
  o << "step " << index + 1 << " '" << step.name << "': ";
  if (s.converged) {
    char residual[96];
    std::snprintf(residual, sizeof residual, "%.1e N, %.1e N*m", s.force_residual,
                  s.moment_residual);
    o << "equilibrium in " << s.iterations << " iterations (residual " << residual << ")\n";
  } else {
    o << "NOT CONVERGED: " << s.failure << "\n";
    return o.str();
  }
  size_t width = 8;
  for (const Body& b : m.bodies) width = std::max(width, b.name.size() + 2);
  for (const Rope& r : m.ropes) width = std::max(width, r.name.size() + 2);
  if (index == 0) o << DesignBasisText(m);
  for (const LiftBasis& lift : step.lifts) {
    o << "  " << lift.name << ": static hook load " << FormatMass(lift.static_hook_load) << " ("
      << FormatMass(lift.net_mass) << " x " << FormatFixed(m.checks.weight_contingency, 3)
      << " + rigging " << FormatMass(lift.rigging_mass) << "), DAF " << FormatFixed(lift.daf, 2)
      << ", skew load factor " << FormatFixed(lift.skew, 2) << " (" << lift.skew_basis << ")\n";
  }
  // x, y, z in the vessel frame (z from its origin, the keel datum); the hook height as the plan
  // sets it, above the deck.
  o << "  " << Pad("hook/load", width) << "       x [m]     y [m]     z [m]  above deck [m]\n";
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const BodyRole role = m.bodies[b].role;
    if (role != BodyRole::kHook && role != BodyRole::kLoad) continue;
    const std::string height = FormatFixed(s.poses[b].p.z() - m.vessel.deck_height, 3);
    o << "  " << Pad(m.bodies[b].name, width) << Triple(s.poses[b].p, 1.0, 3)
      << std::string(height.size() < 16 ? 16 - height.size() : 1, ' ') << height << "\n";
  }
  for (size_t b = 0; b < m.bodies.size() && b < s.support_reaction.size(); ++b) {
    if (m.bodies[b].supports.vertices.empty()) continue;
    o << "  " << Pad(m.bodies[b].name, width)
      << (s.support_reaction[b] > 0.0
              ? "landed: its supports carry " + FormatForce(s.support_reaction[b])
              : std::string("lifted clear of its supports"))
      << "\n";
  }
  o << "  " << Pad("rope", width) << "     tension      length\n";
  for (size_t r = 0; r < m.ropes.size(); ++r) {
    const RopeState& rs = s.ropes[r];
    if (!rs.active) continue;
    o << "  " << Pad(m.ropes[r].name, width) << Pad(FormatForce(rs.line_tension), 12)
      << FormatLength(rs.length);
    if (rs.slack) o << "  SLACK";
    if (rs.last_sheave >= 0) o << "  last sheave " << SheaveName(m, m.ropes[r], rs.last_sheave);
    o << "\n";
  }
  for (size_t k = 0; k < m.cranes.size(); ++k) {
    o << "  " << Pad(m.cranes[k].name + ".base", width) << "force [kN]  "
      << Triple(s.bases[k].force, 1e3, 1) << "\n";
    o << "  " << Pad("", width) << "moment [kN*m]" << Triple(s.bases[k].moment, 1e3, 1) << "\n";
  }
  for (size_t a = 0; a < m.actuators.size(); ++a) {
    const Actuator& act = m.actuators[a];
    const bool tension = act.kind == Actuator::Kind::kTuggerWinch;  // value and load in N
    const std::string value = tension         ? FormatForce(s.actuator_value[a])
                              : IsLinear(act) ? FormatLength(s.actuator_value[a])
                                              : FormatAngle(s.actuator_value[a]);
    o << "  " << Pad(act.name, width) << Pad(value, 12)
      << (IsLinear(act) || tension ? FormatForce(s.actuator_load[a])
                                   : FormatMoment(s.actuator_load[a]))
      << "\n";
  }
  if (step.duration > 0.0) {
    o << "  duration " << FormatFixed(step.duration, 1) << " s";
    if (step.governing_actuator >= 0)
      o << ", governed by " << m.actuators[step.governing_actuator].name;
    o << "\n";
  }
  if (step.move_instants > 0) {
    o << "  checked at " << step.move_instants << " instants along the move\n";
  }
  for (const CheckResult& c : step.checks) {
    o << "  "
      << (c.ok         ? "ok    "
          : c.verified ? "FAIL  "
                       : "N/V   ")
      << Pad(c.kind, 15) << Pad(c.subject, width) << c.text;
    if (c.along_move && c.worst.fraction < 1.0 && c.worst.text != c.text) {
      o << "; worst " << When(c.worst) << ": " << c.worst.text;
    }
    o << "\n";
  }
  for (const std::string& text : StepWarnings(m, step)) o << "  warning: " << text << "\n";
  return o.str();
}

void ReportFailedChecks(const std::vector<StepResult>& steps, Outcome& outcome) {
  for (const StepResult& step : steps) {
    for (const CheckResult& c : step.checks) {
      if (c.ok) continue;
      const std::string text = "step '" + step.name + "': " + c.kind + " " + c.subject + ": " +
                               (c.along_move && !c.worst.ok && c.worst.fraction < 1.0
                                    ? When(c.worst) + ": " + c.worst.text
                                    : c.text);
      ReportNotOk(c, text, outcome);
    }
  }
}

bool ReportFailedChecks(const std::vector<StepResult>& steps, std::ostream& err) {
  Outcome outcome(err);
  ReportFailedChecks(steps, outcome);
  return outcome.Failed();
}

}  // namespace liftplan
