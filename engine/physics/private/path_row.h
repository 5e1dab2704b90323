// One constraint row on up to two multibodies whose Jacobian is a sum of point Jacobians:
// J v = sum_i dir_i . v(p_i). kRope: the implicit, tension-only spring of rope_constraint.h with
// J v = -dL/dt. kLength: a bilateral row driving J v = dL/dt to a desired rate (cylinders, pins).
// PRIVATE to the physics layer (it pulls in Bullet).
#pragma once

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <vector>

namespace liftplan {

// Bullet's constraint type of a PathRow (RowSolver recognises the rows it can solve by it).
constexpr int kPathRowType = MAX_MULTIBODY_CONSTRAINT_TYPE + 1;

class PathRow : public btMultiBodyConstraint {
 public:
  enum class Kind { kRope, kLength };
  struct Point {
    int which = 0;  // 0: body A, 1: body B
    int link = -1;
    int body = -1;           // the scene body
    bool kinematic = false;  // on a driven crane part: in kinematic_rate, not in the Jacobian
    btVector3 p_W{0, 0, 0};
    btVector3 dir_W{0, 0, 0};
  };

  PathRow(btMultiBody* a, btMultiBody* b, const btCollisionObject* island_a,
          const btCollisionObject* island_b, Kind kind)
      : btMultiBodyConstraint(a, b, -1, -1, 1, kind == Kind::kRope, kPathRowType),
        kind_(kind),
        island_a_(island_a),
        island_b_(island_b) {
    m_maxAppliedImpulse = BT_LARGE_FLOAT;
    allocateJacobiansMultiDof();
  }

  // Set before every step.
  std::vector<Point> points;
  bool active = true;
  double stiffness = 0;       // kRope: N/m
  double extension = 0;       // kRope: m, at the start of the step
  double damping_ratio = 0;   // kRope
  double desired_rate = 0;    // kLength: m/s
  double kinematic_rate = 0;  // J v of the points on driven crane parts, whose motion is given

  double Force(double h) { return getAppliedImpulse(0) / h; }
  Kind kind() const { return kind_; }

  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return island_a_ ? island_a_->getIslandTag() : -1; }
  int getIslandIdB() const override { return island_b_ ? island_b_->getIslandTag() : -1; }
  void debugDraw(btIDebugDraw*) override {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  Kind kind_;
  const btCollisionObject* island_a_;
  const btCollisionObject* island_b_;
  std::vector<btScalar> jac_a_, jac_b_, scratch_;
  std::vector<char> done_;
};

}  // namespace liftplan
