#include "engine/control/heave_compensator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liftplan {

HeaveCompensator::HeaveCompensator(const HeaveCompensatorSettings& settings, double time_step,
                                   double initial_position, double initial_tip_height)
    : s_(settings),
      h_(time_step),
      x0_(initial_position),
      tip0_(initial_tip_height),
      x_(initial_position) {
  if (!(time_step > 0.0) || s_.gain == 0.0 || s_.ti < 0.0 || s_.td < 0.0 || s_.delay < 0.0) {
    throw std::invalid_argument("HeaveCompensator: time step > 0, gain != 0, Ti, Td, delay >= 0");
  }
  // The delay in whole steps: the command computed now is applied this many steps later.
  const std::size_t steps = static_cast<std::size_t>(std::llround(s_.delay / h_));
  pending_.assign(steps, initial_position);
}

double HeaveCompensator::Step(double z, double z_ref, double tip_height, double actuator_load) {
  const double e = z_ref - z;
  const double dz = first_ ? 0.0 : (z - last_z_) / h_;
  first_ = false;
  last_z_ = z;
  if (s_.ti > 0.0 && !saturated_) integral_ += e * h_;
  // The tip's heave, led by the delay (its rate times the delay) so that the command the
  // actuator gets late is the one it needs then.
  const double tip_rate = first_tip_ ? 0.0 : (tip_height - last_tip_) / h_;
  first_tip_ = false;
  last_tip_ = tip_height;
  const double tip = tip_height - tip0_ + s_.delay * tip_rate;
  // The wanted change of hook height from the feedback, less the tip's, in actuator units.
  const double u =
      s_.kp * (e + (s_.ti > 0.0 ? integral_ / s_.ti : 0.0) - s_.td * dz) - s_.kff * tip;
  pending_.push_back(x0_ + u / s_.gain);
  const double x_cmd = pending_.front();
  pending_.pop_front();

  // Move toward x_cmd within the limits: at the command's own rate plus what closes the gap
  // in one step, but no faster than lets the actuator still stop at the command with its
  // acceleration limit (as SceneWorld ramps an actuator to a target).
  const double rate = first_cmd_ ? 0.0 : (x_cmd - last_cmd_) / h_;
  first_cmd_ = false;
  last_cmd_ = x_cmd;
  const double gap = x_cmd - x_ - rate * h_;
  double close = gap / h_;
  if (s_.max_accel > 0.0) {
    const double ah = s_.max_accel * h_;
    const double stop = -0.5 * ah + std::sqrt(0.25 * ah * ah + 2.0 * s_.max_accel * std::abs(gap));
    close = std::copysign(std::min(std::abs(close), stop), gap);
  }
  const double v_want = rate + close;
  bool by_speed = false, by_accel = false, by_power = false;
  double v = v_want;
  if (s_.max_speed > 0.0 && std::abs(v) > s_.max_speed) {
    v = std::copysign(s_.max_speed, v);
    by_speed = true;
  }
  if (s_.max_power > 0.0 && std::abs(actuator_load) > 0.0) {
    const double v_power = s_.max_power / std::abs(actuator_load);
    if (std::abs(v) > v_power) {
      v = std::copysign(v_power, v);
      by_power = true;
      by_speed = false;
    }
  }
  if (s_.max_accel > 0.0 && std::abs(v - v_) > s_.max_accel * h_) {
    v = v_ + std::copysign(s_.max_accel * h_, v - v_);
    by_accel = true;
  }
  x_ += v * h_;
  v_ = v;
  t_ += h_;
  const double shortfall = std::abs(x_cmd - x_);
  saturated_ = (by_speed || by_accel || by_power) && shortfall > 1e-12;
  if (saturated_) {
    if (spans_.empty() || spans_.back().end < t_ - h_ - 1e-12) {
      spans_.push_back({t_ - h_, t_, 0.0, false, false, false});
    }
    SaturationSpan& span = spans_.back();
    span.end = t_;
    span.max_shortfall = std::max(span.max_shortfall, shortfall);
    span.speed = span.speed || by_speed;
    span.accel = span.accel || by_accel;
    span.power = span.power || by_power;
  }
  return x_;
}

}  // namespace liftplan
