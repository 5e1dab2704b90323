// The `environment:` section: the sea state the time domain runs in and the vessel's RAOs.
//
//   environment:
//     waves: {type: regular, height: 2 m, period: 10 s, heading: 180 deg}
//        or {type: jonswap, hs: 5 m, tp: 10.5 s, gamma: 3.3, heading: 180 deg, spreading: 4}
//     seed: 1                      # irregular seas: the random phases (and headings)
//     duration: 3 h                # of the synthesised record
//     build_up: 10.5 s             # default: one (peak) period
//     rao: {file: fpso.4, ulen: 1 m} | {file: fpso_rao.csv}
//        | {method: box_barge, kg: 14 m, ...}   # the hull from vessel.hull
//     reference: [0 m, 0 m, 0 m]   # the point a file's RAOs are given about
//     targets:                     # vessels that move in the same sea (a supply vessel)
//       supply:
//         deck_height: 3 m         # its frame: z = 0 its waterline
//         hull: {length: 60 m, beam: 16 m, depth: 7 m}   # center: under the deck
//         at: [0 m, 40 m, 0 m]     # its origin in the crane vessel's mean frame
//         heading: 0 deg           # of its bow, crane vessel frame
//         rao: {method: box_barge, kg: 4 m, ...}
//
// A heave compensator's `reference: {target: supply, point: [x, y, z]}` names a point of a
// target's deck (its frame).
//
// The RAO file itself is read by the waves layer (engine/waves/environment.h), which every
// command runs after compiling (planner/cli/cli.cpp), so that `check` refuses what `simulate`
// would.
#include <cmath>
#include <filesystem>
#include <string>

#include "engine/base/numbers.h"
#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxDuration = 24.0 * 3600.0;  // s

}  // namespace

void Compiler::ReadEnvironment(const DocNode* n) {
  if (n == nullptr) return;
  Environment& e = model_.environment;
  MapReader r(*this, n, "environment");
  if (!r.valid()) return;
  e.loc = n->loc;
  const DocNode* waves = r.Need("waves", "{type: regular, ...} or {type: jonswap, ...}");
  const bool waves_ok = waves != nullptr && ReadWaves(waves);
  if (const DocNode* s = r.Get("seed")) {
    int seed = 0;
    if (ReadInt(s, r.What("seed"), 0, 999999999, seed)) e.seed = static_cast<uint64_t>(seed);
  }
  const DocNode* duration =
      r.Need("duration", "the length of the sea state's record, such as '3 h'");
  if (duration != nullptr &&
      ReadPositive(duration, Dimension::kTime, r.What("duration"), e.duration) &&
      e.duration > kMaxDuration) {
    Error(duration->loc,
          r.What("duration") + ": expected at most 24 h, got " + Quote(duration->scalar));
  }
  e.build_up = waves_ok ? e.GoverningPeriod() : 0.0;
  if (const DocNode* b = r.Get("build_up")) {
    if (ReadNonNegative(b, Dimension::kTime, r.What("build_up"), e.build_up) && e.duration > 0.0 &&
        !(e.build_up < e.duration)) {
      Error(b->loc,
            r.What("build_up") + ": expected less than the duration, got " + Quote(b->scalar));
    }
  }
  const DocNode* rao = r.Need("rao",
                              "the vessel's RAOs: {file: NAME.4}, {file: NAME.csv} or "
                              "{method: box_barge, kg: ...}");
  const DocNode* reference = r.Get("reference");
  if (rao != nullptr) ReadRaoSource(rao, reference);
  if (const DocNode* t = r.Get("targets")) ReadTargets(t);
  r.Finish();
  if (model_.vessel.has_motion) {
    Error(n->loc,
          "environment: the vessel already moves as its motion file prescribes; give either "
          "vessel.motion or an environment, not both");
  }
  e.present = true;
}

