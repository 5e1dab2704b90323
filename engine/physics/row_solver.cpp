#include "engine/physics/private/row_solver.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "engine/physics/private/bt_convert.h"
#include "engine/physics/private/mixed_lcp.h"
#include "engine/physics/private/path_row.h"

namespace liftplan {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

}  // namespace

// C_a D_b^-1 C_k^T for two joint sides on body b: rows of a, columns of k, into out (row-major,
// stride `stride`).
void RowSolver::JointBlock(const Side& a, int rows_a, const Side& k, int rows_k, const Body& b,
                           double* out, int stride) {
  const Eigen::Matrix3d AI = a.A * b.Iinv;
  const Eigen::Matrix3d LL =
      AI * k.A.transpose() + (a.s * k.s * b.inv_m) * Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * stride + j] += LL(i, j);
  }
  if (rows_k == 6) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) out[i * stride + 3 + j] += k.t * AI(i, j);
    }
  }
  if (rows_a == 6) {
    const Eigen::Matrix3d IA = b.Iinv * k.A.transpose();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) out[(3 + i) * stride + j] += a.t * IA(i, j);
    }
    if (rows_k == 6) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out[(3 + i) * stride + 3 + j] += a.t * k.t * b.Iinv(i, j);
      }
    }
  }
}

void RowSolver::solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies,
                                    btPersistentManifold** manifolds, int num_manifolds,
                                    btTypedConstraint** constraints, int num_constraints,
                                    btMultiBodyConstraint** mb_constraints, int num_mb_constraints,
                                    const btContactSolverInfo& info, btIDebugDraw* drawer,
                                    btDispatcher* dispatcher) {
  if (num_manifolds == 0 && num_constraints == 0 && Eligible(mb_constraints, num_mb_constraints) &&
      SolveAll(mb_constraints, num_mb_constraints, info)) {
    return;
  }
  btMultiBodyConstraintSolver::solveMultiBodyGroup(bodies, num_bodies, manifolds, num_manifolds,
                                                   constraints, num_constraints, mb_constraints,
                                                   num_mb_constraints, info, drawer, dispatcher);
}

bool RowSolver::SolveAll(btMultiBodyConstraint** c, int n, const btContactSolverInfo& info) {
  if (!direct_enabled || !Solve(c, n, info)) return false;
  m_analyticsData.m_numIterationsUsed = 0;
  m_analyticsData.m_remainingLeastSquaresResidual = 0;
  return true;
}

// A floating tree of ball and fixed joints, every body with mass and inertia.
bool RowSolver::TreeEligible(const btMultiBody* mb) {
  if (mb->hasFixedBase() || mb->isBaseKinematic() || mb->isUsingRK4Integration()) return false;
  const btVector3& I = mb->getBaseInertia();
  if (!(mb->getBaseMass() > 0 && I.x() > 0 && I.y() > 0 && I.z() > 0)) return false;
  for (int l = 0; l < mb->getNumLinks(); ++l) {
    const btMultibodyLink& link = mb->getLink(l);
    if (link.m_jointType != btMultibodyLink::eSpherical &&
        link.m_jointType != btMultibodyLink::eFixed) {
      return false;
    }
    const btVector3& J = link.m_inertiaLocal;
    if (!(link.m_mass > 0 && J.x() > 0 && J.y() > 0 && J.z() > 0)) return false;
  }
  return true;
}

// Only PathRows, on trees that TreeEligible takes.
bool RowSolver::Eligible(btMultiBodyConstraint** c, int n) const {
  for (int i = 0; i < n; ++i) {
    if (c[i]->getConstraintType() != kPathRowType) return false;
    for (btMultiBody* mb : {c[i]->getMultiBodyA(), c[i]->getMultiBodyB()}) {
      if (mb && !TreeEligible(mb)) return false;
    }
  }
  return true;
}

int RowSolver::MultiIndex(btMultiBody* mb) {
  for (int i = 0; i < used_multis_; ++i) {
    if (multis_[static_cast<size_t>(i)].mb == mb) return i;
  }
  if (static_cast<size_t>(used_multis_) == multis_.size()) multis_.emplace_back();
  Multi& m = multis_[static_cast<size_t>(used_multis_)];
  m.mb = mb;
  m.rows.clear();
  return used_multis_++;
}

