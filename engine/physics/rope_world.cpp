#include "engine/physics/rope_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/physics/private/rope_constraint.h"

namespace liftplan {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d ToEigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RopeWorld: " + what);
}

bool IsFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

bool IsRotation(const Eigen::Matrix3d& R) {
  return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
         std::abs(R.determinant() - 1.0) < 1e-9;
}

}  // namespace

struct RopeWorld::Impl {
  // A free body. Bullet wants principal inertia, so its base frame P is the principal frame:
  // inertia_B = R_BP diag(inertia_P) R_BP^T, and P shares B's origin (the COG).
  struct Body {
    std::unique_ptr<btMultiBody> multibody;
    std::unique_ptr<btMultiBodyLinkCollider> collider;
    double mass = 0;
    Eigen::Vector3d inertia_P = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  };
  // A fixed-base multibody whose base the world moves to path(t) before each step; the rope
  // rows get its velocity over the step explicitly, since a fixed base has none of its own.
  struct Anchor {
    std::unique_ptr<btMultiBody> multibody;
    std::unique_ptr<btMultiBodyLinkCollider> collider;
    AnchorPath path;  // a fixed anchor gets a constant one
    Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();    // over the current step
    Eigen::Vector3d p_next = Eigen::Vector3d::Zero();  // path(t_n+1)
  };
  struct Rope {
    std::unique_ptr<RopeConstraint> constraint;
    RopeSpec spec;
    double stiffness = 0;  // N/m, all parts
    double total_tension = 0;
  };

  explicit Impl(double h) : time_step(h) { world.setGravity(btVector3(0, 0, -9.80665)); }
  ~Impl() {
    for (auto& rope : ropes) world.removeMultiBodyConstraint(rope->constraint.get());
    for (auto& body : bodies) {
      world.removeCollisionObject(body->collider.get());
      world.removeMultiBody(body->multibody.get());
    }
    for (auto& anchor : anchors) {
      world.removeCollisionObject(anchor->collider.get());
      world.removeMultiBody(anchor->multibody.get());
    }
  }

  // Bullet objects, in construction order (destroyed in reverse, after ~Impl's removals).
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btSphereShape collider_shape{0.1};  // never collides (mask 0); only carries the island tag

  double time_step;
  int64_t step_count = 0;
  Eigen::Vector3d gravity_W{0, 0, -9.80665};
  std::vector<std::unique_ptr<Body>> bodies;
  std::vector<std::unique_ptr<Anchor>> anchors;
  std::vector<std::unique_ptr<Rope>> ropes;

  double Time() const { return static_cast<double>(step_count) * time_step; }

  // A single-body multibody with the collider every constraint needs (see rope_constraint.cpp).
  std::pair<std::unique_ptr<btMultiBody>, std::unique_ptr<btMultiBodyLinkCollider>> MakeMultiBody(
      double mass, const btVector3& inertia, bool fixed) {
    auto multibody = std::make_unique<btMultiBody>(0, mass, inertia, fixed, /*canSleep=*/false);
    multibody->setLinearDamping(0);  // Bullet's default is 0.04: damping is modelled on purpose
    multibody->setAngularDamping(0);
    multibody->finalizeMultiDof();
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), -1);
    collider->setCollisionShape(&collider_shape);
    collider->setActivationState(DISABLE_DEACTIVATION);
    return {std::move(multibody), std::move(collider)};
  }

  void AddToWorld(btMultiBody* multibody, btMultiBodyLinkCollider* collider, int flags) {
    world.addMultiBody(multibody);
    collider->setWorldTransform(multibody->getBaseWorldTransform());
    world.addCollisionObject(collider, btBroadphaseProxy::DefaultFilter, /*mask=*/0);
    multibody->setBaseCollider(collider);
    multibody->setBaseDynamicType(flags);
  }

  const Body& GetBody(BodyId id) const {
    Require(id.index >= 0 && id.index < static_cast<int>(bodies.size()), "unknown body");
    return *bodies[static_cast<size_t>(id.index)];
  }
  const Anchor& GetAnchor(AnchorId id) const {
    Require(id.index >= 0 && id.index < static_cast<int>(anchors.size()), "unknown anchor");
    return *anchors[static_cast<size_t>(id.index)];
  }
  const Rope& GetRope(RopeId id) const {
    Require(id.index >= 0 && id.index < static_cast<int>(ropes.size()), "unknown rope");
    return *ropes[static_cast<size_t>(id.index)];
  }

  Eigen::Matrix3d R_WP(const Body& body) const {
    return ToEigen(body.multibody->getWorldToBaseRot().inverse());
  }

  void CheckAttachment(const Attachment& end) const {
    Require((end.body >= 0) != (end.anchor >= 0), "a rope end is on exactly one body or anchor");
    if (end.body >= 0) GetBody(BodyId{end.body});
    if (end.anchor >= 0) GetAnchor(AnchorId{end.anchor});
    Require(IsFinite(end.point), "rope end point must be finite");
  }

  RopeConstraintEnd ToConstraintEnd(const Attachment& end) const {
    if (end.body >= 0) {
      const Body& body = GetBody(BodyId{end.body});
      return {body.multibody.get(), -1, ToBt(body.R_BP.transpose() * end.point)};
    }
    return {GetAnchor(AnchorId{end.anchor}).multibody.get(), -1, ToBt(end.point)};
  }

  Eigen::Vector3d AttachmentPosition(const Attachment& end) const {
    if (end.body >= 0) {
      const Body& body = GetBody(BodyId{end.body});
      return ToEigen(body.multibody->localPosToWorld(-1, ToBt(body.R_BP.transpose() * end.point)));
    }
    return GetAnchor(AnchorId{end.anchor}).p_WA + end.point;
  }

  Eigen::Vector3d AttachmentExtraVelocity(const Attachment& end) const {
    return end.anchor >= 0 ? GetAnchor(AnchorId{end.anchor}).v_WA : Eigen::Vector3d::Zero();
  }

  double RopeLength(const Rope& rope) const {
    return (AttachmentPosition(rope.spec.end_b) - AttachmentPosition(rope.spec.end_a)).norm();
  }
};