bool Compiler::ReadWaves(const DocNode* n) {
  Environment& e = model_.environment;
  MapReader r(*this, n, "environment: waves");
  if (!r.valid()) return false;
  e.waves_loc = n->loc;
  std::string type;
  const DocNode* t = r.Need("type", "'regular' or 'jonswap'");
  bool ok = t != nullptr && ReadString(t, r.What("type"), type);
  if (ok && type != "regular" && type != "jonswap") {
    Error(t->loc, r.What("type") + ": expected 'regular' or 'jonswap', got " + Quote(type) +
                      Suggest(type, {"regular", "jonswap"}));
    ok = false;
  }
  if (!ok) {
    // Still read what is there, so that its other keys are not called unknown.
    for (const char* k : {"height", "period", "hs", "tp", "gamma", "heading", "spreading"}) {
      r.Get(k);
    }
    r.Finish();
    return false;
  }
  if (const DocNode* h = r.Get("heading")) {
    ReadQuantity(h, Dimension::kAngle, r.What("heading"), e.heading);
  }
  if (type == "regular") {
    e.waves = Environment::Waves::kRegular;
    ok = ReadPositive(r.Need("height", "the wave height, crest to trough, such as '2 m'"),
                      Dimension::kLength, r.What("height"), e.height) &&
         ok;
    ok = ReadPositive(r.Need("period", "the wave period such as '10 s'"), Dimension::kTime,
                      r.What("period"), e.period) &&
         ok;
  } else {
    e.waves = Environment::Waves::kJonswap;
    ok = ReadPositive(r.Need("hs", "the significant wave height such as '5 m'"), Dimension::kLength,
                      r.What("hs"), e.hs) &&
         ok;
    ok = ReadPositive(r.Need("tp", "the peak period such as '10.5 s'"), Dimension::kTime,
                      r.What("tp"), e.tp) &&
         ok;
    e.gamma = ok ? DnvGamma(e.hs, e.tp) : 1.0;
    if (const DocNode* g = r.Get("gamma")) {
      double gamma = 0.0;
      if (ReadQuantity(g, Dimension::kDimensionless, r.What("gamma"), gamma)) {
        if (gamma >= 1.0 && gamma <= 7.0) {
          e.gamma = gamma;
        } else {
          Error(g->loc, r.What("gamma") +
                            ": expected a peak enhancement factor from 1 (Pierson-Moskowitz) to "
                            "7, got " +
                            Quote(g->scalar));
          ok = false;
        }
      }
    }
    if (const DocNode* s = r.Get("spreading")) {
      double spreading = 0.0;
      if (ReadQuantity(s, Dimension::kDimensionless, r.What("spreading"), spreading)) {
        if (spreading >= 1.0 && spreading <= 100.0) {
          e.spreading = spreading;
        } else {
          Error(s->loc, r.What("spreading") +
                            ": expected a cos-2s exponent s from 1 to 100 (leave it out for a "
                            "long-crested sea), got " +
                            Quote(s->scalar));
          ok = false;
        }
      }
    }
  }
  r.Finish();
  return ok;
}

// DNV-RP-C205 3.5.5.5 (engine/waves/spectrum.h DnvDefaultGamma; the compile layer sits below
// waves, so the rule is stated here too and a test holds the two together).
double Compiler::DnvGamma(double hs, double tp) {
  const double r = tp / std::sqrt(hs);
  if (r <= 3.6) return 5.0;
  if (r >= 5.0) return 1.0;
  return std::exp(5.75 - 1.15 * r);
}

void Compiler::ReadRaoSource(const DocNode* n, const DocNode* reference) {
  Environment& e = model_.environment;
  MapReader r(*this, n, "environment: rao");
  if (!r.valid()) return;
  e.rao_loc = n->loc;
  const DocNode* file = r.Get("file");
  const DocNode* method = r.Get("method");
  if (!OneRaoSource(n, "environment: rao", file, method)) {
    r.Finish();
    return;
  }
  if (file != nullptr) {
    ReadRaoFile(r, file, e.rao, e.rao_file, e.ulen, e.rao_loc);
    if (reference != nullptr) {
      ReadVector3(reference, Dimension::kLength, "environment: reference", e.reference);
    }
    r.Finish();
    return;
  }
  ReadBoxBarge(r, method, reference);
}

