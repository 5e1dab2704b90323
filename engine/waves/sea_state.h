// Sea states as sums of wave components, synthesised from a seed so that a run is reproducible
// bit for bit, and sampled on a time grid.
//
// Convention. The surface elevation at the vessel origin is eta(t) = sum_i a_i cos(w_i t + p_i).
// A component's heading is the direction it travels toward, measured in the vessel frame from
// +x (bow) toward +y (port), as WAMIT's beta: 180 deg is a head sea, 0 deg a following sea,
// 90 deg a beam sea from starboard.
//
// Irregular seas (the random-phase method, DNV-RP-C205 3.5.11): components at the frequencies
// w_n = n dw, dw = 2 pi / T for a record of duration T, so the record does not repeat within T,
// from 0.5 wp to 6 wp (below, JONSWAP holds less than 1e-8 of m0; above, about 0.1 %). Each has
// the amplitude sqrt(2 S(w_n) dw) and a phase drawn uniformly from the seed. A short-crested sea
// (cos-2s spreading, s > 0) gives each frequency one heading drawn from the spreading (the
// single-summation method: no two components share a frequency, so the record stays ergodic).
// Random numbers are taken from std::mt19937_64's raw 64-bit output (never through a standard
// distribution, whose algorithm the library may choose), so a seed gives the same record with
// every standard library.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include "engine/waves/spectrum.h"

namespace liftplan {

struct WaveComponent {
  double amplitude = 0.0;  // m
  double omega = 0.0;      // rad/s
  double phase = 0.0;      // rad
  double heading = 0.0;    // rad, direction of travel, vessel frame
};

struct RegularWave {
  double height = 0.0;   // crest to trough, m
  double period = 0.0;   // s
  double heading = 0.0;  // rad
};

struct IrregularSea {
  WaveSpectrum spectrum;
  double heading = 0.0;    // mean direction of travel, rad
  double spreading = 0.0;  // cos-2s exponent s; 0: long-crested
};

// A sea state's components, and whether they lie on the frequency grid n * 2 pi / duration
// (then SampleResponse uses an FFT).
struct WaveRecord {
  std::vector<WaveComponent> components;
  double duration = 0.0;  // s
  bool on_grid = false;
};

WaveRecord Regular(const RegularWave& wave, double duration);
WaveRecord Irregular(const IrregularSea& sea, double duration, uint64_t seed);

// The record as seen from a frame whose origin is at (x, y) of the vessel frame and whose x axis
// points at `heading` (rad, from the vessel's x toward its y): each component's phase shifted to
// that point, p - k (x cos b + y sin b) with the deep-water wave number k = w^2 / g (the elevation
// there is sum_i a_i cos(w_i t + p_i - k_i . r)), and its heading made relative to that x axis,
// b - heading. A second vessel's RAOs then apply to it as to the vessel's own.
WaveRecord SeenFrom(const WaveRecord& record, double x, double y, double heading);

// eta(t) at the vessel origin, by direct summation.
double Elevation(const WaveRecord& record, double t);

// Samples of x(t) = sum_i a_i Re(H_i e^(i (w_i t + p_i))) at t_k = k dt, k = 0..n-1, for a
// transfer function value H_i per component (1 for the elevation itself). A record on the grid
// is summed by one inverse FFT of 2^m >= max(n, 2 n_max + 1) points, dt = duration / 2^m with
// n = 2^m (`dt` and the sample count are chosen here: the first power of two whose step is at
// most `max_dt`); a record off the grid (a regular wave) is summed directly at t_k = k max_dt
// over the duration.
struct SampledSeries {
  double dt = 0.0;
  std::vector<double> values;
};
SampledSeries SampleResponse(const WaveRecord& record,
                             const std::vector<std::complex<double>>& transfer, double max_dt);

}  // namespace liftplan
