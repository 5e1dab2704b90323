// A perspective camera in the level world frame W (z up; the vessel frame V tilted by heel and
// trim), its matrices for OpenGL, the projection of points to pixels, and the presets with
// automatic framing of a working area.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace liftplan {

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(-50.0, -50.0, 40.0);  // m, world frame
  Eigen::Vector3d target = Eigen::Vector3d::Zero();           // m, world frame
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();              // not parallel to target - eye
  double fov_y = 0.6;                                         // rad, vertical field of view
  double near_plane = 0.5;                                    // m
  double far_plane = 20000.0;                                 // m
  // Vertical lens shift in normalized device units: the image centre moves down by this much
  // (0: the target is at the image centre). Lets a framing leave room for a label panel.
  double shift_y = 0.0;

  // World to camera (OpenGL convention: camera looks along -z, y up).
  Eigen::Matrix4d View() const;
  // Camera to clip space for a width / height aspect ratio.
  Eigen::Matrix4d Projection(double aspect) const;
  // Pixel coordinates of a world point in a width x height image: x to the right and y down
  // from the top-left corner, continuous (the centre of pixel (i, j) is (i + 0.5, j + 0.5)).
  // Returns false for a point behind the camera.
  bool Project(const Eigen::Vector3d& p_W, int width, int height, Eigen::Vector2d& pixel) const;
};

enum class CameraPreset {
  kIsometric,  // from above, on the side of the crane its hook is on, swung to starboard
  kSide,       // from starboard, bow to the right
  kPlan,       // from above, bow to the right, port up
  kAlongHook,  // from behind the crane, along its first hook's horizontal direction, at the hook
};

// "isometric", "side", "plan", "along_hook".
std::string CameraPresetName(CameraPreset preset);

// The view direction of a preset (unit, from the eye towards the target) and its up vector.
// `hook_direction` (horizontal, world: from the crane base to its hook) orients kIsometric and
// kAlongHook.
void PresetAxes(CameraPreset preset, const Eigen::Vector3d& hook_direction, Eigen::Vector3d& view,
                Eigen::Vector3d& up);

// A camera looking along `view` that shows every point (world) in an image of the given aspect
// ratio, with `margin` (fraction, e.g. 0.08) left around them and the top `top_fraction` of the
// image left free (by a lens shift).
Camera FramePoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view,
                   const Eigen::Vector3d& up, double fov_y, double aspect, double margin,
                   double top_fraction = 0.0);

// The same for the eight corners of the box [lo, hi].
Camera FrameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& view,
                const Eigen::Vector3d& up, double fov_y, double aspect, double margin);

}  // namespace liftplan
