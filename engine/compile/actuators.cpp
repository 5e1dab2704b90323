// Actuators: winches, cylinders, slewing gears and joint drives.
#include <string>

#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

void Compiler::DeclareActuators(const DocNode* n, int crane, const std::string& crane_context) {
  if (n == nullptr) return;
  if (!n->IsMap()) {
    Error(n->loc, crane_context + ": actuators: expected a mapping of actuator names, found " +
                      n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) {
    const std::string context = crane_context + ", actuator " + Quote(e.key);
    if (!IsIdentifier(e.key)) {
      Error(e.key_loc, context + ": expected a name (letters, digits, '_' or '-')");
      continue;
    }
    Actuator a;
    a.name = model_.cranes[crane].name + "." + e.key;
    a.crane = crane;
    a.loc = e.key_loc;
    if (model_.FindActuator(a.name) >= 0) {
      Error(e.key_loc, context + ": the name " + Quote(a.name) + " is already used");
      continue;
    }
    model_.actuators.push_back(a);
    actuator_decls_.push_back(ActuatorDecl{&e.value, context, e.key});
  }
}

void Compiler::ReadSpeed(const DocNode* n, const std::string& what, Dimension speed_dim,
                         Dimension load_dim, SpeedLimit& out) {
  if (n == nullptr) return;
  if (n->IsScalar()) {
    double v = 0.0;
    if (ReadPositive(n, speed_dim, what, v)) {
      out.load = {0.0};
      out.speed = {v};
    }
    return;
  }
  MapReader r(*this, n, what);
  if (!r.valid()) return;
  const DocNode* load =
      r.Need("load", "a list of loads such as [0 " +
                         std::string(load_dim == Dimension::kForce ? "kN" : "kN*m") + ", ...]");
  const DocNode* speed = r.Need("speed", "a list of speeds, one per load");
  r.Finish();
  std::vector<double> loads, speeds;
  if (!ReadQuantityList(load, load_dim, r.What("load"), loads)) return;
  if (!ReadQuantityList(speed, speed_dim, r.What("speed"), speeds)) return;
  if (!CheckIncreasing(load, r.What("load"), loads)) return;
  if (loads.size() != speeds.size()) {
    Error(speed->loc, r.What("speed") + ": expected " + std::to_string(loads.size()) +
                          " speeds, one per load, got " + std::to_string(speeds.size()));
    return;
  }
  for (size_t i = 0; i < speeds.size(); ++i) {
    if (!(speeds[i] > 0.0)) {
      Error(speed->items[i].loc,
            r.What("speed") + ": expected positive speeds, got " + Quote(speed->items[i].scalar));
      return;
    }
  }
  out.load = loads;
  out.speed = speeds;
}

bool Compiler::ReadRange(const DocNode* n, Dimension d, const std::string& what, double& lo,
                         double& hi) {
  std::vector<double> v;
  if (!ReadQuantityList(n, d, what, v)) return false;
  if (v.size() != 2 || !(v[1] > v[0])) {
    Error(n->loc, what + ": expected [min, max] with min below max, got " +
                      (v.size() != 2 ? std::to_string(v.size()) + " values" : "max <= min"));
    return false;
  }
  lo = v[0];
  hi = v[1];
  return true;
}

void Compiler::ReadAcceleration(MapReader& r, Dimension dim, Actuator& a) {
  if (const DocNode* n = r.Get("acceleration")) {
    ReadPositive(n, dim, r.What("acceleration"), a.acceleration);
  }
}

void Compiler::ReadActuator(int index) {
  Actuator& a = model_.actuators[index];
  const ActuatorDecl& decl = actuator_decls_[index];
  MapReader r(*this, decl.node, decl.context);
  if (!r.valid()) return;
  const DocNode* type = r.Need("type", "winch, cylinder, slewing_gear or joint_drive");
  std::string t;
  if (type != nullptr && ReadString(type, r.What("type"), t)) {
    if (t == "winch")
      a.kind = Actuator::Kind::kWinch;
    else if (t == "cylinder")
      a.kind = Actuator::Kind::kCylinder;
    else if (t == "slewing_gear")
      a.kind = Actuator::Kind::kSlewingGear;
    else if (t == "joint_drive")
      a.kind = Actuator::Kind::kJointDrive;
    else {
      Error(type->loc, r.What("type") +
                           ": expected winch, cylinder, slewing_gear or "
                           "joint_drive, got " +
                           Quote(t) +
                           Suggest(t, {"winch", "cylinder", "slewing_gear", "joint_drive"}));
      r.Finish();
      return;
    }
  } else {
    r.Finish();
    return;
  }
  const DocNode* speed = r.Need("speed", "the speed limit, or {load: [...], speed: [...]}");
  switch (a.kind) {
    case Actuator::Kind::kWinch: {
      const DocNode* body = r.Need("body", "the body carrying the drum");
      const DocNode* vertex = r.Need("vertex", "the drum vertex on that body");
      if (body != nullptr && ResolveBody(body, a.crane, r.What("body"), true, a.body) &&
          vertex != nullptr) {
        ResolveVertex(vertex, a.body, r.What("vertex"), a.vertex);
      }
      // Drum torque and rope layers are not modelled: a drum diameter would change nothing.
      if (r.Get("diameter") != nullptr) {
        for (const DocNode::Entry& e : decl.node->entries) {
          if (e.key != "diameter") continue;
          Error(e.key_loc, r.What("diameter") +
                               ": not supported yet: drum torque and rope layers are not "
                               "modelled, so a drum diameter would change no result; remove it");
        }
      }
      ReadSpeed(speed, r.What("speed"), Dimension::kSpeed, Dimension::kForce, a.speed);
      ReadAcceleration(r, Dimension::kAcceleration, a);
      break;
    }
    case Actuator::Kind::kCylinder: {
      const bool from_ok = ReadBodyVertex(r.Need("from", "{body, vertex} of the barrel end"),
                                          a.crane, r.What("from"), true, a.body, a.vertex);
      const bool to_ok = ReadBodyVertex(r.Need("to", "{body, vertex} of the rod end"), a.crane,
                                        r.What("to"), true, a.to_body, a.to_vertex);
      if (from_ok && to_ok && a.body == a.to_body) {
        Error(decl.node->loc, decl.context +
                                  ": expected a cylinder between two bodies, both "
                                  "ends are on " +
                                  Quote(BodyName(a.body)));
      }
      const DocNode* stroke = r.Need("stroke", "[min, max] cylinder length");
      if (stroke != nullptr) {
        if (ReadRange(stroke, Dimension::kLength, r.What("stroke"), a.min, a.max) && a.min <= 0) {
          Error(stroke->loc, r.What("stroke") + ": expected a positive minimum length");
        }
      }
      ReadSpeed(speed, r.What("speed"), Dimension::kSpeed, Dimension::kForce, a.speed);
      ReadAcceleration(r, Dimension::kAcceleration, a);
      break;
    }
    case Actuator::Kind::kSlewingGear:
    case Actuator::Kind::kJointDrive: {
      if (const DocNode* range = r.Get("range")) {
        ReadRange(range, Dimension::kAngle, r.What("range"), a.min, a.max);
      }
      ReadSpeed(speed, r.What("speed"), Dimension::kAngularSpeed, Dimension::kMoment, a.speed);
      ReadAcceleration(r, Dimension::kAngularAcceleration, a);
      break;
    }
    case Actuator::Kind::kTuggerWinch:  // made for a tugger, never written in `actuators`
      break;
  }
  r.Finish();
}

}  // namespace detail
}  // namespace liftplan
