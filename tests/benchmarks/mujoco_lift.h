// The same lift in MuJoCo 2.2, for side-by-side benchmarks and the equivalence test: an MJCF
// model written from a compiled SceneModel and one state of it (a statics equilibrium), never by
// hand, so it stays the scene's own when the scene changes.
//
// What the model holds.
// - Crane parts and the vessel are fixed where the state has them (a crane hanging still): they
//   are the world. Gravity is the scene's in vessel axes (GravityInVessel).
// - Hooks, loads and rigging are MuJoCo bodies with the scene's mass, COG and inertia tensor, at
//   the state's poses (so qpos0 is the state). Each tree of pinned or fixed couplings is a
//   kinematic tree as in SceneWorld: its root the tree's first body in body order with a free
//   joint, a ball joint at each pin (at the child's pin vertex), no joint for a fixed coupling.
//   A coupling that closes a loop, one to a crane part other than all-free, or any other DOF
//   pattern is refused (std::invalid_argument).
// - Each rope, sling or grommet is one spatial tendon over the one span of its path that moves
//   (the state's path, ComputeRopePath): between a site at the span's start (a sheave's tangent
//   point, fixed with the crane; or a vertex) and one at its end. A rope with more than one
//   moving span is refused. With m parts along that span, the rope's length is c + m l (l the
//   tendon's length, c the rest of the path in the state, wraps and tackle term included), so
//   the line tension T = k (c + m l - L0), k = EA / L0, is the tendon force m T = m^2 k (l - l0)
//   with l0 = (L0 - c) / m: a length limit [0, l0] whose constraint acts only when stretched.
//   MuJoCo's negative solreflimit (-K', -B') is not in N/m. At a constant impedance d (solimp
//   d0 = dmax = d) the limit sets the tendon's acceleration to (1 - d) a0 - B' v - K' r (a0 the
//   unconstrained one, r the stretch, v its rate) with the regularisation R = (1 - d) A0 / d,
//   A0 the tendon's tendon_invweight0 (J M^-1 J^T at qpos0). A spring k_t and damper c_t on the
//   mass 1 / A0 is then K' = (1 - d) A0 k_t, B' = (1 - d) A0 c_t, so solref is set per tendon
//   after compiling, with k_t = m^2 k and c_t = 2 zeta sqrt(k_t / A0) (zeta the rope's damping
//   ratio, as SceneWorld's rope row). At rest the limit force is k_t r exactly (R f = aref); in
//   motion the constrained acceleration is (1 - d) times the free one, so d is kept at 1e-3.
// - Rope weight (weight/m x parts x span length, half at each end of a span, as SceneWorld) on
//   the moving ends, and tuggers (constant tension along the line to their vessel point) are
//   applied in MuJoCo's passive-force callback, inside mj_step, at the step's positions.
// - Winches: SetWinchTarget ramps the payout as SceneWorld does, at the speed limit of the
//   scene's table at the line tension of the last step; the tendon's limit and solref follow it.
//
// Only one MujocoLift may exist at a time (the passive callback is MuJoCo's global one).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"
#include "engine/statics/statics.h"

namespace liftplan {

// The state the MuJoCo model is written at.
struct MujocoLiftState {
  std::vector<Pose> poses;                 // per body, X_VB
  std::vector<double> actuator;            // per actuator: winch payout (m)
  std::vector<bool> rope_active;           // per rope
  std::vector<double> tugger_tension;      // per rope: N (tuggers)
  std::vector<std::vector<bool>> touched;  // per rope: path points touched
};
MujocoLiftState MujocoLiftStateOf(const StaticsResult& r);

// One rope as a tendon.
struct MujocoTendon {
  int rope = -1;
  int winch = -1;          // actuator index of its winch, or -1 (a sling)
  int multiplicity = 1;    // parts along the moving span
  double fixed = 0.0;      // c: the rest of the path, m
  double stiffness = 0;    // k = EA / L0, N/m of the line
  double unstretched = 0;  // L0, m
  // The span's ends: scene body indices as WriteMujocoLift writes them, MuJoCo body ids (0: the
  // world) once MujocoLift has compiled the model.
  int body_a = -1, body_b = -1;
  double half_weight = 0.0;  // kg/m of span length at each end: 0.5 x weight/m x parts
};

struct MujocoTugger {
  int rope = -1;
  int body = -1;  // the moving end's body, as MujocoTendon::body_a
  int site = -1;  // MuJoCo site id of the moving end, once compiled
  std::string site_name;
  Eigen::Vector3d anchor;    // the fixed end, V frame
  double tension = 0.0;      // N
  double half_weight = 0.0;  // kg/m of line length (0.5 x weight/m x parts)
};

// The MJCF text and what the callbacks need to know about it.
struct MujocoLiftModel {
  std::string xml;
  std::vector<MujocoTendon> tendons;  // tendon i of the model
  std::vector<MujocoTugger> tuggers;
  std::vector<int> mj_body;         // per scene body: MuJoCo body id, or 0 for the fixed ones
  std::vector<int> site_a, site_b;  // per tendon: MuJoCo site ids of the span ends
};
// Throws std::invalid_argument for what the model cannot hold (see above).
MujocoLiftModel WriteMujocoLift(const SceneModel& model, const MujocoLiftState& state,
                                double time_step);

class MujocoLift {
 public:
  static constexpr double kImpedance = 1e-3;
  // Writes and compiles the model; throws std::runtime_error with MuJoCo's message.
  MujocoLift(const SceneModel& model, const MujocoLiftState& state, double time_step);
  ~MujocoLift();
  MujocoLift(const MujocoLift&) = delete;
  MujocoLift& operator=(const MujocoLift&) = delete;

  // One mj_step, after the winch ramps.
  void Step();
  void SetWinchTarget(int actuator, double payout);
  double WinchPayout(int actuator) const;

  // Over the last step: the line tension of a rope (N, one part): its tendon's limit force / m.
  double LineTension(int rope) const;
  // The tendon's own length now (m, one part along the moving span).
  double TendonLength(int rope) const;
  const MujocoTendon& Tendon(int rope) const;
  Eigen::Vector3d BodyPosition(int body) const;  // X_VB origin, as the scene's body frame
  double Time() const;
  // Viscous damping on every DOF (rate x its diagonal inertia at qpos0), 1/s: for settling.
  void SetSettlingDamping(double rate_per_sec);
  // Velocity of every free joint's translation (m/s): a disturbance to settle from.
  void PushRoots(const Eigen::Vector3d& v);
  // Writes MuJoCo's default solreflimit and solimplimit back (the stiffness not rescaled): for
  // the test that shows the rescaling matters.
  void UseDefaultSolref();

  const mjModel* mj_model() const { return m_; }
  const mjData* mj_data() const { return d_; }
  const MujocoLiftModel& written() const { return lift_; }

 private:
  static void Passive(const mjModel* m, mjData* d);
  int TendonOf(int rope) const;
  void SetUnstretched(size_t tendon, double l0);

  const SceneModel& model_;
  MujocoLiftModel lift_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  double h_ = 0.0;
  std::vector<double> payout_, target_;  // per actuator
  std::vector<int> tendon_of_rope_;
  Eigen::Vector3d gravity_;
};

}  // namespace liftplan