RopeWorld::RopeWorld(double time_step_sec) {
  Require(std::isfinite(time_step_sec) && time_step_sec > 0, "time step must be > 0 s");
  impl_ = std::make_unique<Impl>(time_step_sec);
}

RopeWorld::~RopeWorld() = default;

RopeWorld::BodyId RopeWorld::AddBody(const BodySpec& spec) {
  Require(std::isfinite(spec.mass) && spec.mass > 0, "body mass must be > 0 kg");
  Require(spec.inertia_B.allFinite() &&
              (spec.inertia_B - spec.inertia_B.transpose()).norm() <= 1e-12 * spec.inertia_B.norm(),
          "body inertia must be symmetric");
  Require(IsRotation(spec.R_WB), "body R_WB must be a rotation matrix");
  Require(IsFinite(spec.p_WB) && IsFinite(spec.v_WB) && IsFinite(spec.w_WB),
          "body pose and velocity must be finite");

  auto body = std::make_unique<Impl::Body>();
  body->mass = spec.mass;
  const Eigen::Matrix3d& I = spec.inertia_B;
  if (I.isDiagonal(0.0)) {  // the common case stays exact: P = B
    body->inertia_P = I.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
    body->inertia_P = eigen.eigenvalues();
    body->R_BP = eigen.eigenvectors();
    if (body->R_BP.determinant() < 0) body->R_BP.col(2) *= -1.0;  // proper rotation
  }
  Require(body->inertia_P.minCoeff() > 0, "body inertia must be positive definite");

  auto [multibody, collider] = impl_->MakeMultiBody(spec.mass, ToBt(body->inertia_P), false);
  const Eigen::Quaterniond q_WP(spec.R_WB * body->R_BP);
  multibody->setBasePos(ToBt(spec.p_WB));
  multibody->setWorldToBaseRot(btQuaternion(q_WP.x(), q_WP.y(), q_WP.z(), q_WP.w()).inverse());
  multibody->setBaseVel(ToBt(spec.v_WB));
  multibody->setBaseOmega(ToBt(spec.w_WB));  // Bullet keeps the base omega in world axes
  impl_->AddToWorld(multibody.get(), collider.get(), btCollisionObject::CF_DYNAMIC_OBJECT);
  body->multibody = std::move(multibody);
  body->collider = std::move(collider);
  impl_->bodies.push_back(std::move(body));
  return BodyId{static_cast<int>(impl_->bodies.size()) - 1};
}

RopeWorld::AnchorId RopeWorld::AddAnchor(const Eigen::Vector3d& p_WA) {
  return AddMovingAnchor([p_WA](double) { return p_WA; });
}

RopeWorld::AnchorId RopeWorld::AddMovingAnchor(AnchorPath path) {
  Require(static_cast<bool>(path), "anchor path must be callable");
  auto anchor = std::make_unique<Impl::Anchor>();
  anchor->p_WA = path(impl_->Time());
  Require(IsFinite(anchor->p_WA), "anchor position must be finite");
  anchor->path = std::move(path);
  // Mass and inertia of a fixed base are never used.
  auto [multibody, collider] = impl_->MakeMultiBody(1.0, btVector3(1, 1, 1), true);
  multibody->setBasePos(ToBt(anchor->p_WA));
  multibody->setWorldToBaseRot(btQuaternion::getIdentity());
  impl_->AddToWorld(multibody.get(), collider.get(), btCollisionObject::CF_STATIC_OBJECT);
  anchor->multibody = std::move(multibody);
  anchor->collider = std::move(collider);
  impl_->anchors.push_back(std::move(anchor));
  return AnchorId{static_cast<int>(impl_->anchors.size()) - 1};
}

