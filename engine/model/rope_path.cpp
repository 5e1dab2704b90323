#include "engine/model/rope_path.h"

#include <cmath>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

using SheaveGeometry = RopePathScratch::Sheave;

Eigen::Vector3d ProjectToPlane(const SheaveGeometry& s, const Eigen::Vector3d& p) {
  return p - s.axis * s.axis.dot(p - s.center);
}

// The tangent point on the sheave's circle of the line to `p` (projected into the sheave plane):
// side +1 where a rope coming from p meets the sheave to wrap right-handed about its axis, side
// -1 where it leaves the sheave towards p.
Eigen::Vector3d TangentPoint(const SheaveGeometry& s, const Eigen::Vector3d& p, double side) {
  const Eigen::Vector3d d = ProjectToPlane(s, p) - s.center;
  const double D = d.norm();
  if (D < 1e-12) return s.center;
  const Eigen::Vector3d e1 = d / D;
  if (D <= s.radius) return s.center + s.radius * e1;
  const Eigen::Vector3d e2 = s.axis.cross(e1);
  const double c = s.radius / D;
  const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
  return s.center + s.radius * (c * e1 + side * sn * e2);
}

Eigen::Vector3d ArrivalPoint(const SheaveGeometry& s, const Eigen::Vector3d& from) {
  return TangentPoint(s, from, +1.0);
}

Eigen::Vector3d DeparturePoint(const SheaveGeometry& s, const Eigen::Vector3d& to) {
  return TangentPoint(s, to, -1.0);
}

// Angle turned right-handed about the axis from arrival to departure, in [0, 2 pi).
double WrapAngle(const SheaveGeometry& s, const Eigen::Vector3d& arrival,
                 const Eigen::Vector3d& departure) {
  const Eigen::Vector3d a = arrival - s.center;
  const Eigen::Vector3d b = departure - s.center;
  double angle = std::atan2(s.axis.dot(a.cross(b)), a.dot(b));
  if (angle < 0.0) angle += 2.0 * kPi;
  return angle;
}

// True when the straight line from p to q would cut into the sheave from the wrapping side.
bool Bends(const SheaveGeometry& s, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d pp = ProjectToPlane(s, p);
  const Eigen::Vector3d qq = ProjectToPlane(s, q);
  const Eigen::Vector3d u = qq - pp;
  if (u.norm() < 1e-12) return true;
  const double side = s.axis.cross(u / u.norm()).dot(s.center - pp);
  return side < s.radius;
}

// The body carrying a winch or thimble point, and where the point is.
int PointBody(const SceneModel& model, const RopePoint& p) {
  return p.kind == RopePoint::Kind::kWinch ? model.actuators[p.index].body : p.body;
}

Eigen::Vector3d EndPoint(const SceneModel& model, const Kinematics& kin,
                         const std::vector<Pose>& poses, const RopePoint& p) {
  if (p.kind == RopePoint::Kind::kWinch) {
    const Actuator& a = model.actuators[p.index];
    return kin.VertexPosition(poses, a.body, a.vertex);
  }
  return kin.VertexPosition(poses, p.body, p.index);
}

}  // namespace

int RopePath::LastTouchedSheave(const Rope& rope) const {
  for (int i = static_cast<int>(rope.path.size()) - 2; i >= 1; --i) {
    if (touched[i]) return i;
  }
  return -1;
}

double UnstretchedLength(const Rope& rope, double winch_payout) {
  const bool winch = !rope.path.empty() && (rope.path.front().kind == RopePoint::Kind::kWinch ||
                                            rope.path.back().kind == RopePoint::Kind::kWinch);
  if (winch) return winch_payout;
  return rope.length * rope.parts;
}

RopePath ComputeRopePath(const SceneModel& model, const Kinematics& kin, const Rope& rope,
                         const std::vector<Pose>& poses, const std::vector<bool>& touched_hint) {
  RopePath path;
  RopePathScratch scratch;
  ComputeRopePath(model, kin, rope, poses, touched_hint, path, scratch);
  return path;
}

