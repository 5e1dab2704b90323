#include "engine/compile/scene_model.h"

#include <cmath>

namespace liftplan {

double SpeedLimit::At(double at) const {
  if (speed.empty()) return 0.0;
  if (load.size() < 2 || speed.size() != load.size()) return speed.front();
  at = std::abs(at);
  if (at <= load.front()) return speed.front();
  if (at >= load.back()) return speed.back();
  for (size_t i = 0; i + 1 < load.size(); ++i) {
    if (at <= load[i + 1]) {
      const double u = (at - load[i]) / (load[i + 1] - load[i]);
      return speed[i] + u * (speed[i + 1] - speed[i]);
    }
  }
  return speed.back();
}
namespace {

template <typename T>
int FindByName(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* BodyRoleName(BodyRole role) {
  switch (role) {
    case BodyRole::kCranePart:
      return "crane part";
    case BodyRole::kHook:
      return "hook";
    case BodyRole::kLoad:
      return "load";
    case BodyRole::kSpreaderBar:
      return "spreader bar";
    case BodyRole::kShackle:
      return "shackle";
    case BodyRole::kRigging:
      return "rigging";
  }
  return "body";
}

const char* ActuatorKindName(Actuator::Kind kind) {
  switch (kind) {
    case Actuator::Kind::kWinch:
      return "winch";
    case Actuator::Kind::kCylinder:
      return "cylinder";
    case Actuator::Kind::kSlewingGear:
      return "slewing gear";
    case Actuator::Kind::kJointDrive:
      return "joint drive";
    case Actuator::Kind::kTuggerWinch:
      return "tugger winch";
  }
  return "actuator";
}

const char* RopeKindName(Rope::Kind kind) {
  switch (kind) {
    case Rope::Kind::kRope:
      return "rope";
    case Rope::Kind::kSling:
      return "sling";
    case Rope::Kind::kGrommet:
      return "grommet";
    case Rope::Kind::kTugger:
      return "tugger";
  }
  return "rope";
}

int SceneModel::FindBody(const std::string& n) const { return FindByName(bodies, n); }
int SceneModel::FindRope(const std::string& n) const { return FindByName(ropes, n); }
int SceneModel::FindController(const std::string& n) const { return FindByName(controllers, n); }
int SceneModel::FindActuator(const std::string& n) const { return FindByName(actuators, n); }

int SceneModel::FreeDofCount() const {
  int n = 0;
  for (const Body& b : bodies) {
    n += 6 - b.primary.SuppressedCount();
    for (const Coupling& c : b.extra) n -= c.SuppressedCount();
  }
  return n;
}

bool IsDrivenCrane(const SceneModel& m, int crane) {
  const auto on_crane_or_vessel = [&](int b) {
    return b == kVessel || (m.bodies[b].role == BodyRole::kCranePart && m.bodies[b].crane == crane);
  };
  bool any = false;
  for (const Body& body : m.bodies) {
    if (body.role != BodyRole::kCranePart || body.crane != crane) continue;
    any = true;
    if (!body.extra.empty()) return false;
    for (const DofMode& d : body.primary.dofs) {
      if (d.kind == DofMode::Kind::kFree) return false;
      if (d.kind != DofMode::Kind::kActuated) continue;
      const Actuator::Kind k = m.actuators[d.actuator].kind;
      if (k != Actuator::Kind::kJointDrive && k != Actuator::Kind::kSlewingGear) return false;
    }
  }
  if (!any) return false;
  for (const Rope& rope : m.ropes) {
    if (rope.kind == Rope::Kind::kTugger) continue;
    bool moved = false;
    for (const RopePoint& p : rope.path) moved = moved || !on_crane_or_vessel(p.body);
    if (!moved) return false;
  }
  for (const Actuator& a : m.actuators) {
    if (a.kind == Actuator::Kind::kCylinder && on_crane_or_vessel(a.body) &&
        on_crane_or_vessel(a.to_body)) {
      return false;
    }
  }
  for (const Body& body : m.bodies) {
    if (body.role == BodyRole::kCranePart) continue;
    for (size_t i = 0; i <= body.extra.size(); ++i) {
      const Coupling& k = i == 0 ? body.primary : body.extra[i - 1];
      if (k.SuppressedCount() == 6 && k.parent != kVessel && on_crane_or_vessel(k.parent)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace liftplan
