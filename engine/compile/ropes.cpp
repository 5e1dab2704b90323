// Ropes, slings, grommets and tuggers: declarations, paths and rope data.
#include <string>

#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

void Compiler::DeclareTuggers(const DocNode* n) {
  if (n == nullptr) return;
  if (!n->IsMap()) {
    Error(n->loc, "scene: tuggers: expected a mapping of tugger names, found " + n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) {
    AddRope(e.value, e.key, e.key, -1, Rope::Kind::kTugger, "tugger " + Quote(e.key), e.key_loc);
  }
}

void Compiler::DeclareRopes(const DocNode* n, int crane, const std::string& crane_context) {
  if (n == nullptr) return;
  if (!n->IsMap()) {
    Error(n->loc,
          crane_context + ": ropes: expected a mapping of rope names, found " + n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) {
    AddRope(e.value, model_.cranes[crane].name + "." + e.key, e.key, crane, Rope::Kind::kRope,
            crane_context + ", rope " + Quote(e.key), e.key_loc);
  }
}

bool Compiler::ReadRopePoint(const DocNode* n, int crane, const std::string& what, RopePoint& p) {
  MapReader r(*this, n, what);
  if (!r.valid()) return false;
  p.loc = n->loc;
  const DocNode* winch = r.Get("winch");
  const DocNode* sheave = r.Get("sheave");
  const DocNode* thimble = r.Get("thimble");
  const DocNode* on = r.Get("on");
  r.Finish();
  const int count = (winch ? 1 : 0) + (sheave ? 1 : 0) + (thimble ? 1 : 0);
  if (count != 1) {
    Error(n->loc, what + ": expected exactly one of 'winch', 'sheave' or 'thimble', found " +
                      std::to_string(count));
    return false;
  }
  if (winch != nullptr) {
    if (on != nullptr) {
      Error(on->loc, what + ": a winch point takes no 'on' key; the winch knows its body");
      return false;
    }
    int a = -1;
    if (!ResolveActuator(winch, crane, what + ": winch", a)) return false;
    if (model_.actuators[a].kind != Actuator::Kind::kWinch) {
      Error(winch->loc, what + ": winch: expected a winch, " + Quote(model_.actuators[a].name) +
                            " is another kind of actuator");
      return false;
    }
    p.kind = RopePoint::Kind::kWinch;
    p.index = a;
    p.body = model_.actuators[a].body;
    return true;
  }
  if (on == nullptr) {
    Error(n->loc, what + ": missing key 'on' (the body that carries the " +
                      std::string(sheave ? "sheave" : "thimble") + ")");
    return false;
  }
  if (!ResolveBody(on, crane, what + ": on", thimble != nullptr, p.body)) return false;
  if (sheave != nullptr) {
    p.kind = RopePoint::Kind::kSheave;
    return ResolveSheave(sheave, p.body, what + ": sheave", p.index);
  }
  p.kind = RopePoint::Kind::kThimble;
  return ResolveVertex(thimble, p.body, what + ": thimble", p.index);
}

void Compiler::ReadRope(int index) {
  Rope& rope = model_.ropes[index];
  const RopeDecl& decl = rope_decls_[index];
  MapReader r(*this, decl.node, decl.context);
  if (!r.valid()) return;
  const bool line_rope = rope.kind == Rope::Kind::kRope;
  if (rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet) r.Get("type");
  if (line_rope) {
    const DocNode* path = r.Need("path", "a list of points: winch, sheaves, thimble");
    if (path != nullptr) {
      if (!path->IsSequence() || path->items.size() < 2) {
        Error(path->loc, r.What("path") + ": expected a list of at least two points, found " +
                             (path->IsSequence() ? std::to_string(path->items.size()) + " point"
                                                 : path->Describe()));
      } else {
        bool ok = true;
        for (size_t i = 0; i < path->items.size(); ++i) {
          RopePoint p;
          if (ReadRopePoint(&path->items[i], rope.crane,
                            r.What("path") + "[" + std::to_string(i) + "]", p)) {
            rope.path.push_back(p);
          } else {
            ok = false;
          }
        }
        if (ok) CheckRopePath(rope, *path, r.What("path"));
        const bool on_vessel = std::all_of(rope.path.begin(), rope.path.end(),
                                           [](const RopePoint& p) { return p.body == kVessel; });
        if (ok && on_vessel) {
          Error(path->loc, r.What("path") +
                               ": expected a rope that reaches a body, every point is on the "
                               "vessel");
        }
      }
    }
    if (const DocNode* n = r.Get("parts")) ReadInt(n, r.What("parts"), 1, 64, rope.parts);
    if (const DocNode* n = r.Get("length")) {
      ReadPositive(n, Dimension::kLength, r.What("length"), rope.length);
    }
  } else {
    RopePoint a, b;
    const bool tugger = rope.kind == Rope::Kind::kTugger;
    const DocNode* from = r.Need("from", tugger ? "{body: vessel, vertex} of the tugger winch"
                                                : "{body, vertex} of the upper end");
    const DocNode* to = r.Need("to", "{body, vertex} of the lower end");
    if (from != nullptr && ReadBodyVertex(from, -1, r.What("from"), true, a.body, a.index)) {
      a.loc = from->loc;
      rope.path.push_back(a);
    }
    if (to != nullptr && ReadBodyVertex(to, -1, r.What("to"), true, b.body, b.index)) {
      b.loc = to->loc;
      rope.path.push_back(b);
    }
    if (rope.path.size() == 2 && rope.path[0].body == rope.path[1].body) {
      Error(decl.node->loc, decl.context + ": expected its two ends on two bodies, both are on " +
                                Quote(BodyName(rope.path[0].body)));
    }
    if (tugger) {
      ReadPositive(r.Need("tension", "the winch's constant tension such as '50 kN'"),
                   Dimension::kForce, r.What("tension"), rope.tension);
      if (const DocNode* n = r.Get("length")) {
        ReadPositive(n, Dimension::kLength, r.What("length"), rope.length);
      }
    } else {
      ReadPositive(r.Need("length", "the unstretched length such as '12 m'"), Dimension::kLength,
                   r.What("length"), rope.length);
      if (const DocNode* n = r.Get("parts")) ReadInt(n, r.What("parts"), 1, 64, rope.parts);
    }
    for (RopePoint& p : rope.path) p.kind = RopePoint::Kind::kThimble;
  }
  ReadPositive(r.Need("ea", "the axial stiffness EA of one part such as '5e8 N'"),
               Dimension::kForce, r.What("ea"), rope.ea);
  if (const DocNode* n = r.Get("weight")) {
    ReadNonNegative(n, Dimension::kLinearDensity, r.What("weight"), rope.weight);
  }
  if (const DocNode* n = r.Get("mbl")) ReadPositive(n, Dimension::kForce, r.What("mbl"), rope.mbl);
  if (const DocNode* n = r.Get("diameter")) {
    ReadPositive(n, Dimension::kLength, r.What("diameter"), rope.diameter);
  }
  if (rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet) {
    ReadRiggingSwl(r, rope);
  }
  if (const DocNode* n = r.Get("damping")) {
    double d = 0.0;
    if (ReadNonNegative(n, Dimension::kDimensionless, r.What("damping"), d)) {
      if (d >= 1.0) {
        Error(n->loc, r.What("damping") +
                          ": expected a fraction of critical damping below 1 "
                          "such as '2 %', got " +
                          Quote(n->scalar));
      } else {
        rope.damping = d;
      }
    }
  }
  r.Finish();
}

void Compiler::ReadRiggingSwl(MapReader& r, Rope& rope) {
  const DocNode* n = r.Get("swl");
  double swl_mass = 0.0;
  if (n != nullptr && ReadPositive(n, Dimension::kMass, r.What("swl"), swl_mass)) {
    rope.swl = swl_mass * model_.gravity;
  }
  if (rope.kind != Rope::Kind::kGrommet) return;
  const DocNode* pin = r.Get("pin_diameter");
  if (pin != nullptr) {
    ReadPositive(pin, Dimension::kLength, r.What("pin_diameter"), rope.pin_diameter);
  }
  if (n != nullptr && (pin == nullptr || rope.diameter == 0.0)) {
    Error(n->loc, r.What("swl") +
                      ": expected 'pin_diameter' (the smallest pin the grommet bends over) and "
                      "'diameter' beside it, for its reduced capacity, found " +
                      (pin == nullptr ? "no pin_diameter" : "no diameter"));
  }
}

void Compiler::CheckRopePath(const Rope& rope, const DocNode& path, const std::string& what) {
  const size_t n = rope.path.size();
  const auto is_end = [](const RopePoint& p) { return p.kind != RopePoint::Kind::kSheave; };
  if (!is_end(rope.path.front())) {
    Error(path.items.front().loc, what +
                                      "[0]: expected the rope to start at a winch or a "
                                      "thimble, found a sheave");
  }
  if (!is_end(rope.path.back())) {
    Error(path.items.back().loc, what + "[" + std::to_string(n - 1) +
                                     "]: expected the rope to "
                                     "end at a winch or a thimble, found a sheave");
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    if (is_end(rope.path[i])) {
      Error(path.items[i].loc,
            what + "[" + std::to_string(i) +
                "]: expected a sheave between "
                "the ends of the rope, found a " +
                (rope.path[i].kind == RopePoint::Kind::kWinch ? "winch" : "thimble"));
    }
  }
  for (size_t i = 1; i < n; ++i) {
    const RopePoint& a = rope.path[i - 1];
    const RopePoint& b = rope.path[i];
    if (a.kind == b.kind && a.body == b.body && a.index == b.index) {
      Error(path.items[i].loc, what + "[" + std::to_string(i) +
                                   "]: the same point twice in a "
                                   "row; a rope runs from one point to another");
    }
  }
}

}  // namespace detail
}  // namespace liftplan
