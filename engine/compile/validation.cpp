// Whole-model checks: actuator and target use, hooks that carry their load charts, and the
// determinacy of every body.
#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <string>

#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

void Compiler::CheckActuatorUse() {
  std::vector<int> uses(model_.actuators.size(), 0);
  for (const DofUse& u : dof_users_) {
    const Actuator& a = model_.actuators[u.actuator];
    ++uses[u.actuator];
    if (a.kind == Actuator::Kind::kWinch || a.kind == Actuator::Kind::kCylinder) {
      Error(u.loc, u.what + ": " + Quote(a.name) + " is a " +
                       (a.kind == Actuator::Kind::kWinch ? "winch" : "cylinder") +
                       ", which drives through its rope or its two vertices; leave this DOF "
                       "free");
    } else if (a.kind == Actuator::Kind::kSlewingGear && u.dof < 3) {
      Error(u.loc, u.what + ": slewing gear " + Quote(a.name) +
                       " turns a rotational DOF "
                       "(rx, ry or rz), not " +
                       kDofNames[u.dof]);
    } else if (uses[u.actuator] == 2) {
      Error(u.loc, u.what + ": " + Quote(a.name) +
                       " already drives another DOF; give each "
                       "DOF its own actuator");
    }
  }
  std::vector<bool> winch_used(model_.actuators.size(), false);
  for (const Rope& r : model_.ropes) {
    for (const RopePoint& p : r.path) {
      if (p.kind == RopePoint::Kind::kWinch) winch_used[p.index] = true;
    }
  }
  for (size_t i = 0; i < model_.actuators.size(); ++i) {
    const Actuator& a = model_.actuators[i];
    const bool joint_kind =
        a.kind == Actuator::Kind::kSlewingGear || a.kind == Actuator::Kind::kJointDrive;
    if (joint_kind && uses[i] == 0) {
      Error(a.loc, actuator_decls_[i].context +
                       ": drives no DOF; name it in a body's joint, "
                       "such as 'joint: {rz: " +
                       actuator_decls_[i].short_name + "}'");
    }
    if (a.kind == Actuator::Kind::kWinch && !winch_used[i]) {
      Error(a.loc, actuator_decls_[i].context + ": no rope starts or ends at this winch");
    }
  }
}

// A target vessel moves only the reference of a heave compensator: one nothing holds to would
// be read and then do nothing.
void Compiler::CheckTargetUse() {
  const std::vector<TargetVessel>& targets = model_.environment.targets;
  for (size_t i = 0; i < targets.size(); ++i) {
    bool used = false;
    for (const HeaveCompensation& c : model_.heave_compensators) {
      used = used || c.target == static_cast<int>(i);
    }
    if (used) continue;
    Error(targets[i].loc, "environment: target " + Quote(targets[i].name) +
                              ": no heave_compensation controller holds to it; a target is the "
                              "reference of one, 'reference: {target: " +
                              targets[i].name + ", point: [x, y, z]}'");
  }
}

// A load chart reads the load that the crane carries through its hook (the hoist tackle between
// the hook and a crane part, or a coupling to one: engine/statics/hook_load.h). A hook that hangs
// from something else, such as a block that is rigging, would read no load and pass its chart.
void Compiler::CheckChartHooks() {
  const auto crane_part = [&](int body) {
    return body != kVessel && model_.bodies[body].role == BodyRole::kCranePart;
  };
  for (const LoadChart& chart : model_.load_charts) {
    const Body& hook = model_.bodies[chart.hook];
    bool carried = crane_part(hook.primary.parent);
    for (const Coupling& x : hook.extra) carried = carried || crane_part(x.parent);
    for (const Rope& r : model_.ropes) {
      if (r.kind != Rope::Kind::kRope) continue;
      bool on_hook = false, on_crane = false;
      for (const RopePoint& p : r.path) {
        on_hook = on_hook || p.body == chart.hook;
        on_crane = on_crane || crane_part(p.body);
      }
      carried = carried || (on_hook && on_crane);
    }
    if (!carried) {
      Error(chart.loc, "load chart " + Quote(hook.name) +
                           ": expected a hook that hangs from its crane (a crane rope over a "
                           "crane part, or a coupling to one), found none: the chart would read "
                           "no load");
    }
  }
}