RopeWorld::RopeId RopeWorld::AddRope(const RopeSpec& spec) {
  impl_->CheckAttachment(spec.end_a);
  impl_->CheckAttachment(spec.end_b);
  Require(spec.end_a.body >= 0 || spec.end_b.body >= 0, "a rope needs a body on one end");
  Require(spec.end_a.body < 0 || spec.end_a.body != spec.end_b.body,
          "a rope cannot join a body to itself");
  Require(std::isfinite(spec.ea) && spec.ea > 0, "rope EA must be > 0 N");
  Require(std::isfinite(spec.unstretched_length) && spec.unstretched_length > 0,
          "rope unstretched length must be > 0 m");
  Require(spec.parts >= 1, "rope parts must be >= 1");
  Require(std::isfinite(spec.damping_ratio) && spec.damping_ratio >= 0,
          "rope damping ratio must be >= 0");

  auto rope = std::make_unique<Impl::Rope>();
  rope->spec = spec;
  rope->stiffness = spec.parts * spec.ea / spec.unstretched_length;
  rope->constraint = std::make_unique<RopeConstraint>(
      impl_->ToConstraintEnd(spec.end_a), impl_->ToConstraintEnd(spec.end_b), rope->stiffness,
      spec.unstretched_length, spec.damping_ratio);
  impl_->world.addMultiBodyConstraint(rope->constraint.get());
  impl_->ropes.push_back(std::move(rope));
  return RopeId{static_cast<int>(impl_->ropes.size()) - 1};
}

void RopeWorld::SetGravity(const Eigen::Vector3d& g_W) {
  Require(IsFinite(g_W), "gravity must be finite");
  impl_->gravity_W = g_W;
  impl_->world.setGravity(ToBt(g_W));
}

void RopeWorld::Step() {
  Impl& w = *impl_;
  const double h = w.time_step;
  const double t_next = static_cast<double>(w.step_count + 1) * h;
  // Anchors sit at p(t_n) during the step and move with the mean velocity of the step, so that
  // they land exactly on p(t_n+1) after it (no drift along the path).
  for (auto& anchor : w.anchors) {
    anchor->p_next = anchor->path(t_next);
    Require(IsFinite(anchor->p_next), "anchor path returned a non-finite position");
    anchor->v_WA = (anchor->p_next - anchor->p_WA) / h;
  }
  for (auto& rope : w.ropes) {
    rope->constraint->SetExtraVelocities(ToBt(w.AttachmentExtraVelocity(rope->spec.end_a)),
                                         ToBt(w.AttachmentExtraVelocity(rope->spec.end_b)));
  }

  w.world.stepSimulation(h, /*maxSubSteps=*/0, h);  // exactly one step of h
  ++w.step_count;

  for (auto& anchor : w.anchors) {
    anchor->p_WA = anchor->p_next;
    anchor->multibody->setBasePos(ToBt(anchor->p_WA));
  }
  for (auto& rope : w.ropes) rope->total_tension = rope->constraint->Tension(h);
}

double RopeWorld::time_sec() const { return impl_->Time(); }
double RopeWorld::time_step_sec() const { return impl_->time_step; }
int64_t RopeWorld::step_count() const { return impl_->step_count; }

Eigen::Vector3d RopeWorld::BodyPosition(BodyId body) const {
  return ToEigen(impl_->GetBody(body).multibody->getBasePos());
}

Eigen::Matrix3d RopeWorld::BodyOrientation(BodyId body) const {
  const Impl::Body& b = impl_->GetBody(body);
  return impl_->R_WP(b) * b.R_BP.transpose();
}

Eigen::Vector3d RopeWorld::BodyVelocity(BodyId body) const {
  return ToEigen(impl_->GetBody(body).multibody->getBaseVel());
}

Eigen::Vector3d RopeWorld::BodyAngularVelocity(BodyId body) const {
  return ToEigen(impl_->GetBody(body).multibody->getBaseOmega());
}

Eigen::Vector3d RopeWorld::AnchorPosition(AnchorId anchor) const {
  return impl_->GetAnchor(anchor).p_WA;
}

double RopeWorld::RopeLineTension(RopeId rope) const {
  const Impl::Rope& r = impl_->GetRope(rope);
  return r.total_tension / r.spec.parts;
}

double RopeWorld::RopeTotalTension(RopeId rope) const { return impl_->GetRope(rope).total_tension; }

bool RopeWorld::RopeSlack(RopeId rope) const { return impl_->GetRope(rope).total_tension == 0.0; }

double RopeWorld::RopeLength(RopeId rope) const { return impl_->RopeLength(impl_->GetRope(rope)); }

double RopeWorld::MechanicalEnergy() const {
  const Impl& w = *impl_;
  double energy = 0;
  for (const auto& body : w.bodies) {
    const btMultiBody& mb = *body->multibody;
    const Eigen::Vector3d v_W = ToEigen(mb.getBaseVel());
    const Eigen::Vector3d w_P = w.R_WP(*body).transpose() * ToEigen(mb.getBaseOmega());
    const Eigen::Vector3d p_W = ToEigen(mb.getBasePos());
    energy += 0.5 * body->mass * v_W.squaredNorm() +
              0.5 * w_P.dot(body->inertia_P.cwiseProduct(w_P)) - body->mass * w.gravity_W.dot(p_W);
  }
  for (const auto& rope : w.ropes) {
    const double e = w.RopeLength(*rope) - rope->spec.unstretched_length;
    if (e > 0) energy += 0.5 * rope->stiffness * e * e;
  }
  return energy;
}

}  // namespace liftplan