// The multibody's bodies (base, links) with their poses, twists and inverse inertias, its joints
// as constraint rows C (3 at a spherical joint: the pivot's velocity on both bodies; 6 at a
// fixed one: and the angular velocity), and S = C D^-1 C^T factored.
bool RowSolver::BuildMulti(Multi& m) {
  const btMultiBody& mb = *m.mb;
  const int links = mb.getNumLinks();
  m.body0 = static_cast<int>(bodies_.size());
  m.joint0 = static_cast<int>(joints_.size());
  const auto add_body = [&](const Eigen::Vector3d& x, const Eigen::Matrix3d& R,
                            const btVector3& inertia, double mass) {
    Body b;
    b.x = x;
    b.R = R;
    b.Iinv = R * ToEigen(inertia).cwiseInverse().asDiagonal() * R.transpose();
    b.I = R * ToEigen(inertia).asDiagonal() * R.transpose();
    b.m = mass;
    b.inv_m = 1.0 / mass;
    bodies_.push_back(b);
  };
  add_body(ToEigen(mb.getBasePos()), ToEigen(btMatrix3x3(mb.getWorldToBaseRot().inverse())),
           mb.getBaseInertia(), mb.getBaseMass());
  int rows = 0;
  for (int l = 0; l < links; ++l) {
    const btMultibodyLink& link = mb.getLink(l);
    const btTransform& X = link.m_cachedWorldTransform;
    add_body(ToEigen(X.getOrigin()), ToEigen(X.getBasis()), link.m_inertiaLocal, link.m_mass);
    const Body& c = bodies_.back();
    const Body& p = bodies_[static_cast<size_t>(m.body0 + link.m_parent + 1)];
    const bool ball = link.m_jointType == btMultibodyLink::eSpherical;
    const Eigen::Vector3d x_j = c.x - c.R * ToEigen(link.m_dVector);  // the pivot
    Joint j;
    j.side[0].body = m.body0 + link.m_parent + 1;
    j.side[0].r = x_j - p.x;
    j.side[0].A = -Skew(j.side[0].r);
    j.side[1].body = static_cast<int>(bodies_.size()) - 1;
    j.side[1].r = x_j - c.x;
    j.side[1].A = Skew(j.side[1].r);
    j.side[1].s = -1;
    j.side[1].t = -1;
    j.rows = ball ? 3 : 6;
    j.offset = rows;
    j.dof = link.m_dofOffset;
    joints_.push_back(j);
    rows += j.rows;
  }
  m.nb = links + 1;
  m.nj = links;
  m.m = rows;
  m.du_ext.clear();
  Twists(m, mb.getVelocityVector());
  m.L.assign(static_cast<size_t>(rows * rows), 0.0);
  // S = sum over bodies of C_jb D_b^-1 C_kb^T for the joints j, k at body b (lower triangle).
  for (int a = 0; a < m.nj; ++a) {
    const Joint& ja = joints_[static_cast<size_t>(m.joint0 + a)];
    for (const Side& sa : ja.side) {
      for (int k = 0; k <= a; ++k) {
        const Joint& jk = joints_[static_cast<size_t>(m.joint0 + k)];
        for (const Side& sk : jk.side) {
          if (sk.body != sa.body) continue;
          JointBlock(sa, ja.rows, sk, jk.rows, bodies_[static_cast<size_t>(sa.body)],
                     m.L.data() + ja.offset * rows + jk.offset, rows);
        }
      }
    }
  }
  return rows == 0 || Cholesky(m.L.data(), rows);
}

// Each body's (dw, dv) -= D^-1 C^T mu over the multibody's joints, mu_ its joint multipliers.
void RowSolver::SubtractJointForces(const Multi& m) {
  for (int k = 0; k < m.nj; ++k) {
    const Joint& j = joints_[static_cast<size_t>(m.joint0 + k)];
    const Eigen::Map<const Eigen::Vector3d> mu_lin(mu_.data() + j.offset);
    for (const Side& side : j.side) {
      Body& b = bodies_[static_cast<size_t>(side.body)];
      Eigen::Vector3d f_w = side.A.transpose() * mu_lin;
      if (j.rows == 6) f_w += side.t * Eigen::Map<const Eigen::Vector3d>(mu_.data() + j.offset + 3);
      b.dw -= b.Iinv * f_w;
      b.dv -= (side.s * b.inv_m) * mu_lin;
    }
  }
}