void ComputeRopePath(const SceneModel& model, const Kinematics& kin, const Rope& rope,
                     const std::vector<Pose>& poses, const std::vector<bool>& touched_hint,
                     RopePath& path, RopePathScratch& scratch) {
  const size_t n = rope.path.size();
  const auto body_of = [&](const RopePoint& p) { return PointBody(model, p); };
  const auto end_point = [&](const RopePoint& p) { return EndPoint(model, kin, poses, p); };
  // The hint may be the path's own contacts (a caller that finds its path again).
  if (touched_hint.size() != n) {
    path.touched.assign(n, true);
  } else if (&touched_hint != &path.touched) {
    path.touched = touched_hint;
  }
  path.spans.clear();
  path.wrap_length = 0.0;
  path.tackle_wrap = 0.0;
  path.length = 0.0;
  path.parts = rope.parts;
  // A sling or tugger: one straight span between its two ends.
  if (n == 2 && rope.path[0].kind != RopePoint::Kind::kSheave &&
      rope.path[1].kind != RopePoint::Kind::kSheave) {
    path.touched.assign(2, true);
    RopeSpan& span = path.spans.emplace_back();
    span.body_a = body_of(rope.path[0]);
    span.body_b = body_of(rope.path[1]);
    span.p_a = end_point(rope.path[0]);
    span.p_b = end_point(rope.path[1]);
    span.multiplicity = rope.parts;
    path.length = span.multiplicity * span.Length();
    return;
  }
  std::vector<Eigen::Vector3d>& fixed = scratch.fixed;  // end points
  std::vector<SheaveGeometry>& sheave = scratch.sheave;
  fixed.resize(n);
  sheave.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const RopePoint& p = rope.path[i];
    switch (p.kind) {
      case RopePoint::Kind::kWinch: {
        const Actuator& a = model.actuators[p.index];
        fixed[i] = kin.VertexPosition(poses, a.body, a.vertex);
        break;
      }
      case RopePoint::Kind::kThimble:
        fixed[i] = kin.VertexPosition(poses, p.body, p.index);
        break;
      case RopePoint::Kind::kSheave: {
        const Sheave& s = model.bodies[p.body].sheaves[p.index];
        sheave[i].center = poses[p.body].Apply(s.p_B);
        sheave[i].axis = (poses[p.body].R * s.axis_B).normalized();
        sheave[i].radius = 0.5 * s.diameter;
        fixed[i] = sheave[i].center;
        break;
      }
    }
  }

  path.touched.front() = path.touched.back() = true;

  std::vector<Eigen::Vector3d>& arrival = scratch.arrival;
  std::vector<Eigen::Vector3d>& departure = scratch.departure;
  arrival = fixed;
  departure = fixed;
  const auto is_sheave = [&](size_t i) { return rope.path[i].kind == RopePoint::Kind::kSheave; };
  // Tangent points of the touched sheaves: Gauss-Seidel sweeps, each sheave's tangents from its
  // neighbours' current contact points. Spans are long against the radii, so a few sweeps do.
  const auto solve_tangents = [&]() {
    for (size_t i = 0; i < n; ++i) arrival[i] = departure[i] = fixed[i];
    // One touched sheave between fixed ends: its tangents are exact after one sweep.
    int touched_sheaves = 0;
    for (size_t i = 1; i + 1 < n; ++i) touched_sheaves += is_sheave(i) && path.touched[i];
    const int sweeps = touched_sheaves <= 1 ? 1 : 50;
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      double change = 0.0;
      size_t prev = 0;
      for (size_t i = 1; i + 1 < n; ++i) {
        if (!is_sheave(i) || !path.touched[i]) continue;
        size_t next = i + 1;
        while (next + 1 < n && !(is_sheave(next) && path.touched[next])) ++next;
        const Eigen::Vector3d a = ArrivalPoint(sheave[i], departure[prev]);
        const Eigen::Vector3d d = DeparturePoint(sheave[i], arrival[next]);
        change = std::max(change, std::max((a - arrival[i]).norm(), (d - departure[i]).norm()));
        arrival[i] = a;
        departure[i] = d;
        prev = i;
      }
      if (change < 1e-13) break;
    }
  };

  // Which sheaves are touched: flip one sheave at a time until every choice agrees with the
  // line between its neighbours' contact points.
  for (int round = 0; round < static_cast<int>(2 * n + 2); ++round) {
    solve_tangents();
    bool changed = false;
    for (size_t i = 1; i + 1 < n && !changed; ++i) {
      if (!is_sheave(i)) continue;
      size_t prev = i - 1;
      while (prev > 0 && !(path.touched[prev])) --prev;
      size_t next = i + 1;
      while (next + 1 < n && !(path.touched[next])) ++next;
      const Eigen::Vector3d from = departure[prev];
      const Eigen::Vector3d to = arrival[next];
      const bool bends = Bends(sheave[i], from, to);
      if (bends != path.touched[i]) {
        path.touched[i] = bends;
        changed = true;
      }
    }
    if (!changed) break;
  }

  // Spans between consecutive touched points; the last span carries the parts of line.
  std::vector<size_t>& points = scratch.points;
  points.clear();
  for (size_t i = 0; i < n; ++i) {
    if (path.touched[i]) points.push_back(i);
  }
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    const size_t i = points[k];
    const size_t j = points[k + 1];
    RopeSpan span;
    span.body_a = body_of(rope.path[i]);
    span.body_b = body_of(rope.path[j]);
    span.p_a = departure[i];
    span.p_b = arrival[j];
    span.multiplicity = (k + 2 == points.size()) ? rope.parts : 1;
    path.spans.push_back(span);
    path.length += span.multiplicity * span.Length();
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    if (is_sheave(i) && path.touched[i]) {
      path.wrap_length += sheave[i].radius * WrapAngle(sheave[i], arrival[i], departure[i]);
    }
  }
  path.length += path.wrap_length;

  // The other falls' wrap at a multi-part last span's tangent point (see rope_path.h).
  if (rope.parts > 1 && points.size() >= 2) {
    const size_t i = points[points.size() - 2];
    if (is_sheave(i)) {
      const SheaveGeometry& sh = sheave[i];
      const Eigen::Matrix3d& R = poses[rope.path[i].body].R;
      Eigen::Vector3d ref = -R.col(2) - sh.axis * sh.axis.dot(-R.col(2));
      if (ref.norm() < 1e-6) ref = R.col(0) - sh.axis * sh.axis.dot(R.col(0));
      const Eigen::Vector3d dep = departure[i] - sh.center;
      const double psi = std::atan2(sh.axis.dot(ref.cross(dep)), ref.dot(dep));
      path.tackle_wrap = (rope.parts - 1) * sh.radius * psi;
      path.length += path.tackle_wrap;
    }
  }
}

}  // namespace liftplan

namespace liftplan {

void InitializeWinchPayouts(const SceneModel& model, const Kinematics& kin, Configuration& config) {
  std::vector<Pose> poses;
  kin.ApplyActuators(config);
  kin.Poses(config, poses);
  for (const Rope& rope : model.ropes) {
    if (rope.path.empty() || rope.path.front().kind != RopePoint::Kind::kWinch) continue;
    double& payout = config.actuator[rope.path.front().index];
    if (payout > 0.0) continue;
    payout = ComputeRopePath(model, kin, rope, poses, {}).length;
  }
}

}  // namespace liftplan