bool Compiler::OneRaoSource(const DocNode* n, const std::string& what, const DocNode* file,
                            const DocNode* method) {
  if ((file == nullptr) != (method == nullptr)) return true;
  Error(n->loc, what +
                    ": expected either 'file' (a WAMIT .4 or CSV RAO table) or 'method: "
                    "box_barge', found " +
                    (file ? "both" : "neither"));
  return false;
}

bool Compiler::ReadRaoFile(MapReader& r, const DocNode* file, RaoSource& kind, std::string& path,
                           double& ulen, SourceLoc& loc) {
  std::string name;
  if (!ReadString(file, r.What("file"), name)) return false;
  const fs::path p = (fs::path(file->loc.file).parent_path() / name).lexically_normal();
  const std::string ext = p.extension().string();
  std::error_code ec;
  bool ok = false;
  if (ext != ".4" && ext != ".csv") {
    Error(file->loc, r.What("file") +
                         ": expected a WAMIT '.4' file or a '.csv' RAO table, "
                         "got " +
                         Quote(name));
  } else if (!fs::is_regular_file(p, ec)) {
    Error(file->loc, r.What("file") + ": cannot read " + Quote(p.string()));
  } else {
    path = p.string();
    kind = ext == ".4" ? RaoSource::kWamit4 : RaoSource::kCsv;
    loc = file->loc;
    ok = true;
  }
  if (const DocNode* u = r.Get("ulen")) {
    if (ext != ".4") {
      Error(u->loc, r.What("ulen") + ": only a WAMIT '.4' file has a length scale");
      ok = false;
    } else {
      ok = ReadPositive(u, Dimension::kLength, r.What("ulen"), ulen) && ok;
    }
  }
  return ok;
}

void Compiler::ReadBoxBarge(MapReader& r, const DocNode* method, const DocNode* reference) {
  Environment& e = model_.environment;
  std::string name;
  if (!ReadString(method, r.What("method"), name)) return;
  if (name != "box_barge") {
    Error(method->loc, r.What("method") +
                           ": expected 'box_barge' (the simplified RAOs of a box "
                           "hull), got " +
                           Quote(name) + Suggest(name, {"box_barge"}));
    return;
  }
  e.rao = Environment::RaoSource::kBoxBarge;
  const Vessel& v = model_.vessel;
  if (!(v.hull_size.x() > 0.0)) {
    Error(method->loc, r.What("method") +
                           ": box_barge takes the hull's length, beam and depth from "
                           "vessel.hull, which the scene does not give");
  } else {
    HullCrossesWaterline(v.hull_size, v.hull_center, method->loc, r.What("method"),
                         "the vessel frame", "vessel.hull");
    e.reference = Vector3d(v.hull_center.x(), v.hull_center.y(), 0.0);
  }
  ReadBargeCoefficients(r, e.kg, e.roll_gyradius, e.pitch_gyradius, e.heave_damping, e.roll_damping,
                        e.pitch_damping);
  if (reference != nullptr) {
    Error(reference->loc,
          "environment: reference: the box barge's RAOs are about its waterplane centre; a "
          "reference point is given only with an RAO file");
  }
  r.Finish();
}

bool Compiler::HullCrossesWaterline(const Vector3d& size, const Vector3d& center,
                                    const SourceLoc& loc, const std::string& what,
                                    const std::string& frame, const std::string& hull) {
  const double keel = center.z() - 0.5 * size.z();
  const double top = center.z() + 0.5 * size.z();
  if (keel < 0.0 && top > 0.0) return true;
  Error(loc, what + ": box_barge needs the hull to cross the waterline (z = 0 of " + frame +
                 "), but " + hull + " spans z = " + std::to_string(keel) + " m to " +
                 std::to_string(top) + " m");
  return false;
}