// out += scale times the bodies' (dw, dv) in Bullet's coordinates: the base's twist, and a
// ball's rate R_c^T (dw_c - dw_p), less (R_c^T omega_c) x q' where u (the velocities the rates
// q' are read from) is given.
void RowSolver::AddInCoordinates(const Multi& m, double scale, const double* u,
                                 std::vector<double>& out) const {
  const Body& base = bodies_[static_cast<size_t>(m.body0)];
  for (int q = 0; q < 3; ++q) {
    out[static_cast<size_t>(q)] += scale * base.dw(q);
    out[static_cast<size_t>(3 + q)] += scale * base.dv(q);
  }
  for (int k = 0; k < m.nj; ++k) {
    const Joint& j = joints_[static_cast<size_t>(m.joint0 + k)];
    if (j.rows != 3) continue;
    const Body& c = bodies_[static_cast<size_t>(j.side[1].body)];
    const Body& p = bodies_[static_cast<size_t>(j.side[0].body)];
    Eigen::Vector3d rate = c.R.transpose() * (c.dw - p.dw);
    if (u)
      rate -=
          (c.R.transpose() * c.w).cross(Eigen::Vector3d(u[6 + j.dof], u[7 + j.dof], u[8 + j.dof]));
    for (int q = 0; q < 3; ++q) out[static_cast<size_t>(6 + j.dof + q)] += scale * rate(q);
  }
}

// Each body's twist from Bullet's velocity vector: a ball's rates are the child's angular
// velocity relative to its parent, in the child's axes.
void RowSolver::Twists(Multi& m, const double* u) {
  Body& base = bodies_[static_cast<size_t>(m.body0)];
  base.w = Eigen::Vector3d(u[0], u[1], u[2]);
  base.v = Eigen::Vector3d(u[3], u[4], u[5]);
  for (int k = 0; k < m.nj; ++k) {
    const Joint& j = joints_[static_cast<size_t>(m.joint0 + k)];
    const Body& p = bodies_[static_cast<size_t>(j.side[0].body)];
    Body& c = bodies_[static_cast<size_t>(j.side[1].body)];
    c.w = p.w;
    if (j.rows == 3) c.w += c.R * Eigen::Vector3d(u[6 + j.dof], u[7 + j.dof], u[8 + j.dof]);
    c.v = p.v + p.w.cross(j.side[0].r) - c.w.cross(j.side[1].r);
  }
}

// And what Newton-Euler here leaves out: damping, joint torques; Bullet's own options as set.
bool RowSolver::DynamicsEligible(btMultiBody* mb) {
  if (!TreeEligible(mb) || mb->isUsingGlobalVelocities() || !mb->getUseGyroTerm() ||
      mb->getLinearDamping() != 0 || mb->getAngularDamping() != 0) {
    return false;
  }
  for (int l = 0; l < mb->getNumLinks(); ++l) {
    const btScalar* tau = mb->getJointTorqueMultiDof(l);
    for (int k = 0; k < mb->getLink(l).m_dofCount; ++k) {
      if (tau[k] != 0) return false;
    }
  }
  return true;
}

bool RowSolver::ExternalStep(btMultiBody** mbs, int count, double h) {
  used_multis_ = 0;
  bodies_.clear();
  joints_.clear();
  prebuilt_ = 0;
  for (int i = 0; i < count; ++i) {
    if (!DynamicsEligible(mbs[i])) continue;
    if (!BuildMulti(multis_[static_cast<size_t>(MultiIndex(mbs[i]))])) {
      used_multis_ = 0;
      return false;
    }
  }
  // Newton-Euler at each COM in world axes, D xi' = F - (omega x I omega, 0) + C^T nu, with the
  // joints' accelerations: C xi' = -beta, beta = omega_p x (omega_p x r_p) - omega_c x (omega_c
  // x r_c) (a fixed joint's angular rows: 0). So nu = -S^-1 (C D^-1 F' + beta).
  for (int i = 0; i < used_multis_; ++i) {
    Multi& m = multis_[static_cast<size_t>(i)];
    btMultiBody& mb = *m.mb;
    for (int k = 0; k < m.nb; ++k) {
      Body& b = bodies_[static_cast<size_t>(m.body0 + k)];
      const Eigen::Vector3d f =
          k == 0 ? ToEigen(mb.getBaseForce()) : ToEigen(mb.getLinkForce(k - 1));
      const Eigen::Vector3d tau =
          k == 0 ? ToEigen(mb.getBaseTorque()) : ToEigen(mb.getLinkTorque(k - 1));
      b.dw = b.Iinv * (tau - b.w.cross(b.I * b.w));
      b.dv = b.inv_m * f;
    }
    if (m.m > 0) {
      mu_.assign(static_cast<size_t>(m.m), 0.0);
      for (int k = 0; k < m.nj; ++k) {
        const Joint& j = joints_[static_cast<size_t>(m.joint0 + k)];
        Eigen::Vector3d lin = Eigen::Vector3d::Zero();
        Eigen::Vector3d ang = Eigen::Vector3d::Zero();
        for (const Side& side : j.side) {
          const Body& b = bodies_[static_cast<size_t>(side.body)];
          lin += side.A * b.dw + side.s * b.dv + side.s * b.w.cross(b.w.cross(side.r));
          ang += side.t * b.dw;
        }
        for (int q = 0; q < 3; ++q) mu_[static_cast<size_t>(j.offset + q)] = lin(q);
        if (j.rows == 6) {
          for (int q = 0; q < 3; ++q) mu_[static_cast<size_t>(j.offset + 3 + q)] = ang(q);
        }
      }
      CholeskySolve(m.L.data(), m.m, mu_.data());
      SubtractJointForces(m);
    }
    // In Bullet's coordinates, a ball's rate q' (in the child's axes) changes at
    // R_c^T (omega'_c - omega'_p) - (R_c^T omega_c) x q'.
    const btScalar* u = mb.getVelocityVector();
    delta_.assign(static_cast<size_t>(6 + mb.getNumDofs()), 0.0);
    AddInCoordinates(m, h, u, delta_);
    m.du_ext = delta_;
    for (size_t q = 0; q < delta_.size(); ++q) delta_[q] += u[q];
    Twists(m, delta_.data());  // after the forces, before the impulses
  }
  prebuilt_ = used_multis_;
  return true;
}

