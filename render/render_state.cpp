// The render state of a statics result: poses, rope spans and the labels of hook loads, rope
// utilisation and slack lines.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/io/format.h"
#include "engine/model/kinematics.h"
#include "engine/model/rope_path.h"
#include "engine/statics/hook_load.h"
#include "render/renderer.h"

namespace liftplan {

RenderState MakeRenderState(const SceneModel& model, const StaticsResult& statics,
                            const std::string& title) {
  return MakeRenderState(model, StateOf(statics), title);
}

RenderState MakeRenderState(const SceneModel& model, const SceneState& statics,
                            const std::string& title) {
  RenderState s;
  s.poses = statics.poses;
  s.title = title;
  s.body_highlight.assign(model.bodies.size(), false);
  s.rope_highlight.assign(model.ropes.size(), false);
  const Kinematics kin(model);
  s.ropes.resize(model.ropes.size());
  for (size_t r = 0; r < model.ropes.size(); ++r) {
    RenderState::RopeLine& line = s.ropes[r];
    const RopeState* rs = r < statics.ropes.size() ? &statics.ropes[r] : nullptr;
    line.active = rs == nullptr || rs->active;
    line.slack = rs != nullptr && rs->slack;
    if (s.poses.size() != model.bodies.size()) continue;
    const std::vector<bool> hint = rs != nullptr ? rs->touched : std::vector<bool>();
    line.spans = ComputeRopePath(model, kin, model.ropes[r], s.poses, hint).spans;
  }
  // Names in labels: without the crane's prefix when the scene has one crane.
  const auto short_name = [&](const std::string& name) {
    if (model.cranes.size() != 1) return name;
    const std::string prefix = model.cranes[0].name + ".";
    return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
  };
  // The load on each hook (HookLoadOf: the crane's pull less the hook block), as the load
  // charts take it.
  std::string hooks;
  if (s.poses.size() == model.bodies.size() && statics.ropes.size() == model.ropes.size()) {
    std::vector<RopePath> paths(model.ropes.size());
    for (size_t r = 0; r < model.ropes.size(); ++r) paths[r].spans = s.ropes[r].spans;
    for (const HookLoad& h : HookLoadsOf(model, statics, paths)) {
      const std::string name = short_name(model.bodies[h.hook].name);
      const std::string text = FormatMass(h.load_kg);
      hooks += (hooks.empty() ? "" : ", ") + name + " " + text;
      s.tags.push_back({h.hook, name + "  " + text});
    }
  }
  if (!hooks.empty()) s.lines.push_back("Hook loads: " + hooks);
  // Rope utilisation and slack lines.
  std::string use, slack;
  for (size_t r = 0; r < model.ropes.size() && r < statics.ropes.size(); ++r) {
    const Rope& rope = model.ropes[r];
    const RopeState& rs = statics.ropes[r];
    if (!rs.active || rope.kind == Rope::Kind::kTugger) continue;
    if (rope.mbl > 0.0) {
      use += (use.empty() ? "" : ", ") + short_name(rope.name) + " " +
             FormatFixed(100.0 * rs.line_tension / rope.mbl, 1) + " %";
    }
    if (rs.slack) slack += (slack.empty() ? "" : ", ") + short_name(rope.name);
  }
  if (!use.empty()) s.lines.push_back("Rope tension / MBL: " + use);
  if (!slack.empty()) s.lines.push_back("Slack: " + slack);
  return s;
}

}  // namespace liftplan
