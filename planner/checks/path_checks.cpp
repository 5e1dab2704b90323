#include "planner/checks/path_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "engine/io/format.h"

namespace liftplan {
namespace {

constexpr double kSmallestPart = 1.0 / 1024.0;  // of the move

bool IsHanging(const SceneModel& m, int body) {
  return m.bodies[body].role != BodyRole::kCranePart;
}

// The references and tugger tensions at ramp parameter `s`. A reference first set in this step
// has no value before it and holds its new value along the whole move.
std::vector<StaticsTarget> TargetsAt(const MoveInputs& in, double s) {
  std::vector<StaticsTarget> out = in.targets;
  for (StaticsTarget& t : out) {
    for (const StaticsTarget& p : in.previous_targets) {
      if (p.controller == t.controller) t.value = p.value + (t.value - p.value) * s;
    }
  }
  return out;
}

std::vector<double> TensionsAt(const MoveInputs& in, double s) {
  std::vector<double> out = in.tugger_tension;
  for (size_t r = 0; r < out.size() && r < in.previous_tugger_tension.size(); ++r) {
    out[r] = in.previous_tugger_tension[r] + (out[r] - in.previous_tugger_tension[r]) * s;
  }
  return out;
}

using Key = std::pair<std::string, std::string>;  // kind, subject

}  // namespace

double ShapeReach(const Shape& shape) {
  const double c = shape.center.norm();
  switch (shape.kind) {
    case Shape::Kind::kBox:
      return c + 0.5 * shape.size.norm();
    case Shape::Kind::kCylinder:
      return c + std::hypot(shape.radius, 0.5 * shape.length);
    case Shape::Kind::kSphere:
      return c + shape.radius;
    case Shape::Kind::kNone:
      break;
  }
  return 0.0;
}

double MoveBound(const SceneModel& m, const std::vector<double>& reach,
                 const std::vector<Pose>& from, const std::vector<Pose>& to) {
  double hanging = 0.0, standing = 0.0;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (reach[b] == 0.0) continue;
    const double cosine =
        std::clamp(0.5 * ((from[b].R.transpose() * to[b].R).trace() - 1.0), -1.0, 1.0);
    const double d = (to[b].p - from[b].p).norm() + std::acos(cosine) * reach[b];
    double& bound = IsHanging(m, static_cast<int>(b)) ? hanging : standing;
    bound = std::max(bound, d);
  }
  return hanging + standing;
}

double Severity(const CheckResult& c) {
  double measure = c.utilisation;
  if (c.kind == "clearance" || c.kind == "slack_rope") {
    measure = -c.value;
  } else if (c.kind == "actuator_range") {
    // `limit` is the nearer end of the range: closer to it, or further beyond it, is worse.
    measure = c.ok ? -std::abs(c.value - c.limit) : std::abs(c.value - c.limit);
  }
  return (c.ok ? 0.0 : 1e12) + measure;
}

MoveChecker::MoveChecker(const SceneModel& model, const StaticsSolver& solver,
                         const StepChecker& checker)
    : model_(model), solver_(solver), checker_(checker) {
  for (const Body& b : model.bodies) reach_.push_back(ShapeReach(b.shape));
}