void Compiler::ReadBargeCoefficients(MapReader& r, double& kg, double& roll_gyradius,
                                     double& pitch_gyradius, double& heave_damping,
                                     double& roll_damping, double& pitch_damping) {
  const DocNode* k = r.Need("kg", "the centre of gravity above the keel, such as '14 m'");
  ReadPositive(k, Dimension::kLength, r.What("kg"), kg);
  if (const DocNode* g = r.Get("roll_gyradius")) {
    ReadPositive(g, Dimension::kLength, r.What("roll_gyradius"), roll_gyradius);
  }
  if (const DocNode* g = r.Get("pitch_gyradius")) {
    ReadPositive(g, Dimension::kLength, r.What("pitch_gyradius"), pitch_gyradius);
  }
  const auto damping = [&](const char* key, double& out) {
    const DocNode* d = r.Get(key);
    double value = 0.0;
    if (d == nullptr || !ReadPositive(d, Dimension::kDimensionless, r.What(key), value)) return;
    if (value >= 1.0) {
      Error(d->loc, r.What(key) +
                        ": expected a fraction of critical damping below 1 (such as "
                        "'15 %'), got " +
                        Quote(d->scalar));
      return;
    }
    out = value;
  };
  damping("heave_damping", heave_damping);
  damping("roll_damping", roll_damping);
  damping("pitch_damping", pitch_damping);
}

void Compiler::ReadTargets(const DocNode* n) {
  if (!n->IsMap() || n->entries.empty()) {
    Error(n->loc, "environment: targets: expected a mapping of target vessels by name, found " +
                      n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) ReadTarget(e);
}

void Compiler::ReadTarget(const DocNode::Entry& entry) {
  const std::string context = "environment: target " + Quote(entry.key);
  MapReader r(*this, &entry.value, context);
  if (!r.valid()) return;
  TargetVessel t;
  t.name = entry.key;
  t.loc = entry.key_loc;
  const DocNode* at =
      r.Need("at", "its origin in the crane vessel's mean frame, such as [0 m, 40 m, 0 m]");
  if (at != nullptr) ReadVector3(at, Dimension::kLength, r.What("at"), t.at);
  if (const DocNode* h = r.Get("heading")) {
    ReadQuantity(h, Dimension::kAngle, r.What("heading"), t.heading);
  }
  const DocNode* rao =
      r.Need("rao", "its RAOs: {file: NAME.4}, {file: NAME.csv} or {method: box_barge, kg: ...}");
  const DocNode* file = nullptr;
  const DocNode* method = nullptr;
  if (rao != nullptr) {
    MapReader q(*this, rao, r.What("rao"));
    if (q.valid()) {
      t.rao_loc = rao->loc;
      file = q.Get("file");
      method = q.Get("method");
      if (!OneRaoSource(rao, r.What("rao"), file, method)) {
        file = method = nullptr;  // and its other keys are not called unknown
      } else if (file != nullptr) {
        ReadRaoFile(q, file, t.rao, t.rao_file, t.ulen, t.rao_loc);
        q.Finish();
      } else {
        std::string name;
        if (ReadString(method, q.What("method"), name) && name != "box_barge") {
          Error(method->loc, q.What("method") + ": expected 'box_barge', got " + Quote(name) +
                                 Suggest(name, {"box_barge"}));
        }
        ReadBargeCoefficients(q, t.kg, t.roll_gyradius, t.pitch_gyradius, t.heave_damping,
                              t.roll_damping, t.pitch_damping);
        q.Finish();
      }
    }
  }
  // A file's RAOs are the vessel: it needs no hull, and the point they are about is stated.
  // The box barge's come from its hull and are about its waterplane centre.
  const char* only_barge = ": only the box-barge method reads the hull; RAOs from a file need none";
  double deck = 0.0;
  if (const DocNode* d = r.Get("deck_height")) {
    if (file != nullptr) {
      Error(d->loc, r.What("deck_height") + only_barge);
    } else {
      ReadQuantity(d, Dimension::kLength, r.What("deck_height"), deck);
    }
  }
  if (file != nullptr) {
    if (const DocNode* hull = r.Get("hull")) Error(hull->loc, r.What("hull") + only_barge);
    if (const DocNode* ref = r.Get("reference")) {
      ReadVector3(ref, Dimension::kLength, r.What("reference"), t.reference);
    }
  } else {
    if (const DocNode* ref = r.Get("reference")) {
      Error(ref->loc, r.What("reference") +
                          ": the box barge's RAOs are about its waterplane centre; a reference "
                          "point goes with RAOs from a file");
    }
    const DocNode* hull = r.Need("hull", "its box hull {length, beam, depth, center}");
    if (hull != nullptr) ReadHull(hull, r.What("hull"), deck, t.hull_size, t.hull_center);
    if (hull != nullptr && method != nullptr && t.hull_size.x() > 0.0 && t.hull_size.y() > 0.0 &&
        t.hull_size.z() > 0.0) {
      HullCrossesWaterline(t.hull_size, t.hull_center, hull->loc, r.What("hull"), "its frame",
                           "its hull");
    }
  }
  r.Finish();
  model_.environment.targets.push_back(t);
}

}  // namespace detail
}  // namespace liftplan

