#include "engine/waves/box_barge.h"

#include <cmath>
#include <complex>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

constexpr double kG = kStandardGravity;

double Sinc(double u) { return std::abs(u) < 1e-6 ? 1.0 - u * u / 6.0 : std::sin(u) / u; }

// integral over [-l/2, l/2] of x e^(-i a x) dx = -2 i (sin(a l / 2) / a^2 - (l / 2) cos(a l / 2) /
// a); for small a l its series -i a l^3 / 12 (1 - (a l)^2 / 40).
std::complex<double> FirstMoment(double a, double l) {
  const double u = 0.5 * a * l;
  if (std::abs(u) < 1e-3) return {0.0, -a * l * l * l / 12.0 * (1.0 - u * u / 10.0)};
  return {0.0, -2.0 * (std::sin(u) / (a * a) - 0.5 * l * std::cos(u) / a)};
}

struct Hydro {
  double mass, c33, m33, c44, i44, c55, i55;
};

Hydro Hydrostatics(const BoxBarge& b) {
  Hydro h;
  h.mass = b.water_density * b.length * b.beam * b.draft;
  h.c33 = b.water_density * kG * b.length * b.beam;
  const double a33 = b.water_density * kPi * b.beam * b.beam / 8.0 * b.length;
  h.m33 = h.mass + a33;
  const double gm_t = 0.5 * b.draft + b.beam * b.beam / (12.0 * b.draft) - b.kg;
  const double gm_l = 0.5 * b.draft + b.length * b.length / (12.0 * b.draft) - b.kg;
  h.c44 = h.mass * kG * gm_t;
  h.c55 = h.mass * kG * gm_l;
  const double rx = b.roll_gyradius > 0 ? b.roll_gyradius : 0.35 * b.beam;
  const double ry = b.pitch_gyradius > 0 ? b.pitch_gyradius : 0.25 * b.length;
  h.i44 = 1.2 * h.mass * rx * rx;
  h.i55 = h.mass * ry * ry + a33 * b.length * b.length / 12.0;
  return h;
}

std::complex<double> Oscillator(double w, double wn, double zeta) {
  const double r = w / wn;
  return 1.0 / std::complex<double>(1.0 - r * r, 2.0 * zeta * r);
}

}  // namespace

Eigen::Vector3d BoxBargeNaturalPeriods(const BoxBarge& barge) {
  const Hydro h = Hydrostatics(barge);
  return {2 * kPi * std::sqrt(h.m33 / h.c33), 2 * kPi * std::sqrt(h.i44 / h.c44),
          2 * kPi * std::sqrt(h.i55 / h.c55)};
}

RaoTable BoxBargeRaos(const BoxBarge& b, const std::vector<double>& periods,
                      const std::vector<double>& headings) {
  const Hydro h = Hydrostatics(b);
  const Eigen::Vector3d tn = BoxBargeNaturalPeriods(b);
  RaoTable t;
  t.file = "box barge";
  t.periods = periods;
  t.headings = headings;
  t.reference = b.reference;
  const size_t np = periods.size();
  for (auto& v : t.values) v.assign(np * headings.size(), 0.0);
  const double rg = b.water_density * kG;
  for (size_t ih = 0; ih < headings.size(); ++ih) {
    for (size_t ip = 0; ip < np; ++ip) {
      const double w = 2 * kPi / periods[ip];
      const double k = w * w / kG;
      const double kx = k * std::cos(headings[ih]), ky = k * std::sin(headings[ih]);
      const double sx = Sinc(0.5 * kx * b.length), sy = Sinc(0.5 * ky * b.beam);
      const double smith = std::exp(-k * b.draft);
      // Per unit wave amplitude; eta = Re(e^(i w t) e^(-i (kx x + ky y))).
      const std::complex<double> f3 = rg * smith * b.length * b.beam * sx * sy;
      const std::complex<double> f4 = rg * smith * b.length * sx * FirstMoment(ky, b.beam);
      const std::complex<double> f5 = -rg * smith * b.beam * sy * FirstMoment(kx, b.length);
      const size_t i = ih * np + ip;
      t.values[2][i] = f3 / h.c33 * Oscillator(w, 2 * kPi / tn[0], b.heave_damping);
      t.values[3][i] = f4 / h.c44 * Oscillator(w, 2 * kPi / tn[1], b.roll_damping);
      t.values[4][i] = f5 / h.c55 * Oscillator(w, 2 * kPi / tn[2], b.pitch_damping);
      // Water particles at mid-draft move by -i e^(-k T / 2) along the direction of travel.
      const std::complex<double> particle(0.0, -std::exp(-0.5 * k * b.draft) * sx * sy);
      t.values[0][i] = particle * std::cos(headings[ih]);
      t.values[1][i] = particle * std::sin(headings[ih]);
    }
  }
  return t;
}

}  // namespace liftplan
