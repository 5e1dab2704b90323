// What the time-domain engine (engine/physics/scene_world.cpp) can build, refused where it
// was written so that every command refuses the same scenes: closed loops and multi-DOF joints
// on crane parts, mixed or actuated couplings of hooks, loads and rigging, rope and cylinder
// rows over the wrong number of multibodies.
#include <algorithm>
#include <functional>
#include <numeric>
#include <string>

#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

std::string Compiler::CouplingContext(int body, int index) const {
  const Body& b = model_.bodies[body];
  if (index == 0) return body_decls_[body].context;
  const Coupling& c = b.extra[static_cast<size_t>(index - 1)];
  return body_decls_[body].context + ": couplings." + c.name.substr(b.name.size() + 1);
}

const Coupling& Compiler::CouplingOf(int body, int index) const {
  return index == 0 ? model_.bodies[body].primary
                    : model_.bodies[body].extra[static_cast<size_t>(index - 1)];
}

bool Compiler::IsPinned(const Coupling& c) {
  return c.dofs[kX].Suppressed() && c.dofs[kY].Suppressed() && c.dofs[kZ].Suppressed() &&
         !c.dofs[kRx].Suppressed() && !c.dofs[kRy].Suppressed() && !c.dofs[kRz].Suppressed();
}

bool Compiler::OnCraneOrVessel(int body, int crane) const {
  return body == kVessel ||
         (model_.bodies[body].role == BodyRole::kCranePart && model_.bodies[body].crane == crane);
}

void Compiler::CheckCranePartJoints(const std::vector<bool>& driven) {
  for (size_t i = 0; i < model_.bodies.size(); ++i) {
    const Body& b = model_.bodies[i];
    if (b.role != BodyRole::kCranePart) continue;
    for (size_t e = 0; e < b.extra.size(); ++e) {
      Error(b.extra[e].loc, CouplingContext(static_cast<int>(i), static_cast<int>(e) + 1) +
                                ": a crane part is placed by its parent alone; extra couplings "
                                "on crane parts (closed loops) are not supported yet");
    }
    if (!b.extra.empty() || driven[static_cast<size_t>(b.crane)]) continue;
    const Coupling& c = b.primary;
    const std::string crane = Quote(model_.cranes[static_cast<size_t>(b.crane)].name);
    if (c.parent != kVessel && !OnCraneOrVessel(c.parent, b.crane)) {
      const Body& p = model_.bodies[c.parent];
      Error(c.loc, body_decls_[i].context + ": parent: expected the vessel or a body of crane " +
                       crane + ", got " + RoleNoun(p.role) + " " + Quote(p.name) +
                       "; a crane part on another crane or on a hook, load or rigging is not "
                       "supported yet");
    }
    std::string moving;
    int count = 0;
    for (int d = 0; d < 6; ++d) {
      if (c.dofs[d].kind == DofMode::Kind::kFixed) continue;
      moving += (moving.empty() ? "" : ", ") + std::string(kDofNames[d]);
      ++count;
    }
    if (count > 1) {
      Error(c.joint_loc, body_decls_[i].context +
                             ": joint: expected at most one free or actuated DOF, found " +
                             std::to_string(count) + " (" + moving +
                             "); multi-DOF joints on crane parts are supported only when every "
                             "DOF of the crane is fixed or set by a joint drive or slewing gear");
    }
  }
}

void Compiler::CheckHangingCouplings() {
  for (const DofUse& u : dof_users_) {
    const Actuator& a = model_.actuators[u.actuator];
    const Body& b = model_.bodies[u.body];
    if (b.role == BodyRole::kCranePart) continue;
    if (a.kind == Actuator::Kind::kWinch || a.kind == Actuator::Kind::kCylinder) continue;
    Error(u.loc, u.what + ": expected fixed or free, got " + ActuatorKindName(a.kind) + " " +
                     Quote(a.name) + "; only crane parts take actuated DOF");
  }
  for (size_t i = 0; i < model_.bodies.size(); ++i) {
    const Body& b = model_.bodies[i];
    if (b.role == BodyRole::kCranePart) continue;
    for (size_t e = 0; e <= b.extra.size(); ++e) {
      const Coupling& c = CouplingOf(static_cast<int>(i), static_cast<int>(e));
      bool actuated = false;
      std::string fixed, free;
      for (int d = 0; d < 6; ++d) {
        actuated = actuated || c.dofs[d].kind == DofMode::Kind::kActuated;
        std::string& list = c.dofs[d].Suppressed() ? fixed : free;
        list += (list.empty() ? "" : ", ") + std::string(kDofNames[d]);
      }
      const int n = c.SuppressedCount();
      if (actuated || n == 0 || n == 6 || IsPinned(c)) continue;
      Error(c.joint_loc, CouplingContext(static_cast<int>(i), static_cast<int>(e)) +
                             ": joint: expected free, pinned (x, y, z fixed) or fixed, found " +
                             fixed + " fixed and " + free +
                             " free; other mixes are not supported yet on a " + RoleNoun(b.role));
    }
  }
}

