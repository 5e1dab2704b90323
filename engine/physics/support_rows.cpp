#include "engine/physics/private/support_rows.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <cmath>

#include "engine/physics/private/rope_constraint.h"

namespace liftplan {

SupportRows::SupportRows(btMultiBody* body, int link, const btCollisionObject* island,
                         int vertex_count, double stiffness, double friction)
    : btMultiBodyConstraint(body, nullptr, link, -1, /*numRows=*/3 * vertex_count,
                            /*isUnilateral=*/true, MAX_MULTIBODY_CONSTRAINT_TYPE),
      island_(island),
      stiffness_(stiffness),
      friction_(friction),
      vertices_(static_cast<size_t>(vertex_count)),
      force_(static_cast<size_t>(vertex_count), btVector3(0, 0, 0)) {
  m_maxAppliedImpulse = BT_LARGE_FLOAT;
  allocateJacobiansMultiDof();  // also sizes m_data, which holds the applied impulses
  for (int i = 0; i < m_numRows; ++i) internalSetAppliedImpulse(i, 0);
}

void SupportRows::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int SupportRows::getIslandIdA() const { return island_ ? island_->getIslandTag() : -1; }

void SupportRows::SetPlane(bool present, double height) {
  present_ = present;
  height_ = present ? height : 0.0;
}

void SupportRows::Start(const std::vector<btVector3>& p_W) {
  for (size_t k = 0; k < vertices_.size(); ++k) {
    Vertex& v = vertices_[k];
    v.p_W = p_W[k];
    const double depth = height_ - v.p_W.z();
    v.anchored = present_ && depth >= 0.0;
    v.anchor_W = v.p_W;
    v.bound_normal = v.anchored ? stiffness_ * depth : 0.0;
    v.limit[0] = v.limit[1] = 0.0;
    v.slipped[0] = v.slipped[1] = false;
    force_[k].setZero();
  }
}

void SupportRows::Prepare(const std::vector<btVector3>& p_W) {
  for (size_t k = 0; k < vertices_.size(); ++k) {
    Vertex& v = vertices_[k];
    v.p_W = p_W[k];
    if (!present_ || !(v.bound_normal > 0.0)) {
      v.anchored = false;
      continue;
    }
    if (!v.anchored) {  // landed in the last step: it sticks where it stands now
      v.anchored = true;
      v.anchor_W = v.p_W;
      continue;
    }
    // A sideways row that reached its friction limit slid: the anchor follows, to where the
    // spring holds just the friction force.
    for (int i = 0; i < 2; ++i) {
      if (v.slipped[i]) v.anchor_W[i] = v.p_W[i] + force_[k][i] / stiffness_;
    }
  }
}

void SupportRows::Finish(double time_step) {
  for (size_t k = 0; k < vertices_.size(); ++k) {
    Vertex& v = vertices_[k];
    const int r = 3 * static_cast<int>(k);
    force_[k] =
        btVector3(getAppliedImpulse(r + 1), getAppliedImpulse(r + 2), getAppliedImpulse(r)) /
        time_step;
    v.slipped[0] = v.limit[0] > 0.0 && std::abs(getAppliedImpulse(r + 1)) >= v.limit[0];
    v.slipped[1] = v.limit[1] > 0.0 && std::abs(getAppliedImpulse(r + 2)) >= v.limit[1];
    v.bound_normal = force_[k].z();
  }
}

double SupportRows::Reaction() const {
  double sum = 0.0;
  for (const btVector3& f : force_) sum += f.z();
  return sum;
}

void SupportRows::createConstraintRows(btMultiBodyConstraintArray& rows,
                                       btMultiBodyJacobianData& data,
                                       const btContactSolverInfo& info) {
  const double h = info.m_timeStep;
  const btVector3 zero(0, 0, 0);
  // One row: J v = n . v(p) at the vertex, an implicit spring of stiffness k whose extension
  // (the push along n at the start of the step) is `extension`, limited to [lower, upper] N s.
  // Its impulse stays for Bullet's warm start; no row: no force.
  const auto add = [&](int dof, const btVector3& p, const btVector3& n, double extension,
                       double lower, double upper) {
    btMultiBodySolverConstraint& row = AddRow(rows, this, data);
    row.m_orgDofIndex = dof;
    const double rel_vel =
        fillMultiBodyConstraint(row, data, nullptr, nullptr, zero, n, p, p, 0, info, 0, upper);
    if (row.m_jacDiagABInv <= 0) {  // nothing movable
      rows.pop_back();
      internalSetAppliedImpulse(dof, 0);
      return false;
    }
    MakeImplicitSpringRow(row, h, stiffness_, kNormalDamping, extension, rel_vel, upper);
    row.m_lowerLimit = lower;
    return true;
  };
  for (size_t k = 0; k < vertices_.size(); ++k) {
    Vertex& v = vertices_[k];
    const int r = 3 * static_cast<int>(k);
    const double depth = height_ - v.p_W.z();
    if (!(present_ && depth > -kReach) ||
        !add(r, v.p_W, btVector3(0, 0, 1), depth, 0.0, m_maxAppliedImpulse)) {
      internalSetAppliedImpulse(r, 0);
    }
    for (int i = 0; i < 2; ++i) {
      v.limit[i] = 0.0;
      const double limit = friction_ * v.bound_normal * h;
      const btVector3 n = i == 0 ? btVector3(1, 0, 0) : btVector3(0, 1, 0);
      if (present_ && v.anchored && limit > 0.0 &&
          add(r + 1 + i, v.p_W, n, v.anchor_W[i] - v.p_W[i], -limit, limit)) {
        v.limit[i] = limit;
      } else {
        internalSetAppliedImpulse(r + 1 + i, 0);
      }
    }
  }
}

}  // namespace liftplan
