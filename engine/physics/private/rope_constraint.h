// Elastic, tension-only rope as one unilateral Bullet Featherstone constraint row. PRIVATE to the
// engine target: only engine/physics/*.cpp include this header (it pulls in Bullet).
//
// The row is an implicit spring (backward Euler on the rope force):
//   impulse per step  lambda = h T >= 0,   T = k (e + h Ldot+) + c Ldot+,
// where e is the extension at the start of the step and Ldot+ the length rate after the impulse,
// which Bullet's PGS solves for (one row alone is solved exactly in one pass). It is L-stable for
// any stiffness, and its numerical damping of the axial mode (zeta ~ h omega / 2) is what lets a
// stiff wire run at 1 kHz.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <LinearMath/btVector3.h>

namespace liftplan {

// One end of a rope: a point on a multibody link (link -1 = base), given in that link's frame.
struct RopeConstraintEnd {
  btMultiBody* body = nullptr;
  int link = -1;
  btVector3 pivot{0, 0, 0};  // m, link frame
};

// A new row of `owner` with Bullet's per-row fields cleared, ready for fillMultiBodyConstraint.
btMultiBodySolverConstraint& AddRow(btMultiBodyConstraintArray& rows, btMultiBodyConstraint* owner,
                                    const btMultiBodyJacobianData& data);

// Turns a row that fillMultiBodyConstraint has filled (its jacDiagABInv the effective mass along
// the rope) into the implicit tension-only spring above. stiffness: N/m; damping_ratio: fraction
// of critical; extension: m at the start of the step; rel_vel: what fillMultiBodyConstraint
// returned (-Ldot, plus any prescribed end velocity); max_impulse: N*s.
void MakeImplicitSpringRow(btMultiBodySolverConstraint& row, double time_step, double stiffness,
                           double damping_ratio, double extension, double rel_vel,
                           double max_impulse);

class RopeConstraint : public btMultiBodyConstraint {
 public:
  // stiffness: N/m of the whole rope (all parts); rest_length: m; damping_ratio: fraction of
  // critical for the rope's axial mode, c = 2 zeta sqrt(k m_eff), with m_eff = 1 / (J M^-1 J^T)
  // the effective mass of both ends along the rope at the current pose (rotation included).
  RopeConstraint(const RopeConstraintEnd& a, const RopeConstraintEnd& b, double stiffness,
                 double rest_length, double damping_ratio);

  // Prescribed velocity of an end that is not in its body's velocity vector: an anchor that the
  // caller moves by setting its pose before each step (m/s, world).
  void SetExtraVelocities(const btVector3& v_a, const btVector3& v_b) {
    extra_v_a_ = v_a;
    extra_v_b_ = v_b;
  }
  // Total tension over the last step (N, >= 0; exactly 0 when the row clamped at its bound).
  double Tension(double time_step) {
    return getAppliedImpulse(0) / time_step;
  }  // Bullet: non-const

  // btMultiBodyConstraint interface.
  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void debugDraw(btIDebugDraw*) override {}
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  btVector3 pivot_a_;
  btVector3 pivot_b_;
  double stiffness_;
  double rest_length_;
  double damping_ratio_;
  btVector3 extra_v_a_{0, 0, 0};
  btVector3 extra_v_b_{0, 0, 0};
};

}  // namespace liftplan
