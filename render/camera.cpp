#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/base/numbers.h"

namespace liftplan {

Eigen::Matrix4d Camera::View() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::Projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  m(1, 2) = shift_y;
  m(3, 2) = -1.0;
  return m;
}

bool Camera::Project(const Eigen::Vector3d& p_W, int width, int height,
                     Eigen::Vector2d& pixel) const {
  const Eigen::Vector4d clip =
      Projection(static_cast<double>(width) / height) * View() * p_W.homogeneous();
  if (clip.w() <= 0.0) return false;
  const double x = clip.x() / clip.w();
  const double y = clip.y() / clip.w();
  pixel = Eigen::Vector2d(0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height);
  return true;
}

std::string CameraPresetName(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::kIsometric:
      return "isometric";
    case CameraPreset::kSide:
      return "side";
    case CameraPreset::kPlan:
      return "plan";
    case CameraPreset::kAlongHook:
      return "along_hook";
  }
  return "isometric";
}

void PresetAxes(CameraPreset preset, const Eigen::Vector3d& hook_direction, Eigen::Vector3d& view,
                Eigen::Vector3d& up) {
  up = Eigen::Vector3d::UnitZ();
  switch (preset) {
    case CameraPreset::kIsometric: {
      // From the side the hook is on, swung 50 deg to starboard of it, 25 deg above: the load
      // and the rigging in front of the crane.
      Eigen::Vector3d h(hook_direction.x(), hook_direction.y(), 0.0);
      if (h.norm() < 1e-9) h = Eigen::Vector3d::UnitX();
      h.normalize();
      const double a = -50.0 * kPi / 180.0;
      const Eigen::Vector3d e(std::cos(a) * h.x() - std::sin(a) * h.y(),
                              std::sin(a) * h.x() + std::cos(a) * h.y(), 0.0);
      view = (-e - 0.47 * Eigen::Vector3d::UnitZ()).normalized();
      break;
    }
    case CameraPreset::kSide:
      view = Eigen::Vector3d(0.0, 1.0, -0.04).normalized();
      break;
    case CameraPreset::kPlan:
      view = -Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();
      break;
    case CameraPreset::kAlongHook: {
      Eigen::Vector3d h(hook_direction.x(), hook_direction.y(), 0.0);
      if (h.norm() < 1e-9) h = Eigen::Vector3d::UnitX();
      h.normalize();
      // Slightly off the crane's centre plane, so the hoist rope does not hide the jib.
      const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(h);
      view = (h - 0.25 * side - 0.45 * Eigen::Vector3d::UnitZ()).normalized();
      break;
    }
  }
}

Camera FramePoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view,
                   const Eigen::Vector3d& up, double fov_y, double aspect, double margin,
                   double top_fraction) {
  Camera c;
  c.fov_y = fov_y;
  c.up = up;
  top_fraction = std::clamp(top_fraction, 0.0, 0.6);
  const Eigen::Vector3d f = view.normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const double tan_y = std::tan(0.5 * fov_y) * (1.0 - top_fraction) / (1.0 + 2.0 * margin);
  const double tan_x = std::tan(0.5 * fov_y) * aspect / (1.0 + 2.0 * margin);
  if (points.empty()) return c;
  // Centre the points' extents across the view, then step back until all are inside.
  double s_lo = 1e300, s_hi = -1e300, u_lo = 1e300, u_hi = -1e300;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    s_lo = std::min(s_lo, p.dot(s));
    s_hi = std::max(s_hi, p.dot(s));
    u_lo = std::min(u_lo, p.dot(u));
    u_hi = std::max(u_hi, p.dot(u));
    centre += p;
  }
  centre /= static_cast<double>(points.size());
  Eigen::Vector3d target = centre + (0.5 * (s_lo + s_hi) - centre.dot(s)) * s +
                           (0.5 * (u_lo + u_hi) - centre.dot(u)) * u;
  double distance = 1.0;
  double radius = 0.0;
  // Two rounds: the perspective makes near points look larger, so re-centre once.
  for (int round = 0; round < 2; ++round) {
    distance = 1.0;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - target;
      const double depth = d.dot(f);
      distance = std::max(distance, std::abs(d.dot(s)) / tan_x - depth);
      distance = std::max(distance, std::abs(d.dot(u)) / tan_y - depth);
    }
    const Eigen::Vector3d eye = target - distance * f;
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - eye;
      const double z = d.dot(f);
      x_lo = std::min(x_lo, d.dot(s) / z);
      x_hi = std::max(x_hi, d.dot(s) / z);
      y_lo = std::min(y_lo, d.dot(u) / z);
      y_hi = std::max(y_hi, d.dot(u) / z);
      radius = std::max(radius, (p - target).norm());
    }
    if (round == 0) {
      target += distance * (0.5 * (x_lo + x_hi) * s + 0.5 * (y_lo + y_hi) * u);
    }
  }
  c.target = target;
  c.eye = target - distance * f;
  c.shift_y = top_fraction;
  c.near_plane = std::max(0.1, 0.5 * (distance - radius));
  c.far_plane = std::max(20000.0, 4.0 * (distance + radius));
  return c;
}

Camera FrameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& view,
                const Eigen::Vector3d& up, double fov_y, double aspect, double margin) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                         (i & 4) ? hi.z() : lo.z());
  }
  return FramePoints(corners, view, up, fov_y, aspect, margin);
}

}  // namespace liftplan
