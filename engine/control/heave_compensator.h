// Active heave compensation: a controller that holds a hook or load at a vertical reference
// (fixed to the earth, or to a target such as a supply vessel's deck moving on its own RAOs) by
// driving the actuator that sets its height: a hoist winch (payout) or a luffing cylinder
// (stroke), through a conversion factor from actuator units to hook height.
//
// The law (as in the FEDEM study of an FPSO crane, seed paper 001: a PID on the measured
// displacement with a valve delay), in position form, per time step h:
//   e(t)      = z_ref(t) - z(t)                        error of the measured height, m
//   u(t)      = Kp (e + (1 / Ti) integral e dt - Td dz/dt) - Kff (z_tip(t) - z_tip(0) + delay
//   dz_tip/dt) x_cmd(t)  = x_0 + u(t - delay) / gain              the actuator's commanded position
// where gain = dz / dx of the actuator (-1 for a winch paying out: paying out lowers the hook;
// a cylinder's d hook height / d stroke), Kff = 1 cancels the crane tip's own heave (led by the
// delay, so that the late command is the one needed then), and the delay is the valve's
// (FEDEM: P 0.8, Ti 0.15 s, Td 0.08 s, 0.2 s). The derivative is of the measurement (no kick
// when the reference steps), and the integral stops growing while the actuator saturates
// (conditional integration, a standard anti-windup). FEDEM tuned its gains on a crane whose
// boom, cylinders and rope filter the command (Ziegler-Nichols, then by hand): the defaults are
// theirs, the gains of a given crane are the scene's to state.
//
// Limits. The actuator moves toward x_cmd at most at its speed limit v_max, changes its speed
// by at most a_max per second, and draws at most P_max: |F v| <= P_max for the actuator load F
// (line pull or cylinder force). Whenever a limit holds the actuator back from x_cmd, the step
// is counted as saturated, with the shortfall |x_cmd - x| after the step: the results say when
// and by how much.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace liftplan {

struct HeaveCompensatorSettings {
  double kp = 0.8;
  double ti = 0.15;        // s; 0: no integral action
  double td = 0.08;        // s
  double delay = 0.2;      // s, of the command
  double kff = 1.0;        // feed-forward of the crane tip's heave
  double gain = -1.0;      // d hook height / d actuator position (winch payout: -1)
  double max_speed = 0.0;  // actuator units per s; 0: no limit
  double max_accel = 0.0;  // per s^2; 0: no limit
  double max_power = 0.0;  // W; 0: no limit
};

struct SaturationSpan {
  double start = 0.0, end = 0.0;                     // s
  double max_shortfall = 0.0;                        // actuator units
  bool speed = false, accel = false, power = false;  // which limits held it back
};

class HeaveCompensator {
 public:
  HeaveCompensator(const HeaveCompensatorSettings& settings, double time_step,
                   double initial_position, double initial_tip_height);

  // One step from t to t + h: the measured height z and reference z_ref at t, the crane tip's
  // height at t, and the actuator's load (N) for the power limit. Returns the actuator's
  // position at t + h.
  double Step(double z, double z_ref, double tip_height, double actuator_load);

  double position() const { return x_; }
  double speed() const { return v_; }
  double time() const { return t_; }
  // Spans of time when a limit held the actuator back, in order.
  const std::vector<SaturationSpan>& saturation() const { return spans_; }

 private:
  HeaveCompensatorSettings s_;
  double h_;
  double x0_, tip0_;
  double x_, v_ = 0.0, t_ = 0.0;
  double integral_ = 0.0;
  double last_z_ = 0.0, last_tip_ = 0.0, last_cmd_ = 0.0;
  bool first_ = true, first_tip_ = true, first_cmd_ = true;
  bool saturated_ = false;
  std::deque<double> pending_;  // commands waiting out the delay
  std::vector<SaturationSpan> spans_;
};

}  // namespace liftplan