bool RowSolver::Solve(btMultiBodyConstraint** c, int n, const btContactSolverInfo& info) {
  // The multibodies that ExternalStep has just built (their twists after the forces) stay.
  const int prebuilt = prebuilt_;
  prebuilt_ = 0;
  used_multis_ = prebuilt;
  if (prebuilt == 0) {
    bodies_.clear();
    joints_.clear();
  }
  for (int i = 0; i < used_multis_; ++i) multis_[static_cast<size_t>(i)].rows.clear();
  rows_.clear();
  touches_.clear();
  // The rows that act this step, and the multibodies they touch.
  for (int i = 0; i < n; ++i) {
    PathRow* row = static_cast<PathRow*>(c[i]);
    const double last = row->getAppliedImpulse(0);
    if (!row->active || row->points.empty()) continue;
    Row r;
    r.owner = row;
    r.taut_before = last > 0;
    r.unilateral = row->kind() == PathRow::Kind::kRope;
    btMultiBody* on[2] = {row->getMultiBodyA(), row->getMultiBodyB()};
    for (int s = 0; s < 2; ++s) {
      if (!on[s]) continue;
      bool touched = false;
      for (const PathRow::Point& p : row->points)
        touched = touched || (!p.kinematic && p.which == s);
      if (touched) r.multi[s] = MultiIndex(on[s]);
    }
    rows_.push_back(r);
  }
  for (int i = prebuilt; i < used_multis_; ++i) {
    if (!BuildMulti(multis_[static_cast<size_t>(i)])) return false;
  }
  Touches();
  Delassus();
  RowTerms(info.m_timeStep);
  if (!SolveLcp()) return false;
  Apply();
  // Each row's impulse: this step's, and none for a row that did not act (Bullet's solver keeps
  // it until it writes the step's back, and starts from it).
  for (int i = 0; i < n; ++i) c[i]->internalSetAppliedImpulse(0, 0);
  for (const Row& row : rows_) {
    row.owner->internalSetAppliedImpulse(0, lambda_[static_cast<size_t>(&row - rows_.data())]);
  }
  return true;
}