int MoveChecker::Check(const MoveInputs& in, const StaticsResult& end,
                       const std::vector<LiftBasis>& lifts, std::vector<CheckResult>& checks,
                       std::vector<MoveSample>* path) const {
  const auto sample = [&](const StaticsResult& at, double s, const std::vector<CheckResult>& here) {
    if (path == nullptr) return;
    MoveSample m;
    m.time = s * in.move_duration;
    for (const RopeState& r : at.ropes) m.line_tension.push_back(r.active ? r.line_tension : NAN);
    if (record_states_) {
      m.statics = at;
      m.checks = here;
    }
    path->push_back(std::move(m));
  };
  if (path != nullptr) path->clear();
  const std::vector<CheckResult> at_start = checker_.Check(StateOf(*in.start), lifts);
  sample(*in.start, 0.0, at_start);
  const double margin = model_.checks.clearance;
  const double bound = margin > 0.0 ? margin : 0.5;
  const double resolution = std::max(0.01, margin / 100.0);

  // The worst instant of each check, the end of the step first.
  std::map<Key, CheckInstant> worst;
  std::map<Key, double> severity;
  std::map<Key, CheckResult> only_along;  // checks that the end does not have
  const auto fold = [&](const std::vector<CheckResult>& at, double s) {
    for (const CheckResult& c : at) {
      const Key key{c.kind, c.subject};
      const double sev = Severity(c);
      const auto it = severity.find(key);
      if (it != severity.end() && !(sev > it->second)) continue;
      severity[key] = sev;
      worst[key] = {s * in.move_duration, s,    c.value, c.limit,
                    c.utilisation,        c.ok, c.other, c.text};
      if (s < 1.0 && std::none_of(checks.begin(), checks.end(), [&](const CheckResult& e) {
            return e.kind == c.kind && e.subject == c.subject;
          })) {
        only_along[key] = c;
      }
    }
  };
  fold(checks, 1.0);

  const auto clearances = [](const std::vector<CheckResult>& at) {
    std::map<std::string, double> out;
    for (const CheckResult& c : at) {
      if (c.kind == "clearance") out[c.subject] = c.value;
    }
    return out;
  };
  std::map<std::string, double> previous_clearance = clearances(at_start);
  std::vector<Pose> previous_poses = in.start->poses;
  Configuration config = in.start_config;
  std::vector<double> forces = in.start_constraint_forces;
  double s = 0.0, part = 0.125;
  int instants = 1;  // the end
  std::string failure;
  while (s < 1.0) {
    double next = std::min(1.0, s + part);
    Configuration trial = config;
    StaticsResult at;
    if (next == 1.0) {
      at = end;
    } else {
      at = solver_.Solve(trial, TargetsAt(in, next), in.rope_active, TensionsAt(in, next), forces,
                         in.support_height);
      // Where the way from the sub-step before is lost (at the instant a load comes off its
      // supports), the equilibrium is sought a little further on: the bound D between the two
      // solved sub-steps still holds the clearance guarantee, whatever happens in between.
      for (double jump = 2.0 * part; !at.converged && part <= kSmallestPart && jump <= 1.0 / 16.0;
           jump *= 2.0) {
        next = std::min(1.0, s + jump);
        if (next == 1.0) {
          at = end;
          break;
        }
        // From the sub-step before, else from the step's start or its end.
        for (const Configuration* from :
             {static_cast<const Configuration*>(&config), &in.start_config, &in.end_config}) {
          trial = *from;
          at = solver_.Solve(trial, TargetsAt(in, next), in.rope_active, TensionsAt(in, next),
                             from == &config          ? forces
                             : from == &in.end_config ? end.constraint_forces
                                                      : in.start_constraint_forces,
                             in.support_height);
          if (at.converged) break;
        }
      }
      if (!at.converged) {
        if (part <= kSmallestPart) {
          failure = "not solved beyond " + FormatFixed(100.0 * s, 1) + " % of the move (" +
                    FormatFixed(s * in.move_duration, 1) + " s): " + at.failure +
                    "; the checks along the rest of the move are not verified";
          break;
        }
        part *= 0.5;
        continue;
      }
    }
    const double d = MoveBound(model_, reach_, previous_poses, at.poses);
    if (d > bound && part > kSmallestPart) {
      part *= 0.5;
      continue;
    }
    const std::vector<CheckResult> here = next == 1.0 ? checks : checker_.Check(StateOf(at), lifts);
    const std::map<std::string, double> clearance = clearances(here);
    bool close = false;
    for (const auto& [subject, d1] : clearance) {
      const auto p = previous_clearance.find(subject);
      if (p == previous_clearance.end()) continue;
      const double d0 = p->second;
      close = close || (d0 >= margin && d1 >= margin && 0.5 * (d0 + d1 - d) < margin);
    }
    if (close && d > resolution && part > kSmallestPart) {
      part *= 0.5;
      continue;
    }
    if (next < 1.0) {
      fold(here, next);
      ++instants;
    }
    sample(at, next, here);
    previous_clearance = clearance;
    previous_poses = at.poses;
    config = trial;
    forces = at.constraint_forces;
    s = next;
    if (d < 0.5 * bound) part = std::min(1.0, 1.5 * part);
  }

  for (const auto& [key, c] : only_along) checks.push_back(c);
  for (CheckResult& c : checks) {
    const Key key{c.kind, c.subject};
    c.along_move = true;
    c.worst = worst[key];
    c.ok = c.ok && c.worst.ok;
  }
  if (!failure.empty()) {
    CheckResult c;
    c.kind = "move";
    c.subject = "path";
    c.ok = false;
    c.text = failure;
    c.along_move = true;
    c.worst.ok = false;
    c.worst.time = s * in.move_duration;
    c.worst.fraction = s;
    c.worst.text = failure;
    checks.push_back(c);
  }
  return instants;
}

}  // namespace liftplan
