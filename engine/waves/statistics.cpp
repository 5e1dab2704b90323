#include "engine/waves/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liftplan {

SeriesStatistics Statistics(const std::vector<double>& x) {
  if (x.empty()) throw std::invalid_argument("Statistics: no samples");
  SeriesStatistics s;
  s.samples = x.size();
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.sigma = std::sqrt(var / static_cast<double>(x.size()));
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (x[k - 1] - s.mean < 0.0 && x[k] - s.mean >= 0.0) ++s.upcrossings;
  }
  s.mpm = s.upcrossings >= 2
              ? s.mean + s.sigma * std::sqrt(2.0 * std::log(static_cast<double>(s.upcrossings)))
              : s.max;
  return s;
}

std::vector<SlackEvent> SlackEvents(const std::vector<double>& times,
                                    const std::vector<double>& tension) {
  if (times.size() != tension.size()) {
    throw std::invalid_argument("SlackEvents: one time per tension sample");
  }
  std::vector<SlackEvent> out;
  std::size_t k = 0;
  const std::size_t n = tension.size();
  while (k < n) {
    if (tension[k] != 0.0) {
      ++k;
      continue;
    }
    SlackEvent e;
    e.start = times[k];
    while (k < n && tension[k] == 0.0) ++k;
    e.end = times[k < n ? k : n - 1];
    e.retensioned = k < n;
    for (; k < n && tension[k] != 0.0; ++k) {
      if (tension[k] > e.snap_tension) {
        e.snap_tension = tension[k];
        e.snap_time = times[k];
      }
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace liftplan