// Each row on each body it touches: g = sum over its points there of (arm x dir, dir), the
// body's share of J; z = D^-1 g; and the row's rate before the impulse.
void RowSolver::Touches() {
  for (size_t r = 0; r < rows_.size(); ++r) {
    Row& row = rows_[r];
    row.touch0 = static_cast<int>(touches_.size());
    row.rel_vel = row.owner->kinematic_rate;
    for (const PathRow::Point& p : row.owner->points) {
      if (p.kinematic || row.multi[p.which] < 0) continue;
      const Multi& m = multis_[static_cast<size_t>(row.multi[p.which])];
      const int body = m.body0 + p.link + 1;
      size_t t = static_cast<size_t>(row.touch0);
      while (t < touches_.size() && touches_[t].body != body) ++t;
      if (t == touches_.size()) {
        Touch fresh;
        fresh.row = static_cast<int>(r);
        fresh.multi = row.multi[p.which];
        fresh.body = body;
        fresh.g.setZero();
        touches_.push_back(fresh);
      }
      const Body& b = bodies_[static_cast<size_t>(body)];
      const Eigen::Vector3d dir = ToEigen(p.dir_W);
      touches_[t].g.head<3>() += (ToEigen(p.p_W) - b.x).cross(dir);
      touches_[t].g.tail<3>() += dir;
    }
    row.touches = static_cast<int>(touches_.size()) - row.touch0;
    for (int t = row.touch0; t < row.touch0 + row.touches; ++t) {
      Touch& touch = touches_[static_cast<size_t>(t)];
      const Body& b = bodies_[static_cast<size_t>(touch.body)];
      touch.z.head<3>() = b.Iinv * touch.g.head<3>();
      touch.z.tail<3>() = b.inv_m * touch.g.tail<3>();
      row.rel_vel += touch.g.head<3>().dot(b.w) + touch.g.tail<3>().dot(b.v);
    }
  }
}

// Per multibody with joints: y = L^-1 C z over the row's touches there (G M^-1 G^T is
// G D^-1 G^T - Y^T Y in the tree's reduced coordinates); then A.
void RowSolver::Delassus() {
  for (size_t r = 0; r < rows_.size(); ++r) {
    Row& row = rows_[r];
    for (int s = 0; s < 2; ++s) {
      if (row.multi[s] < 0 || (s == 1 && row.multi[1] == row.multi[0])) continue;
      Multi& m = multis_[static_cast<size_t>(row.multi[s])];
      m.rows.push_back(static_cast<int>(r));
    }
  }
  for (int i = 0; i < used_multis_; ++i) {
    Multi& m = multis_[static_cast<size_t>(i)];
    m.Y.assign(m.rows.size() * static_cast<size_t>(m.m), 0.0);
    if (m.m == 0) continue;
    for (size_t a = 0; a < m.rows.size(); ++a) {
      const Row& row = rows_[static_cast<size_t>(m.rows[a])];
      double* y = m.Y.data() + a * static_cast<size_t>(m.m);
      for (int t = row.touch0; t < row.touch0 + row.touches; ++t) {
        const Touch& touch = touches_[static_cast<size_t>(t)];
        if (touch.multi != i) continue;
        for (int k = 0; k < m.nj; ++k) {
          const Joint& j = joints_[static_cast<size_t>(m.joint0 + k)];
          for (const Side& side : j.side) {
            if (side.body != touch.body) continue;
            const Eigen::Vector3d lin = side.A * touch.z.head<3>() + side.s * touch.z.tail<3>();
            for (int q = 0; q < 3; ++q) y[j.offset + q] += lin(q);
            if (j.rows == 6) {
              for (int q = 0; q < 3; ++q) y[j.offset + 3 + q] += side.t * touch.z(q);
            }
          }
        }
      }
      ForwardSub(m.L.data(), m.m, y);
    }
  }
  // A = G M^-1 G^T, plus each row's own term: a rope's implicit spring (rope_constraint.h), a
  // length row's wanted rate.
  const int nr = static_cast<int>(rows_.size());
  A_.assign(static_cast<size_t>(nr * nr), 0.0);
  // G D^-1 G^T: the pairs of touches on one body (the touches ordered by body, counting sort).
  by_body_.assign(bodies_.size() + 1, 0);
  for (const Touch& t : touches_) ++by_body_[static_cast<size_t>(t.body) + 1];
  for (size_t b = 1; b < by_body_.size(); ++b) by_body_[b] += by_body_[b - 1];
  touch_order_.resize(touches_.size());
  fill_.assign(by_body_.begin(), by_body_.end() - 1);
  for (size_t t = 0; t < touches_.size(); ++t) {
    touch_order_[static_cast<size_t>(fill_[static_cast<size_t>(touches_[t].body)]++)] =
        static_cast<int>(t);
  }
  for (size_t b = 0; b + 1 < by_body_.size(); ++b) {
    for (int i = by_body_[b]; i < by_body_[b + 1]; ++i) {
      const Touch& t = touches_[static_cast<size_t>(touch_order_[static_cast<size_t>(i)])];
      for (int j = by_body_[b]; j <= i; ++j) {
        const Touch& q = touches_[static_cast<size_t>(touch_order_[static_cast<size_t>(j)])];
        const double x = t.g.dot(q.z);
        A_[static_cast<size_t>(t.row * nr + q.row)] += x;
        if (j != i) A_[static_cast<size_t>(q.row * nr + t.row)] += x;
      }
    }
  }
  for (int i = 0; i < used_multis_; ++i) {
    const Multi& m = multis_[static_cast<size_t>(i)];
    if (m.m == 0) continue;
    const size_t stride = static_cast<size_t>(m.m);
    for (size_t a = 0; a < m.rows.size(); ++a) {
      for (size_t b = 0; b <= a; ++b) {
        const double x = Dot(m.Y.data() + a * stride, m.Y.data() + b * stride, m.m);
        A_[static_cast<size_t>(m.rows[a] * nr + m.rows[b])] -= x;
        if (b != a) A_[static_cast<size_t>(m.rows[b] * nr + m.rows[a])] -= x;
      }
    }
  }
}

