#include "engine/physics/clearance.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <stdexcept>

static_assert(sizeof(btScalar) == sizeof(double), "liftplan needs Bullet's double precision build");

namespace liftplan {
namespace {

btVector3 Bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform BtTransform(const Pose& X, const Eigen::Vector3d& offset) {
  btMatrix3x3 R(X.R(0, 0), X.R(0, 1), X.R(0, 2), X.R(1, 0), X.R(1, 1), X.R(1, 2), X.R(2, 0),
                X.R(2, 1), X.R(2, 2));
  return btTransform(R, Bt(X.Apply(offset)));
}

std::unique_ptr<btConvexShape> MakeShape(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::kBox:
      return std::make_unique<btBoxShape>(Bt(0.5 * s.size));
    case Shape::Kind::kSphere:
      return std::make_unique<btSphereShape>(s.radius);
    case Shape::Kind::kCylinder: {
      const double h = 0.5 * s.length;
      if (s.axis == 0) return std::make_unique<btCylinderShapeX>(btVector3(h, s.radius, s.radius));
      if (s.axis == 1) return std::make_unique<btCylinderShape>(btVector3(s.radius, h, s.radius));
      return std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, h));
    }
    case Shape::Kind::kNone:
      break;
  }
  return nullptr;
}

}  // namespace

struct ClearanceQuery::Impl {
  std::vector<std::unique_ptr<btConvexShape>> shapes;  // per body
  std::vector<Eigen::Vector3d> centers;
  std::unique_ptr<btConvexShape> hull;
  Eigen::Vector3d hull_center = Eigen::Vector3d::Zero();

  const btConvexShape* ShapeOf(int body) const {
    return body == kVessel ? hull.get() : shapes[body].get();
  }
};

ClearanceQuery::ClearanceQuery(const SceneModel& model) : impl_(std::make_unique<Impl>()) {
  for (const Body& b : model.bodies) {
    impl_->shapes.push_back(MakeShape(b.shape));
    impl_->centers.push_back(b.shape.center);
  }
  if (model.vessel.hull_size.minCoeff() > 0.0) {
    impl_->hull = std::make_unique<btBoxShape>(Bt(0.5 * model.vessel.hull_size));
    impl_->hull_center = model.vessel.hull_center;
  }
}

ClearanceQuery::~ClearanceQuery() = default;

bool ClearanceQuery::HasShape(int body) const { return impl_->ShapeOf(body) != nullptr; }

double ClearanceQuery::Distance(int a, int b, const std::vector<Pose>& poses) const {
  const btConvexShape* sa = impl_->ShapeOf(a);
  const btConvexShape* sb = impl_->ShapeOf(b);
  if (sa == nullptr || sb == nullptr) throw std::invalid_argument("clearance: a body has no shape");
  const auto transform = [&](int body) {
    if (body == kVessel) return BtTransform(Pose{}, impl_->hull_center);
    return BtTransform(poses[body], impl_->centers[body]);
  };
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector detector(sa, sb, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = transform(a);
  input.m_transformB = transform(b);
  btPointCollector result;
  detector.getClosestPoints(input, result, nullptr);
  if (!result.m_hasResult) throw std::runtime_error("clearance: Bullet found no closest points");
  return result.m_distance;
}

}  // namespace liftplan
