// The scene world's dynamics and constraint solver for lifts that hang from driven cranes: the
// rope and length rows (PathRow) on floating trees of ball and fixed joints (hooks, spreaders,
// loads), solved directly; Bullet's articulated-body pass and Gauss-Seidel otherwise.
//
// Why: for a lift's few stiff rows on a few small multibodies, Bullet's Featherstone path is
// mostly overhead. Its articulated-body pass runs in spatial algebra per link, and its solver
// sets up every row with its own response through the articulated bodies
// (calcAccelerationDeltasMultiDof, which inverts the base's 6x6 articulated inertia again on
// every call) before sweeping the rows. Here, in maximal coordinates per tree:
//   - each body's pose, twist xi = (omega, v) at its COM in world axes and D = diag(I, m), from
//     Bullet's state (its forward kinematics, its velocity vector);
//   - each joint as constraint rows C xi = 0 on its two bodies (the pivot's velocity; at a
//     fixed joint also the angular velocity), and S = C D^-1 C^T, Cholesky-factored;
//   - the step's velocities after the forces (ExternalStep): Newton-Euler, D xi' = F - (omega x
//     I omega, 0) + C^T nu with C xi' = -beta (the pivots' centripetal terms), which is
//     u' = M^-1 (tau - c(q, u)) of the reduced coordinates Bullet integrates;
//   - each row's Jacobian on each body it touches, g = (arm x dir, dir), and the Delassus matrix
//     A = G M^-1 G^T = G D^-1 G^T - (L^-1 C D^-1 G^T)^T (L^-1 C D^-1 G^T);
//   - the step's impulses: the exact solution of the mixed LCP (A + K) lambda = b, lambda >= 0
//     on the ropes complementary to the residual (K and b: the implicit spring of
//     rope_constraint.h for a rope, 0 and the wanted rate for a length row), by block principal
//     pivoting from the last step's taut set (Judice & Pires 1994), falling back to single
//     pivots on the last infeasible row (Murty 1974) should the blocks cycle: finite, since
//     A + K is positive definite. Bullet's PGS solves the same LCP to a tolerance.
// Bullet's velocity vector gets the change once, in Bullet's coordinates (the base's twist; a
// ball's rate, the child's angular velocity relative to its parent in the child's axes), and
// Bullet integrates the positions as before. Results agree with Bullet's own path to about
// 1e-10 m (tests/engine/physics/scene_world_direct_test.cpp).
// PRIVATE to the physics layer (it pulls in Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "engine/physics/private/mixed_lcp.h"

namespace liftplan {

class PathRow;

class RowSolver : public btMultiBodyConstraintSolver {
 public:
  void solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies,
                           btPersistentManifold** manifolds, int num_manifolds,
                           btTypedConstraint** constraints, int num_constraints,
                           btMultiBodyConstraint** mb_constraints, int num_mb_constraints,
                           const btContactSolverInfo& info, btIDebugDraw* drawer,
                           btDispatcher* dispatcher) override;

  // Whether the direct solve can take these constraints (it also needs an invertible system,
  // which only Solve finds out), and the direct solve of all of them at once; false, having
  // changed nothing, if it cannot.
  bool Eligible(btMultiBodyConstraint** c, int n) const;
  bool SolveAll(btMultiBodyConstraint** c, int n, const btContactSolverInfo& info);

  // In place of Bullet's articulated-body pass: the velocities after the applied forces (with
  // gravity, which the world's applyGravity has added to them) over a step h, u* = u + h M^-1 (tau
  // - c(q, u)), for multibodies that DynamicsEligible takes, by Newton-Euler on their bodies with
  // their joints as constraints. Needs Bullet's forward kinematics of the step. The change is
  // applied, with the impulses', by the Solve that follows (SolveAll); until then nothing of
  // Bullet's has changed. False if a system is not positive definite.
  static bool TreeEligible(const btMultiBody* mb);
  static bool DynamicsEligible(btMultiBody* mb);
  bool ExternalStep(btMultiBody** mbs, int count, double h);

