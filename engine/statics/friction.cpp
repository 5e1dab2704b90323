// Coulomb friction at a support vertex by return mapping (problem.h ReturnMap).
#include <algorithm>

#include "engine/statics/problem.h"

namespace liftplan::statics_detail {

Friction ReturnMap(const Eigen::Vector2d& slide, double kt, double mu, double normal,
                   const Contact* mode) {
  Friction f;
  const Eigen::Vector2d trial = -kt * slide;
  const double cap = mu * std::max(normal, 0.0);
  const double t = trial.norm();
  f.slip = mode != nullptr ? *mode == Contact::kSlip : t > cap;
  if (!f.slip || !(t > 0.0)) {
    f.slip = f.slip && t > 0.0;
    f.force = trial;
    f.energy = 0.5 * kt * slide.squaredNorm();
    return f;
  }
  f.force = cap * trial / t;
  // The elastic part up to the cone and the work of friction beyond it, at this normal force.
  const double s0 = cap / kt;
  f.energy = 0.5 * kt * s0 * s0 + cap * (slide.norm() - s0);
  return f;
}

}  // namespace liftplan::statics_detail