namespace liftplan {
namespace detail {

bool Compiler::ReadCompensationReference(const DocNode* n, const std::string& what,
                                         HeaveCompensation& c) {
  if (n->IsScalar()) {
    if (n->scalar == "earth") return true;
    Error(n->loc,
          what + ": expected 'earth' or {target: NAME, point: [x, y, z]}, got " + Quote(n->scalar));
    return false;
  }
  MapReader r(*this, n, what);
  if (!r.valid()) return false;
  bool ok = true;
  std::string name;
  const DocNode* t = r.Need("target", "the name of a target vessel of the environment");
  if (t != nullptr && ReadString(t, r.What("target"), name)) {
    const std::vector<TargetVessel>& targets = model_.environment.targets;
    std::vector<std::string> names;
    for (size_t i = 0; i < targets.size(); ++i) {
      names.push_back(targets[i].name);
      if (targets[i].name == name) c.target = static_cast<int>(i);
    }
    if (c.target < 0) {
      Error(t->loc, r.What("target") + ": expected a target of environment: targets, got " +
                        Quote(name) + Suggest(name, names));
      ok = false;
    }
  } else {
    ok = false;
  }
  const DocNode* p =
      r.Need("point", "a point of the target's deck, its frame, such as [0 m, 0 m, 3 m]");
  ok = p != nullptr && ReadVector3(p, Dimension::kLength, r.What("point"), c.target_point) && ok;
  r.Finish();
  return ok;
}

bool IsHeaveCompensation(const DocNode& n) {
  if (!n.IsMap()) return false;
  const DocNode* type = n.Find("type");
  return type != nullptr && type->IsScalar() && type->scalar == "heave_compensation";
}

void Compiler::ReadHeaveCompensation(int crane, const DocNode::Entry& e,
                                     const std::string& context) {
  MapReader r(*this, &e.value, context);
  if (!r.valid()) return;
  r.Get("type");
  HeaveCompensation c;
  c.name = model_.cranes[crane].name + "." + e.key;
  c.crane = crane;
  c.loc = e.key_loc;
  bool ok = true;
  const DocNode* hook = r.Get("hook");
  const DocNode* load = r.Get("load");
  if ((hook == nullptr) == (load == nullptr)) {
    Error(e.value.loc, context +
                           ": expected either 'hook' or 'load', the body whose height it "
                           "holds, found " +
                           (hook ? "both" : "neither"));
    ok = false;
  } else if (ResolveBody(hook ? hook : load, crane, r.What(hook ? "hook" : "load"), false,
                         c.body)) {
    const BodyRole want = hook ? BodyRole::kHook : BodyRole::kLoad;
    if (model_.bodies[c.body].role != want) {
      Error((hook ? hook : load)->loc,
            r.What(hook ? "hook" : "load") + ": " + Quote(model_.bodies[c.body].name) + " is a " +
                RoleNoun(model_.bodies[c.body].role) + ", not a " + (hook ? "hook" : "load"));
      ok = false;
    }
  } else {
    ok = false;
  }
  const DocNode* act = r.Need("actuator", "the winch or luffing cylinder it drives");
  const DocNode* conversion = r.Get("conversion");
  if (act != nullptr && ResolveActuator(act, crane, r.What("actuator"), c.actuator)) {
    const Actuator& a = model_.actuators[c.actuator];
    if (a.kind == Actuator::Kind::kWinch) {
      int parts = 1;
      for (const Rope& rope : model_.ropes) {
        if (!rope.path.empty() && rope.path.front().kind == RopePoint::Kind::kWinch &&
            rope.path.front().index == c.actuator) {
          parts = rope.parts;
        }
      }
      c.conversion = -1.0 / parts;  // paying out lowers the hook by 1 / parts
      if (conversion != nullptr) {
        Error(conversion->loc, r.What("conversion") +
                                   ": a winch's is its reeving's (-1 / parts); give a "
                                   "conversion only for a cylinder");
        ok = false;
      }
    } else if (a.kind == Actuator::Kind::kCylinder) {
      if (conversion == nullptr) {
        Error(act->loc, r.What("actuator") +
                            ": a cylinder needs 'conversion', the change of the hook's height "
                            "per metre of stroke (FEDEM's conversion factor), such as 3.2");
        ok = false;
      } else {
        ok = ReadQuantity(conversion, Dimension::kDimensionless, r.What("conversion"),
                          c.conversion) &&
             ok;
        if (ok && c.conversion == 0.0) {
          Error(conversion->loc, r.What("conversion") + ": expected a non-zero factor");
          ok = false;
        }
      }
    } else {
      Error(act->loc, r.What("actuator") + ": expected a winch or a cylinder, got the " +
                          ActuatorKindName(a.kind) + " " + Quote(a.name));
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const DocNode* ref = r.Get("reference")) {
    ok = ReadCompensationReference(ref, r.What("reference"), c) && ok;
  }
  const auto non_negative = [&](const char* key, Dimension d, double& out) {
    if (const DocNode* x = r.Get(key)) ok = ReadNonNegative(x, d, r.What(key), out) && ok;
  };
  non_negative("kp", Dimension::kDimensionless, c.kp);
  non_negative("ti", Dimension::kTime, c.ti);
  non_negative("td", Dimension::kTime, c.td);
  non_negative("delay", Dimension::kTime, c.delay);
  non_negative("feed_forward", Dimension::kDimensionless, c.feed_forward);
  non_negative("max_power", Dimension::kPower, c.max_power);
  if (const DocNode* x = r.Get("active")) {
    if (x->IsScalar() && (x->scalar == "true" || x->scalar == "false")) {
      c.active = x->scalar == "true";
    } else {
      Error(x->loc, r.What("active") + ": expected true or false, got " + x->Describe());
      ok = false;
    }
  }
  r.Finish();
  if (!model_.environment.present) {
    Error(e.key_loc, context +
                         ": heave compensation acts in a sea state, and the scene has no "
                         "environment");
    ok = false;
  }
  for (const HeaveCompensation& other : model_.heave_compensators) {
    if (ok && other.actuator == c.actuator) {
      Error(e.key_loc, context + ": the actuator " + Quote(model_.actuators[c.actuator].name) +
                           " is already driven by " + Quote(other.name));
      ok = false;
    }
  }
  if (ok) model_.heave_compensators.push_back(c);
}

}  // namespace detail
}  // namespace liftplan
