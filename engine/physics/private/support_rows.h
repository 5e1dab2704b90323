// A load's support vertices on a horizontal plane, as Bullet Featherstone constraint rows.
// PRIVATE to the engine target: only engine/physics/*.cpp include this header (it pulls in
// Bullet). SceneWorld builds one SupportRows per load with `supports` (scene_world.h,
// "Supports").
//
// Contact model, per support vertex, in the vessel frame (the plane z = height, normal +z):
// - Normal: the implicit, compression-only spring of rope_constraint.h (MakeImplicitSpringRow)
//   along +z: stiffness k (the scene's `stiffness` per vertex), damping kNormalDamping of
//   critical for the row's effective mass (1 / (J M^-1 J^T), the load's share at that vertex,
//   rotation included); extension = the depth of the vertex below the plane, lower limit 0. It
//   pushes only, and a vertex that stays above its plane carries exactly 0 (the row clamps).
//   Built only within kReach of the plane (the row looks one step ahead: a vertex above the
//   plane that would pass it within the step is caught at the plane).
// - Sideways: stick springs with a friction limit (elasto-plastic Coulomb friction). A vertex
//   that carried a normal force in the last step is anchored where it stood at the end of the
//   step it landed in; two implicit spring rows (x, y) of stiffness k pull it back to its
//   anchor, each limited to +- mu N, N the vertex's normal force of the last step (lagged one
//   step: the rows of one btMultiBodyConstraint cannot bound each other inside Bullet's PGS).
//   A row that reaches its limit slides: before the next step its anchor moves to where the
//   spring holds exactly the friction force, so a pull above mu N slides the load on and a
//   pull below it holds the load at an elastic offset F / k (no creep). A vertex that carried
//   nothing in the last step has no anchor and no sideways row. The limit is per axis (a box,
//   up to sqrt(2) mu N on a diagonal).
// Why stick springs and not velocity-level friction rows: a velocity row holds the velocity,
// not the place, and PGS leaves a residual every step that adds up to a drift under a steady
// tugger pull; the spring holds the place. The same stiffness as the normal makes a standing
// vertex what statics makes it (statics.cpp: a standing vertex sticks with k sideways).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <LinearMath/btVector3.h>

#include <vector>

namespace liftplan {

class SupportRows : public btMultiBodyConstraint {
 public:
  static constexpr double kNormalDamping = 0.05;  // fraction of critical, normal and sideways
  static constexpr double kReach = 1.0;           // m above the plane within which rows exist

  // The vertices of one body on one link (-1: base) of `body`; `island` a collider of that
  // multibody (for Bullet's island tag). stiffness: N/m per vertex; friction: mu.
  SupportRows(btMultiBody* body, int link, const btCollisionObject* island, int vertex_count,
              double stiffness, double friction);

  // The plane: z = height (vessel frame), or none (present false: no rows, no anchors).
  void SetPlane(bool present, double height);
  bool plane_present() const { return present_; }
  double plane_height() const { return height_; }

  // At construction: the vertices now (world = vessel frame). Those on or below the plane
  // stand: they are anchored where they are, with the spring force k depth as the normal force
  // that bounds their friction in the first step.
  void Start(const std::vector<btVector3>& p_W);
  // Before every step: the vertices now. Anchors are set, moved (slip) or dropped from what the
  // last step's rows carried.
  void Prepare(const std::vector<btVector3>& p_W);
  // After every step: the rows' forces (impulse / h).
  void Finish(double time_step);

  // Over the last step, per vertex: the force of the plane on the vertex (N, vessel axes: x, y
  // friction, z the normal push >= 0); zero before the first step.
  const std::vector<btVector3>& forces() const { return force_; }
  double Reaction() const;  // N, the sum of the normal pushes

  // btMultiBodyConstraint interface.
  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return -1; }
  void debugDraw(btIDebugDraw*) override {}
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  // Row numbers (Bullet's dof index, which keeps each row's impulse for the warm start): 3 k
  // normal, 3 k + 1 x, 3 k + 2 y.
  struct Vertex {
    btVector3 p_W{0, 0, 0};
    bool anchored = false;
    btVector3 anchor_W{0, 0, 0};       // x, y used
    double bound_normal = 0;           // N, the normal force that limits friction this step
    double limit[2] = {0, 0};          // N s, this step's friction impulse limits (0: no row)
    bool slipped[2] = {false, false};  // the row reached its limit in the last step
  };
  const btCollisionObject* island_;
  double stiffness_;
  double friction_;  // mu
  bool present_ = false;
  double height_ = 0;
  std::vector<Vertex> vertices_;
  std::vector<btVector3> force_;
};

}  // namespace liftplan
