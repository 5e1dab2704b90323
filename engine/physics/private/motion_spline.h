// The vessel's prescribed motion between its samples: a natural cubic spline per DOF.
#pragma once

#include <cstddef>
#include <vector>

namespace liftplan {

// Natural cubic spline through (t, y): C2, zero second derivative at both ends; held constant
// outside the samples.
struct Spline {
  std::vector<double> t, y, m;  // m: second derivatives at the knots
  void Fit(const std::vector<double>& times, const std::vector<double>& values);
  // The value, its rate and its acceleration at x.
  void Eval(double x, double& value, double& rate, double& accel) const;
  // The same, starting the search for x's interval at *hint (updated): a world stepping through
  // time finds the interval in a step or two instead of a binary search of the whole record.
  void Eval(double x, std::size_t& hint, double& value, double& rate, double& accel) const;
};

}  // namespace liftplan
