// The scene's geometry for one frame: the items every pass draws (vessel, bodies, sheaves,
// ropes, all placed in the level world frame W) and the sun's view of them for the shadow map.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "render/private/renderer_impl.h"

namespace liftplan::render_detail {

Eigen::Vector3f RoleColour(BodyRole role) {
  switch (role) {
    case BodyRole::kCranePart:
      return kCraneColour;
    case BodyRole::kHook:
      return kHookColour;
    case BodyRole::kLoad:
      return kLoadColour;
    case BodyRole::kSpreaderBar:
    case BodyRole::kShackle:
    case BodyRole::kRigging:
      return kRiggingColour;
  }
  return kCraneColour;
}

Rgb ToRgb(const Eigen::Vector3f& c) {
  const auto b = [](float v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {b(c.x()), b(c.y()), b(c.z())};
}

Eigen::Affine3d CylinderBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translate(0.5 * (a + b));
  if (length > 1e-12) {
    X.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length));
  }
  X.scale(Eigen::Vector3d(radius, radius, std::max(length, 1e-6)));
  return X;
}

Eigen::Affine3d CylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                              double radius, double length) {
  const Eigen::Vector3d u = axis.normalized();
  return CylinderBetween(centre - 0.5 * length * u, centre + 0.5 * length * u, radius);
}

Eigen::Affine3d ToAffine(const Pose& X) {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  A.linear() = X.R;
  A.translation() = X.p;
  return A;
}

void HullDrawables(const Vessel& v, std::vector<Drawable>& out) {
  if (v.hull_size.minCoeff() <= 0.0) return;
  Drawable hull;
  hull.mesh = kUnitBox;
  hull.X_BM = Eigen::Translation3d(v.hull_center) * Eigen::Scaling(v.hull_size);
  hull.has_colour = true;
  hull.colour = kHullColour;
  out.push_back(hull);
  const double inset = std::min(0.6, 0.02 * v.hull_size.y());
  const double t = 0.05;
  Drawable deck = hull;
  const Eigen::Vector3d size(v.hull_size.x() - 2 * inset, v.hull_size.y() - 2 * inset, t);
  const Eigen::Vector3d centre = v.hull_center + Eigen::Vector3d(0, 0, 0.5 * v.hull_size.z());
  deck.X_BM = Eigen::Translation3d(centre) * Eigen::Scaling(size);
  deck.colour = kDeckColour;
  out.push_back(deck);
}

std::vector<Item> SceneItems(const SceneModel& model, const Renderer::Impl& I,
                             const RenderState& state, const Frame& frame) {
  std::vector<Item> items;
  for (const Drawable& d : I.vessel_drawables) {
    items.push_back({frame.X_WV * d.X_BM, d.mesh, d.has_colour ? d.colour : kHullColour, true,
                     false, 0.05f, true});
  }
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const bool hl = b < state.body_highlight.size() && state.body_highlight[b];
    const Eigen::Affine3d X_WB = frame.X_WV * ToAffine(state.poses[b]);
    const Eigen::Vector3f colour = hl ? kHighlight : RoleColour(model.bodies[b].role);
    for (const Drawable& d : I.body_drawables[b]) {
      items.push_back(
          {X_WB * d.X_BM, d.mesh, d.has_colour && !hl ? d.colour : colour, !hl, hl, 0.18f, true});
    }
    for (const Drawable& d : I.body_sheaves[b]) {
      items.push_back({X_WB * d.X_BM, d.mesh, d.colour, false, false, 0.3f, true});
    }
  }
  return items;
}

void AddRopeItems(const SceneModel& model, const RenderState& state, const Frame& frame,
                  std::vector<Item>& items) {
  const double px_per_rad = 0.5 * frame.height / std::tan(0.5 * frame.camera.fov_y);
  for (size_t r = 0; r < state.ropes.size() && r < model.ropes.size(); ++r) {
    const RenderState::RopeLine& line = state.ropes[r];
    if (!line.active) continue;
    const Rope& rope = model.ropes[r];
    const bool hl = r < state.rope_highlight.size() && state.rope_highlight[r];
    Eigen::Vector3f colour = rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet
                                 ? kSlingColour
                             : rope.kind == Rope::Kind::kTugger ? kTuggerColour
                                                                : kRopeColour;
    if (line.slack) colour = kSlackColour;
    if (hl) colour = kHighlight;
    // Spread of the parts: along the axis of the last sheave on the path, about its diameter.
    Eigen::Vector3d spread_axis_V = Eigen::Vector3d::UnitY();
    double spread = 1.0;
    for (const RopePoint& p : rope.path) {
      if (p.kind != RopePoint::Kind::kSheave || p.body < 0) continue;
      const Sheave& sh = model.bodies[p.body].sheaves[p.index];
      spread_axis_V = state.poses[p.body].R * sh.axis_B;
      spread = 0.8 * sh.diameter;
    }
    for (const RopeSpan& span : line.spans) {
      const Eigen::Vector3d a = frame.X_WV * span.p_a, b = frame.X_WV * span.p_b;
      const double distance = std::max(1.0, (frame.camera.eye - 0.5 * (a + b)).norm());
      const double px_radius = (hl ? 1.6 : 1.0) * distance / px_per_rad;
      const double radius = std::max(0.5 * rope.diameter, px_radius);
      const int m = std::max(1, span.multiplicity);
      Eigen::Vector3d axis = frame.X_WV.linear() * spread_axis_V;
      const Eigen::Vector3d dir = (b - a).normalized();
      axis -= axis.dot(dir) * dir;
      if (axis.norm() < 1e-6) axis = dir.unitOrthogonal();
      axis.normalize();
      const double width = m > 1 ? std::max(spread, 3.0 * m * radius) : 0.0;
      for (int k = 0; k < m; ++k) {
        const double offset = m > 1 ? width * (static_cast<double>(k) / (m - 1) - 0.5) : 0.0;
        items.push_back({CylinderBetween(a + offset * axis, b + offset * axis, radius),
                         kThinCylinder, colour, false, hl, 0.1f, true});
      }
    }
  }
}

Eigen::Matrix4d SunViewProjection(const Eigen::Vector3d& sun, Eigen::Vector3d lo,
                                  Eigen::Vector3d hi) {
  const double extent = (hi - lo).norm();
  {
    // Include the deck near the working area, where shadows fall.
    const Eigen::Vector3d pad(0.3 * extent, 0.3 * extent, 0.0);
    lo -= pad;
    hi += pad;
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  Camera light;
  light.target = centre;
  light.eye = centre + sun * (hi - lo).norm();
  light.up = std::abs(sun.z()) > 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix4d light_view = light.View();
  Eigen::Vector3d l_lo = Eigen::Vector3d::Constant(1e300), l_hi = -l_lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                            (c & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d q = (light_view * p.homogeneous()).head<3>();
    l_lo = l_lo.cwiseMin(q);
    l_hi = l_hi.cwiseMax(q);
  }
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 2.0 / (l_hi.x() - l_lo.x());
  ortho(1, 1) = 2.0 / (l_hi.y() - l_lo.y());
  ortho(2, 2) = -2.0 / ((-l_lo.z()) - (-l_hi.z()) + 1e-9);
  ortho(0, 3) = -(l_hi.x() + l_lo.x()) / (l_hi.x() - l_lo.x());
  ortho(1, 3) = -(l_hi.y() + l_lo.y()) / (l_hi.y() - l_lo.y());
  ortho(2, 3) = -((-l_lo.z()) + (-l_hi.z())) / ((-l_lo.z()) - (-l_hi.z()) + 1e-9);
  return ortho * light_view;
}

}  // namespace liftplan::render_detail
