// Statics: the equilibrium of everything that hangs or is free, for given actuator values and
// controller references, with the loads at every coupling and crane base.
//
// Method (after the E4 crane model): Newton's method on the free coordinates of the coupling
// tree. The unknowns are the free DOF of every body's coupling to its parent, the actuators that
// an indirect controller moves (a hook-height controller's winch payout, a luff controller's
// joint angle), and the forces of the kinematic constraints (extra couplings, cylinders). The
// equations are the generalized forces on every free coordinate (gravity, elastic tension-only
// ropes over their touched sheaves, constant-tension tuggers, constraint forces), the constraint
// equations, and the controllers' reference equations. The Jacobian is taken by central
// differences of these exact force balances; a backtracking line search keeps every step
// reducing the scaled residual. Indifferent DOF (a hook's yaw on one rope) stay where the warm
// start put them.
//
// Convergence: every generalized force below 1e-8 of the total weight (N; N*m per metre for
// moments), every constraint below 1e-9 m or rad, every controller within 1e-9 m or rad.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "compile/scene_model.h"
#include "model/kinematics.h"

namespace liftplan {

struct StaticsTarget {
  int controller = -1;
  double value = 0.0;  // SI: m or rad
};

// A force and a moment about `point`, vessel axes.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N*m
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // m
};

struct RopeState {
  bool active = true;
  double line_tension = 0.0;  // N, in one part
  double length = 0.0;        // m, stretched, all parts and wraps
  double unstretched = 0.0;   // m
  bool slack = false;         // exactly zero tension
  std::vector<bool> touched;  // per path point
  int last_sheave = -1;       // path index of the last touched sheave, or -1
};

struct StaticsResult {
  bool converged = false;
  // Not converged because the equilibrium needs what the rig cannot give (a tugger that
  // pushes); `failure` says what. Solving again in smaller parts does not help.
  bool infeasible = false;
  int iterations = 0;
  std::string failure;                 // why it did not converge, for people
  std::vector<std::string> unsettled;  // bodies whose force balance is not met
  double force_residual = 0.0;         // N, largest generalized force on a translation
  double moment_residual = 0.0;        // N*m, largest on a rotation
  double constraint_residual = 0.0;    // m or rad
  double controller_residual = 0.0;    // m or rad
  double force_tolerance = 0.0;
  double moment_tolerance = 0.0;

  std::vector<Pose> poses;              // per body, vessel frame
  std::vector<RopeState> ropes;         // per rope
  std::vector<Wrench> couplings;        // per body: what its parent exerts on it, at the coupling
  std::vector<Wrench> extra_couplings;  // per extra coupling in body order: what `to` exerts
  std::vector<Wrench> bases;            // per crane: what the vessel exerts on it, about `base`
  std::vector<double> actuator_value;   // per actuator: rad, m
  // Per actuator: N*m (joint drives, slewing gears), N (winch line tension, cylinder force,
  // pushing positive).
  std::vector<double> actuator_load;
  std::vector<double> constraint_forces;  // multipliers of the constraint rows, for a warm start
  std::vector<double> support_reaction;   // per body: N, what its support plane carries
};

class StaticsSolver {
 public:
  explicit StaticsSolver(const SceneModel& model);

  // Solves from `config` (the warm start); on return `config` holds the equilibrium, or the last
  // iterate when the solver failed. `rope_active` and `tugger_tension` are per rope (empty: all
  // active, tuggers at their scene tension). Throws std::invalid_argument for targets that this
  // solver cannot honour (two controllers on one actuator, a yaw controller whose tugger is
  // detached). A controller of several actuators moves them together: each keeps its offset
  // from the scene's initial value (value = initial + s, one unknown s). A tugger driven by a
  // spreader_yaw controller gets the tension that puts the bar at its yaw; one that would have
  // to push is a failure (`infeasible`).
  // `constraint_forces` (may be empty) is a previous result's, for a warm start.
  // `support_height` is per body, the plane its supports rest on (NaN: none); empty: the
  // scene's.
  StaticsResult Solve(Configuration& config, const std::vector<StaticsTarget>& targets,
                      const std::vector<bool>& rope_active = {},
                      const std::vector<double>& tugger_tension = {},
                      const std::vector<double>& constraint_forces = {},
                      const std::vector<double>& support_height = {}) const;

  const Kinematics& kinematics() const { return kin_; }

 private:
  const SceneModel& model_;
  Kinematics kin_;
  std::vector<double> initial_actuator_;  // the scene's initial actuator values
};

}  // namespace liftplan