  // Off: every island goes to Bullet's Gauss-Seidel (tests compare the two).
  bool direct_enabled = true;

 private:
  // A body of a multibody of the island (base or link): pose, twist and inverse inertia in
  // world axes at its COM, and the change of its twist.
  struct Body {
    Eigen::Vector3d x = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero(),
                    v = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero(),
                    dv = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), I = Eigen::Matrix3d::Zero(),
                    Iinv = Eigen::Matrix3d::Zero();
    double m = 0, inv_m = 0;
  };
  // A joint of a tree as constraint rows on its two bodies' twists xi = (omega, v):
  // C_p xi_p + C_c xi_c = 0. On each side, the pivot's velocity v + omega x r as the rows
  // [A, s I] (A = -[r]x, s = +1 on the parent; the negatives on the child); at a fixed joint also
  // the angular velocity, [t I, 0] (t = +1, -1).
  struct Side {
    int body = 0;                                 // into bodies_
    Eigen::Vector3d r = Eigen::Vector3d::Zero();  // the pivot from the body's COM
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    double s = 1, t = 1;
  };
  struct Joint {
    Side side[2];  // parent, child
    int rows = 3;
    int offset = 0;  // its first row in the multibody's S
    int dof = 0;     // a ball's first coordinate after Bullet's 6 base ones
  };
  struct Multi {
    btMultiBody* mb = nullptr;
    int body0 = 0, nb = 0;       // its bodies in bodies_
    int joint0 = 0, nj = 0;      // its joints in joints_
    int m = 0;                   // joint rows
    std::vector<double> L;       // m x m: S = C D^-1 C^T = L L^T
    std::vector<int> rows;       // rows touching it
    std::vector<double> Y;       // rows x m: L^-1 C D^-1 g
    std::vector<double> du_ext;  // ExternalStep's change of the velocity vector, not yet applied
  };
  // A row's share of J on one body, g = (arm x dir, dir) summed over its points there, and
  // z = D^-1 g.
  struct Touch {
    int row = 0, multi = 0, body = 0;
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero(), z = g;
  };
  struct Row {
    PathRow* owner = nullptr;
    int multi[2] = {-1, -1};  // into multis_
    int touch0 = 0, touches = 0;
    double rel_vel = 0;  // J u before the impulse, plus the kinematic rate
    double b = 0;
    bool unilateral = false;
    bool taut_before = false;  // pulled in the last step: starts in the pivoting's free set
  };

  int MultiIndex(btMultiBody* mb);
  bool BuildMulti(Multi& m);
  void Twists(Multi& m, const double* u);
  void SubtractJointForces(const Multi& m);
  void AddInCoordinates(const Multi& m, double scale, const double* u,
                        std::vector<double>& out) const;
  static void JointBlock(const Side& a, int rows_a, const Side& k, int rows_k, const Body& b,
                         double* out, int stride);
  // The stages of a direct solve: the rows and their multibodies, each row's share of J on each
  // body, A = G M^-1 G^T, each row's own terms, the LCP, the impulses applied.
  bool Solve(btMultiBodyConstraint** c, int n, const btContactSolverInfo& info);
  void Touches();
  void Delassus();
  void RowTerms(double h);
  void Apply();
  bool SolveLcp();

  std::vector<Multi> multis_;
  int used_multis_ = 0;
  int prebuilt_ = 0;  // multibodies built by ExternalStep for the Solve that follows
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Touch> touches_;
  std::vector<int> by_body_, touch_order_, fill_;  // the touches by body
  std::vector<Row> rows_;
  std::vector<double> mu_;
  std::vector<double> A_;       // rows x rows: A + C
  std::vector<double> lambda_;  // rows
  std::vector<char> free_;      // in the pivoting's free set
  std::vector<double> b_, delta_;
  std::vector<char> unilateral_;
  MixedLcp lcp_;
};

}  // namespace liftplan