// The rows' own terms.
void RowSolver::RowTerms(double h) {
  const int nr = static_cast<int>(rows_.size());
  for (int i = 0; i < nr; ++i) {
    Row& row = rows_[static_cast<size_t>(i)];
    double& Aii = A_[static_cast<size_t>(i * nr + i)];
    const double d = Aii;
    if (!(d > DBL_EPSILON)) {  // nothing movable along it: Bullet drops such a row
      for (int j = 0; j < nr; ++j) {
        A_[static_cast<size_t>(i * nr + j)] = 0;
        A_[static_cast<size_t>(j * nr + i)] = 0;
      }
      row.b = 0.0;
      row.unilateral = true;
      row.taut_before = false;
      Aii = 1.0;
      continue;
    }
    if (row.unilateral) {
      const double k = row.owner->stiffness;
      const double damping = 2.0 * row.owner->damping_ratio * std::sqrt(k / d);
      const double gamma = h * (h * k + damping);
      row.b = h * k * row.owner->extension / gamma - row.rel_vel;
      Aii += 1.0 / gamma;
    } else {
      row.b = row.owner->desired_rate - row.rel_vel;
    }
  }
}

void RowSolver::Apply() {
  // The twists' change: D^-1 (G^T lambda - C^T mu), mu = S^-1 C D^-1 G^T lambda; then Bullet's
  // coordinates (the base's twist, each ball's relative rate in the child's axes).
  for (Body& b : bodies_) {
    b.dw.setZero();
    b.dv.setZero();
  }
  for (const Touch& t : touches_) {
    const double lam = lambda_[static_cast<size_t>(t.row)];
    Body& b = bodies_[static_cast<size_t>(t.body)];
    b.dw += lam * t.z.head<3>();
    b.dv += lam * t.z.tail<3>();
  }
  for (int i = 0; i < used_multis_; ++i) {
    Multi& m = multis_[static_cast<size_t>(i)];
    if (m.m > 0) {
      mu_.assign(static_cast<size_t>(m.m), 0.0);
      for (size_t a = 0; a < m.rows.size(); ++a) {
        const double lam = lambda_[static_cast<size_t>(m.rows[a])];
        const double* y = m.Y.data() + a * static_cast<size_t>(m.m);
        for (int q = 0; q < m.m; ++q) mu_[static_cast<size_t>(q)] += y[q] * lam;
      }
      BackSub(m.L.data(), m.m, mu_.data());
      SubtractJointForces(m);
    }
    // The impulses' change, plus the forces' (ExternalStep's), in one: Bullet's velocity
    // vector is changed only here.
    delta_.assign(static_cast<size_t>(6 + m.mb->getNumDofs()), 0.0);
    if (!m.du_ext.empty()) delta_ = m.du_ext;
    AddInCoordinates(m, 1.0, nullptr, delta_);  // an impulse: no frame term
    m.mb->applyDeltaVeeMultiDof(delta_.data(), 1);
    m.du_ext.clear();
  }
}

// (A + K) lambda = b, lambda >= 0 on the ropes complementary to the residual, from the last
// step's taut set.
bool RowSolver::SolveLcp() {
  const size_t nr = rows_.size();
  free_.assign(nr, 0);
  unilateral_.assign(nr, 0);
  b_.resize(nr);
  lambda_.resize(nr);
  for (size_t i = 0; i < nr; ++i) {
    const Row& row = rows_[i];
    unilateral_[i] = row.unilateral ? 1 : 0;
    free_[i] = !row.unilateral || row.taut_before ? 1 : 0;
    b_[i] = row.b;
  }
  return lcp_.Solve(A_.data(), b_.data(), unilateral_.data(), static_cast<int>(nr), free_,
                    lambda_.data());
}

}  // namespace liftplan
