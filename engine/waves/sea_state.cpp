#include "engine/waves/sea_state.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

// A uniform number in [0, 1) from the generator's raw 64 bits: the top 53 bits.
double Uniform(std::mt19937_64& gen) {
  return static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0);
}

// In-place iterative radix-2 FFT of a power-of-two length, sign +1: x_k = sum_n X_n e^(+2 pi i
// n k / N) (the inverse transform without the 1/N).
void InverseFft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double angle = 2.0 * kPi / static_cast<double>(len);
    for (size_t i = 0; i < n; i += len) {
      for (size_t k = 0; k < len / 2; ++k) {
        // The twiddle factor from its angle each time (not by recurrence): exact to round-off.
        const std::complex<double> w(std::cos(angle * static_cast<double>(k)),
                                     std::sin(angle * static_cast<double>(k)));
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

}  // namespace

WaveRecord Regular(const RegularWave& wave, double duration) {
  WaveRecord r;
  r.duration = duration;
  r.components.push_back({0.5 * wave.height, 2.0 * kPi / wave.period, 0.0, wave.heading});
  return r;
}

WaveRecord Irregular(const IrregularSea& sea, double duration, uint64_t seed) {
  WaveRecord r;
  r.duration = duration;
  r.on_grid = true;
  const double dw = 2.0 * kPi / duration;
  const double wp = sea.spectrum.PeakFrequency();
  const long first = std::max(1L, static_cast<long>(std::ceil(0.5 * wp / dw)));
  const long last = static_cast<long>(std::floor(6.0 * wp / dw));
  std::mt19937_64 gen(seed);
  const bool spread = sea.spreading > 0.0;
  const Cos2sSampler sampler(spread ? sea.spreading : 1.0);
  for (long n = first; n <= last; ++n) {
    const double w = static_cast<double>(n) * dw;
    WaveComponent c;
    c.omega = w;
    c.amplitude = std::sqrt(2.0 * sea.spectrum.Density(w) * dw);
    c.phase = 2.0 * kPi * Uniform(gen);
    c.heading = sea.heading + (spread ? sampler.Quantile(Uniform(gen)) : 0.0);
    r.components.push_back(c);
  }
  return r;
}

WaveRecord SeenFrom(const WaveRecord& record, double x, double y, double heading) {
  WaveRecord r = record;
  for (WaveComponent& c : r.components) {
    const double k = c.omega * c.omega / kStandardGravity;
    c.phase -= k * (x * std::cos(c.heading) + y * std::sin(c.heading));
    c.heading -= heading;
  }
  return r;
}

double Elevation(const WaveRecord& record, double t) {
  double eta = 0.0;
  for (const WaveComponent& c : record.components)
    eta += c.amplitude * std::cos(c.omega * t + c.phase);
  return eta;
}

SampledSeries SampleResponse(const WaveRecord& record,
                             const std::vector<std::complex<double>>& transfer, double max_dt) {
  if (transfer.size() != record.components.size()) {
    throw std::invalid_argument("SampleResponse: one transfer value per component");
  }
  if (!(max_dt > 0.0) || !(record.duration > 0.0)) {
    throw std::invalid_argument("SampleResponse: the step and the duration must be > 0 s");
  }
  SampledSeries out;
  if (!record.on_grid) {
    const size_t n = static_cast<size_t>(std::floor(record.duration / max_dt)) + 1;
    out.dt = max_dt;
    out.values.assign(n, 0.0);
    for (size_t i = 0; i < record.components.size(); ++i) {
      const WaveComponent& c = record.components[i];
      const std::complex<double> h = c.amplitude * transfer[i];
      for (size_t k = 0; k < n; ++k) {
        const double arg = c.omega * static_cast<double>(k) * max_dt + c.phase;
        out.values[k] += h.real() * std::cos(arg) - h.imag() * std::sin(arg);
      }
    }
    return out;
  }
  const double dw = 2.0 * kPi / record.duration;
  long n_max = 0;
  for (const WaveComponent& c : record.components) {
    n_max = std::max(n_max, std::lround(c.omega / dw));
  }
  size_t n = 1;
  while (n < static_cast<size_t>(2 * n_max + 1) ||
         record.duration / static_cast<double>(n) > max_dt) {
    n <<= 1;
  }
  std::vector<std::complex<double>> spectrum(n);
  for (size_t i = 0; i < record.components.size(); ++i) {
    const WaveComponent& c = record.components[i];
    const size_t bin = static_cast<size_t>(std::lround(c.omega / dw));
    spectrum[bin] += c.amplitude * transfer[i] * std::polar(1.0, c.phase);
  }
  InverseFft(spectrum);
  out.dt = record.duration / static_cast<double>(n);
  out.values.resize(n);
  for (size_t k = 0; k < n; ++k) out.values[k] = spectrum[k].real();
  return out;
}

}  // namespace liftplan
