#include "engine/waves/vessel_motion.h"

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "engine/base/numbers.h"
#include "engine/model/kinematics.h"

namespace liftplan {

MotionSeries VesselMotion(const RaoTable& table, const WaveRecord& record, double max_dt) {
  std::array<SampledSeries, 6> dof;
  for (int d = 0; d < 6; ++d) {
    std::vector<std::complex<double>> transfer;
    transfer.reserve(record.components.size());
    for (const WaveComponent& c : record.components) {
      transfer.push_back(table.At(d, 2.0 * kPi / c.omega, c.heading));
    }
    dof[static_cast<size_t>(d)] = SampleResponse(record, transfer, max_dt);
  }
  MotionSeries m;
  m.file = table.file;
  const size_t n = dof[0].values.size();
  m.time.resize(n);
  m.q.resize(n);
  const Eigen::Vector3d& r = table.reference;
  for (size_t k = 0; k < n; ++k) {
    m.time[k] = static_cast<double>(k) * dof[0].dt;
    const Eigen::Vector3d angles(dof[3].values[k], dof[4].values[k], dof[5].values[k]);
    const Eigen::Vector3d xi(dof[0].values[k], dof[1].values[k], dof[2].values[k]);
    const Eigen::Vector3d origin = r + xi - RotationZYX(angles) * r;
    m.q[k] = {origin.x(), origin.y(), origin.z(), angles.x(), angles.y(), angles.z()};
  }
  return m;
}

}  // namespace liftplan