void Compiler::CheckDeterminacy() {
  const int n = static_cast<int>(model_.bodies.size());
  for (int i = 0; i < n; ++i) {
    const Body& b = model_.bodies[i];
    int total = b.primary.SuppressedCount();
    std::string parts =
        std::to_string(b.primary.SuppressedCount()) + " to " + Quote(BodyName(b.primary.parent));
    for (const Coupling& c : b.extra) {
      total += c.SuppressedCount();
      parts += ", " + std::to_string(c.SuppressedCount()) + " to " + Quote(BodyName(c.parent));
    }
    if (total > 6) {
      Error(b.loc, body_decls_[i].context + ": over-determined: its couplings suppress " +
                       std::to_string(total) + " DOF (" + parts +
                       "), a body can take at most 6; free "
                       "the rotations of one coupling ('joint: pinned') or remove a coupling");
    }
  }

  // Union-find over bodies and the vessel (index n).
  std::vector<int> root(n + 1);
  std::iota(root.begin(), root.end(), 0);
  std::function<int(int)> find = [&](int x) { return root[x] == x ? x : root[x] = find(root[x]); };
  const auto id = [&](int body) { return body == kVessel ? n : body; };
  const auto unite = [&](int a, int b) { root[find(id(a))] = find(id(b)); };
  const auto holds_translation = [](const Coupling& c) {
    return c.dofs[kX].Suppressed() && c.dofs[kY].Suppressed() && c.dofs[kZ].Suppressed();
  };
  for (int i = 0; i < n; ++i) {
    const Body& b = model_.bodies[i];
    if (holds_translation(b.primary)) unite(i, b.primary.parent);
    for (const Coupling& c : b.extra) {
      if (holds_translation(c)) unite(i, c.parent);
    }
  }
  for (const Rope& r : model_.ropes) {
    if (r.kind == Rope::Kind::kTugger) continue;
    for (size_t k = 1; k < r.path.size(); ++k) unite(r.path[k - 1].body, r.path[k].body);
  }
  for (const Actuator& a : model_.actuators) {
    if (a.kind == Actuator::Kind::kCylinder) unite(a.body, a.to_body);
  }
  for (int i = 0; i < n; ++i) {
    if (!model_.bodies[i].supports.vertices.empty()) unite(i, kVessel);
  }
  std::map<int, std::vector<int>> unheld;  // by group root, bodies in file order
  for (int i = 0; i < n; ++i) {
    if (find(i) != find(n)) unheld[find(i)].push_back(i);
  }
  std::vector<std::vector<int>> groups;
  for (auto& [group_root, members] : unheld) groups.push_back(members);
  std::sort(groups.begin(), groups.end());
  for (const std::vector<int>& members : groups) {
    std::string names;
    for (int m : members) names += (names.empty() ? "" : ", ") + Quote(model_.bodies[m].name);
    const int first = members.front();
    const Coupling& c = model_.bodies[first].primary;
    std::string free;
    for (int d = 0; d < 6; ++d) {
      if (!c.dofs[d].Suppressed()) free += (free.empty() ? "" : ", ") + std::string(kDofNames[d]);
    }
    Error(model_.bodies[first].loc,
          body_decls_[first].context + ": under-determined: nothing holds " +
              (members.size() == 1 ? "it" : "the bodies " + names) + " (free DOF " + free +
              "); expected a coupling that fixes its translations, a rope, a sling, a "
              "cylinder or supports leading to the vessel");
  }
}

}  // namespace detail
}  // namespace liftplan