std::vector<int> Compiler::Multibodies(const std::vector<bool>& driven) const {
  const int n = static_cast<int>(model_.bodies.size());
  std::vector<int> root(static_cast<size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  std::function<int(int)> find = [&](int x) { return root[x] == x ? x : root[x] = find(root[x]); };
  for (int i = 0; i < n; ++i) {
    const Body& b = model_.bodies[i];
    if (b.role == BodyRole::kCranePart) continue;
    for (size_t e = 0; e <= b.extra.size(); ++e) {
      const Coupling& c = CouplingOf(i, static_cast<int>(e));
      if (c.SuppressedCount() == 0 || c.parent == kVessel) continue;
      if (model_.bodies[c.parent].role == BodyRole::kCranePart) continue;
      root[find(i)] = find(c.parent);
    }
  }
  std::vector<int> multi(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const Body& b = model_.bodies[i];
    if (b.role == BodyRole::kCranePart) {
      if (!driven[static_cast<size_t>(b.crane)]) multi[i] = n + b.crane;
    } else {
      multi[i] = find(i);
    }
  }
  return multi;
}

void Compiler::CheckRowBodies(const std::vector<int>& multi) {
  const auto movable = [&](const std::vector<int>& on) {
    std::vector<int> seen, first;  // multibodies, and the first body seen on each
    for (int b : on) {
      if (b == kVessel || multi[b] < 0) continue;
      if (std::find(seen.begin(), seen.end(), multi[b]) != seen.end()) continue;
      seen.push_back(multi[b]);
      first.push_back(b);
    }
    return first;
  };
  for (size_t r = 0; r < model_.ropes.size(); ++r) {
    const Rope& rope = model_.ropes[r];
    if (rope.kind == Rope::Kind::kTugger) continue;
    std::vector<int> on;
    for (const RopePoint& p : rope.path) on.push_back(p.body);
    const std::vector<int> bodies = movable(on);
    const DocNode* path = rope_decls_[r].node->Find("path");
    const SourceLoc& loc = path != nullptr ? path->loc : rope.loc;
    if (bodies.empty()) {
      Error(loc, rope_decls_[r].context +
                     ": path: every point is on the vessel or on a crane moved by its drives "
                     "alone; expected a rope that pulls on a body that moves");
    } else if (bodies.size() > 2) {
      std::string names;
      for (int b : bodies) names += (names.empty() ? "" : ", ") + Quote(model_.bodies[b].name);
      Error(loc, rope_decls_[r].context +
                     ": path: expected points on at most two assemblies "
                     "that move apart (a crane and a hook, or two trees of "
                     "hooks, loads and rigging), found " +
                     std::to_string(bodies.size()) + " (" + names +
                     "); a rope over more is not supported yet");
    }
  }
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const Actuator& act = model_.actuators[a];
    if (act.kind != Actuator::Kind::kCylinder || !movable({act.body, act.to_body}).empty()) {
      continue;
    }
    Error(act.loc, actuator_decls_[a].context +
                       ": both ends are on the vessel or on cranes moved by their drives alone; "
                       "expected a cylinder that moves a body");
  }
}

void Compiler::CheckEngineLimits() {
  std::vector<bool> driven(model_.cranes.size());
  for (size_t c = 0; c < model_.cranes.size(); ++c)
    driven[c] = liftplan::IsDrivenCrane(model_, static_cast<int>(c));
  CheckCranePartJoints(driven);
  CheckHangingCouplings();
  CheckRowBodies(Multibodies(driven));
}

}  // namespace detail
}  // namespace liftplan
