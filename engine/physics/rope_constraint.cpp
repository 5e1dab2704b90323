#include "engine/physics/private/rope_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <type_traits>

// A float Bullet and a double Bullet link against each other and crash later: pin it here.
static_assert(
    std::is_same<btScalar, double>::value,
    "liftplan needs Bullet built with BT_USE_DOUBLE_PRECISION (pkg-config bullet-float64)");

namespace liftplan {
namespace {

// A constraint on a link without a collider gets island -1 on both ends and Bullet skips it
// silently, so every body we build has one.
int IslandTagOf(const btMultiBody* body, int link) {
  if (body == nullptr) return -1;
  const btMultiBodyLinkCollider* collider =
      link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return collider != nullptr ? collider->getIslandTag() : -1;
}

}  // namespace

RopeConstraint::RopeConstraint(const RopeConstraintEnd& a, const RopeConstraintEnd& b,
                               double stiffness, double rest_length, double damping_ratio)
    : btMultiBodyConstraint(a.body, b.body, a.link, b.link, /*numRows=*/1, /*isUnilateral=*/true,
                            MAX_MULTIBODY_CONSTRAINT_TYPE),
      pivot_a_(a.pivot),
      pivot_b_(b.pivot),
      stiffness_(stiffness),
      rest_length_(rest_length),
      damping_ratio_(damping_ratio) {
  m_maxAppliedImpulse = BT_LARGE_FLOAT;  // Bullet's default, 100 N s, is nothing for tonnes
  allocateJacobiansMultiDof();           // also sizes m_data, which holds the applied impulse
}

void RopeConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int RopeConstraint::getIslandIdA() const { return IslandTagOf(m_bodyA, m_linkA); }
int RopeConstraint::getIslandIdB() const { return IslandTagOf(m_bodyB, m_linkB); }

void RopeConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                          btMultiBodyJacobianData& data,
                                          const btContactSolverInfo& info) {
  internalSetAppliedImpulse(0, 0);  // no row => zero tension, not last step's
  const btVector3 p_WA = m_bodyA->localPosToWorld(m_linkA, pivot_a_);
  const btVector3 p_WB = m_bodyB->localPosToWorld(m_linkB, pivot_b_);
  const btVector3 d_W = p_WB - p_WA;
  const double length = d_W.length();
  if (length < 1e-9) return;           // no direction: a rope folded onto itself carries nothing
  const btVector3 n_W = d_W / length;  // A -> B; a positive impulse pulls A and B together

  btMultiBodySolverConstraint& row = AddRow(rows, this, data);
  // J_A = n at A, J_B = -n at B, so rel_vel = n.(v_A - v_B) = -Ldot (before the impulse; Bullet
  // has already added this step's gravity and external forces to the velocities).
  double rel_vel = fillMultiBodyConstraint(row, data, nullptr, nullptr, btVector3(0, 0, 0), n_W,
                                           p_WA, p_WB, 0, info, 0, m_maxAppliedImpulse);
  rel_vel += n_W.dot(extra_v_a_ - extra_v_b_);
  if (row.m_jacDiagABInv <= 0) {  // both ends immovable: drop the row again
    rows.pop_back();
    return;
  }

  MakeImplicitSpringRow(row, info.m_timeStep, stiffness_, damping_ratio_, length - rest_length_,
                        rel_vel, m_maxAppliedImpulse);
}

btMultiBodySolverConstraint& AddRow(btMultiBodyConstraintArray& rows, btMultiBodyConstraint* owner,
                                    const btMultiBodyJacobianData& data) {
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_orgConstraint = owner;
  row.m_orgDofIndex = 0;
  row.m_relpos1CrossNormal.setZero();
  row.m_contactNormal1.setZero();
  row.m_relpos2CrossNormal.setZero();
  row.m_contactNormal2.setZero();
  row.m_angularComponentA.setZero();
  row.m_angularComponentB.setZero();
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  return row;
}

void MakeImplicitSpringRow(btMultiBodySolverConstraint& row, double time_step, double stiffness,
                           double damping_ratio, double extension, double rel_vel,
                           double max_impulse) {
  // lambda = h T, T = k (e + h Ldot+) + c Ldot+, Ldot+ = -(rel_vel + d lambda), d = J M^-1 J^T:
  //   lambda (1 + gamma d) = h k e - gamma rel_vel,  gamma = h (h k + c).
  // As a Bullet row (PGS: dlambda = D (rhs - cfm lambda - J v)) that is D = 1 / (d + 1/gamma),
  // cfm = D / gamma, rhs = (D / gamma) (h k e - gamma rel_vel), limits [0, large].
  const double h = time_step;
  const double k = stiffness;
  const double effective_mass = row.m_jacDiagABInv;  // 1 / d
  const double c = 2.0 * damping_ratio * std::sqrt(k * effective_mass);
  const double gamma = h * (h * k + c);
  const double d = 1.0 / effective_mass;
  const double big_d = 1.0 / (d + 1.0 / gamma);
  row.m_jacDiagABInv = big_d;
  row.m_rhs = big_d / gamma * (h * k * extension - gamma * rel_vel);
  row.m_rhsPenetration = 0;
  row.m_cfm = big_d / gamma;
  row.m_lowerLimit = 0;  // tension only
  row.m_upperLimit = max_impulse;
}

}  // namespace liftplan
