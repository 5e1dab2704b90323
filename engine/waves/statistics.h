// Statistics of a sampled time series from a run in waves (hook loads, rope tensions, motions):
// extremes, the most probable maximum over the duration, and the slack and snap events of a
// tension-only line.
//
// Most probable maximum (DNV-RP-H103 3.4.3, DNV-RP-C205 3.5.10.3): for a narrow-banded Gaussian
// process with mean mu and standard deviation sigma, the largest of its n maxima is most
// probably mu + sigma sqrt(2 ln n). n is taken as the number of zero up-crossings of x - mu in
// the record (one maximum per cycle), so MPM = mu + sigma sqrt(2 ln n) for n >= 2 and the
// sample maximum otherwise.
#pragma once

#include <cstddef>
#include <vector>

namespace liftplan {

struct SeriesStatistics {
  std::size_t samples = 0;
  double min = 0.0, max = 0.0;
  double mean = 0.0, sigma = 0.0;  // sigma: the population standard deviation
  std::size_t upcrossings = 0;     // zero up-crossings of x - mean
  double mpm = 0.0;                // most probable maximum, as above
};

// The statistics of x (at least one sample).
SeriesStatistics Statistics(const std::vector<double>& x);

// A span of a tension-only line at zero tension, and what followed it: a snap is the
// re-tensioning peak after a slack span (the largest tension before the next slack span or the
// end), with the time of that peak.
struct SlackEvent {
  double start = 0.0, end = 0.0;  // s; end: the first sample taut again (or the last sample)
  bool retensioned = false;
  double snap_tension = 0.0;  // N, the peak after it
  double snap_time = 0.0;     // s
};

// The slack spans of a tension series sampled at `times` (tension exactly 0 is slack, as the
// time domain reports it).
std::vector<SlackEvent> SlackEvents(const std::vector<double>& times,
                                    const std::vector<double>& tension);

}  // namespace liftplan
