#include "engine/physics/private/path_row.h"

#include "engine/physics/private/rope_constraint.h"

namespace liftplan {

void PathRow::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                   const btContactSolverInfo& info) {
  // The impulse stays until the solver writes this step's back: Bullet starts the row from it
  // (articulated warm starting). No row this step: no force.
  if (!active || points.empty()) {
    internalSetAppliedImpulse(0, 0);
    return;
  }
  jac_a_.assign(static_cast<size_t>(6 + m_bodyA->getNumDofs()), 0.0);
  if (m_bodyB) jac_b_.assign(static_cast<size_t>(6 + m_bodyB->getNumDofs()), 0.0);
  bool filled[2] = {false, false};
  // One Jacobian per link: sum_i d_i . v(p_i) = (sum_i d_i) . v(p_0) + w . sum_i (p_i - p_0) x
  // d_i over the points p_i on one link.
  done_.assign(points.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) {
    if (done_[i] || points[i].kinematic) continue;
    const Point& p = points[i];
    btVector3 lin = p.dir_W, ang(0, 0, 0);
    for (size_t j = i + 1; j < points.size(); ++j) {
      const Point& q = points[j];
      if (done_[j] || q.kinematic || q.which != p.which || q.link != p.link) continue;
      lin += q.dir_W;
      ang += (q.p_W - p.p_W).cross(q.dir_W);
      done_[j] = 1;
    }
    btMultiBody* mb = p.which == 0 ? m_bodyA : m_bodyB;
    std::vector<btScalar>& jac = p.which == 0 ? jac_a_ : jac_b_;
    // Bullet writes every entry. The first link's straight into the sum (0 + x: as adding it to
    // zeros, -0 becomes +0), the others through the scratch row.
    const bool first = !filled[p.which];
    filled[p.which] = true;
    if (!first) scratch_.resize(jac.size());
    mb->fillConstraintJacobianMultiDof(p.link, p.p_W, ang, lin,
                                       first ? jac.data() : scratch_.data(), data.scratch_r,
                                       data.scratch_v, data.scratch_m);
    if (first) {
      for (double& x : jac) x = 0.0 + x;
    } else {
      for (size_t k = 0; k < jac.size(); ++k) jac[k] += scratch_[k];
    }
  }

  btMultiBodySolverConstraint& row = AddRow(rows, this, data);
  const btVector3 zero(0, 0, 0);
  const bool rope = kind_ == Kind::kRope;
  const double rel_vel =
      fillMultiBodyConstraint(row, data, jac_a_.data(), m_bodyB ? jac_b_.data() : nullptr, zero,
                              zero, zero, zero, 0, info, rope ? 0.0 : -m_maxAppliedImpulse,
                              m_maxAppliedImpulse, false, 1, false,
                              rope ? 0.0 : desired_rate - kinematic_rate) +
      kinematic_rate;
  if (row.m_jacDiagABInv <= 0) {  // nothing movable
    rows.pop_back();
    internalSetAppliedImpulse(0, 0);
    return;
  }
  if (rope) {
    MakeImplicitSpringRow(row, info.m_timeStep, stiffness, damping_ratio, extension, rel_vel,
                          m_maxAppliedImpulse);
  }
}

}  // namespace liftplan
