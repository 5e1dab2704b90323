#include "engine/waves/spectrum.h"

#include <algorithm>
#include <cmath>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {}  // namespace

double DnvDefaultGamma(double hs, double tp) {
  const double r = tp / std::sqrt(hs);
  if (r <= 3.6) return 5.0;
  if (r >= 5.0) return 1.0;
  return std::exp(5.75 - 1.15 * r);
}

double WaveSpectrum::PeakFrequency() const { return 2.0 * kPi / tp; }

double WaveSpectrum::Density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  const double wp = PeakFrequency();
  const double x = wp / omega;  // (w / wp)^-1
  const double x4 = x * x * x * x;
  const double pm =
      5.0 / 16.0 * hs * hs * wp * wp * wp * wp / std::pow(omega, 5) * std::exp(-1.25 * x4);
  if (gamma == 1.0) return pm;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double d = (omega - wp) / (sigma * wp);
  return (1.0 - 0.287 * std::log(gamma)) * pm * std::pow(gamma, std::exp(-0.5 * d * d));
}

double Cos2sSpreading(double s, double relative_heading) {
  const double norm =
      std::exp(std::lgamma(s + 1.0) - std::lgamma(s + 0.5)) / (2.0 * std::sqrt(kPi));
  return norm * std::pow(std::cos(0.5 * relative_heading), 2.0 * s);
}

Cos2sSampler::Cos2sSampler(double s) : s_(s) {
  const int n = 4096;  // panels, even
  const double h = 2.0 * kPi / n;
  heading_.resize(n / 2 + 1);
  cdf_.resize(n / 2 + 1);
  heading_[0] = -kPi;
  cdf_[0] = 0.0;
  // Simpson's rule over each pair of panels.
  for (int k = 1; k <= n / 2; ++k) {
    const double a = -kPi + (2 * k - 2) * h;
    heading_[k] = a + 2.0 * h;
    cdf_[k] = cdf_[k - 1] + h / 3.0 *
                                (Cos2sSpreading(s, a) + 4.0 * Cos2sSpreading(s, a + h) +
                                 Cos2sSpreading(s, a + 2.0 * h));
  }
  total_ = cdf_.back();
  for (double& c : cdf_) c /= total_;  // 1 to round-off; exactly 1 at pi
}

double Cos2sSampler::Quantile(double u) const {
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  if (it == cdf_.begin()) return heading_.front();
  if (it == cdf_.end()) return heading_.back();
  const size_t k = static_cast<size_t>(it - cdf_.begin());
  const double a = heading_[k - 1];
  double t = a + (u - cdf_[k - 1]) / (cdf_[k] - cdf_[k - 1]) * (heading_[k] - a);
  // Two Newton steps on the distribution within the table's interval (Simpson on 8 panels
  // from its start): the linear guess is off by the curvature of the distribution there.
  for (int i = 0; i < 2; ++i) {
    const double h = (t - a) / 8.0;
    double sum = Cos2sSpreading(s_, a) + Cos2sSpreading(s_, t);
    for (int j = 1; j < 8; ++j) sum += (j % 2 ? 4.0 : 2.0) * Cos2sSpreading(s_, a + j * h);
    const double density = Cos2sSpreading(s_, t) / total_;
    if (!(density > 0.0)) break;
    t -= (cdf_[k - 1] + sum * h / 3.0 / total_ - u) / density;
    t = std::clamp(t, a, heading_[k]);
  }
  return t;
}

}  // namespace liftplan
