// Statics: the equilibrium of everything that hangs or is free, for given actuator values and
// controller references, with the loads at every coupling and crane base.
//
// The hanging system is conservative: gravity, elastic tension-only ropes (energy
// EA (L - L0)^2 / (2 L0) while taut), constant-tension tuggers (T L), rope weight lumped at the
// rope's points, compression-only supports (k d^2 / 2) with stick springs. Its equilibrium is a
// stationary point, in practice a minimum, of that potential energy subject to the kinematic
// constraints (extra couplings, cylinders; multipliers are their forces) and the controller
// equations (one actuator unknown per solved controller). The method (engine/statics/solver.cpp
// says why) is Newton's method on that system with the exact generalized Jacobian of the active
// branch, a line search on the residual, and an energy-descent (SQP with a modified Hessian)
// step where Newton cannot see the way (slack ropes, open contacts, indefinite stiffness); then
// continuation of the references when a direct solve stalls. Indifferent DOF (a hook's yaw on
// one rope) stay where the warm start put them (minimum-norm steps).
//
// Convergence (StaticsSettings): every generalized force below 1e-8 of the total weight (N; N*m
// per metre for moments), every constraint and controller within 1e-9 m or rad.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"

namespace liftplan {

// Coulomb friction coefficient of the support planes, steel on timber or a steel grillage: the
// one default that statics (StaticsSettings) and the time domain (WorldSettings,
// engine/physics/scene_world.h) both start from.
inline constexpr double kSupportFriction = 0.3;

// Solver settings with their defaults (StaticsSettings{} is what `solve` uses).
struct StaticsSettings {
  // Convergence: generalized forces below this fraction of the total weight (N; moments N*m per
  // metre), constraints and controller equations within `constraint_tolerance` (m or rad).
  double force_tolerance = 1e-8;
  double constraint_tolerance = 1e-9;
  double length_scale = 10.0;  // m: moments are compared with forces over this arm
  int max_iterations = 200;    // Newton iterations per solve (each continuation part has its own)
  // A solve stops as stalled when over this many iterations its scaled residual has not
  // dropped by 1 % and its energy has not dropped by the weight times 1 mm; 0: never.
  int stall_window = 20;
  // The largest move of one body in one step: m, rad (a trust region for the energy steps).
  double max_translation_step = 2.0;
  double max_rotation_step = 0.5;
  // Coulomb friction coefficient of the support planes: a vertex sticks where it stands while
  // its stick spring needs less than mu times its normal force, and slides beyond. Infinity:
  // it always sticks.
  double support_friction = kSupportFriction;
  // A vertex that lands during a solve is held sideways by this fraction of the support's
  // stiffness, below where it hung when the solve began.
  double landing_stick_ratio = 1e-3;
  // When a direct solve fails, the references are moved there from the warm start's values in
  // this many equal parts (each tried in turn), each part solved from the last.
  std::vector<int> continuation_parts = {4, 16, 64};
  // Reuse the last Jacobian's factorization (across solves of one solver) while the steps it
  // gives still contract the residual by at least this factor; 0 turns the reuse off.
  double reuse_contraction = 0.5;
  // A body that moves farther than this from where the solve started has run away: the solve
  // stops and says which body went where, m.
  double runaway_distance = 100.0;
};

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
  std::vector<std::string> unsettled;  // bodies whose force balance is furthest from being met
  // When it did not converge: the body whose balance fails most (-1: none), the unit direction
  // of the force it is left with (vessel axes), and the ropes that hang slack from it.
  int runaway_body = -1;
  Eigen::Vector3d runaway_direction = Eigen::Vector3d::Zero();
  std::vector<std::string> slack_ropes;
  int continuation_parts = 0;        // 0: solved directly; else the parts that got there
  double force_residual = 0.0;       // N, largest generalized force on a translation
  double moment_residual = 0.0;      // N*m, largest on a rotation
  double constraint_residual = 0.0;  // m or rad
  double controller_residual = 0.0;  // m or rad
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

struct JacobianCache;

class StaticsSolver {
 public:
  explicit StaticsSolver(const SceneModel& model, const StaticsSettings& settings = {});
  ~StaticsSolver();
  StaticsSolver(const StaticsSolver&) = delete;
  StaticsSolver& operator=(const StaticsSolver&) = delete;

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
  const StaticsSettings& settings() const { return settings_; }

  // The potential energy (J) of the conservative loads and the generalized forces (N, N*m) on
  // the coupling coordinates at `config` moved by `dq` (per coupling coordinate, in the
  // solver's order: translations m, rotations rad), constraint forces zero. The forces are
  // minus the energy's gradient: what tests check by finite differences. The rope-weight lumps
  // are those of `config`. Arguments as for Solve.
  struct Potential {
    double energy = 0.0;
    std::vector<double> forces;
    std::vector<bool> rotation;  // per coordinate: a rotation (else a translation)
  };
  Potential EvaluatePotential(const Configuration& config,
                              const std::vector<StaticsTarget>& targets,
                              const std::vector<double>& dq,
                              const std::vector<bool>& rope_active = {},
                              const std::vector<double>& tugger_tension = {},
                              const std::vector<double>& support_height = {}) const;

 private:
  // Solve's stages from `config`; with `assemble`, the warm start is first closed onto the extra
  // couplings it misses (Problem::AssembleCouplings), and `assembled` tells whether that moved
  // anything.
  StaticsResult SolveFrom(Configuration& config, const std::vector<StaticsTarget>& targets,
                          const std::vector<bool>& rope_active,
                          const std::vector<double>& tugger_tension,
                          const std::vector<double>& constraint_forces,
                          const std::vector<double>& support_height, bool assemble,
                          bool& assembled) const;

  const SceneModel& model_;
  Kinematics kin_;
  StaticsSettings settings_;
  std::vector<double> initial_actuator_;  // the scene's initial actuator values
  // The last factorization, reused by the next solve while it contracts (not thread-safe: one
  // solver per thread).
  mutable std::unique_ptr<JacobianCache> cache_;
};

}  // namespace liftplan
