#include "engine/physics/private/motion_spline.h"

#include <algorithm>

namespace liftplan {

void Spline::Fit(const std::vector<double>& times, const std::vector<double>& values) {
  t = times;
  y = values;
  const size_t n = t.size();
  m.assign(n, 0.0);
  if (n < 3) return;
  // Tridiagonal system for m[1..n-2] (Thomas algorithm).
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    const double r = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
    if (i == 1) break;
  }
}

void Spline::Eval(double x, double& value, double& rate, double& accel) const {
  size_t hint = 0;
  Eval(x, hint, value, rate, accel);
}

void Spline::Eval(double x, size_t& hint, double& value, double& rate, double& accel) const {
  const size_t n = t.size();
  rate = accel = 0.0;
  if (n == 0) {
    value = 0.0;
    return;
  }
  if (n == 1 || x <= t.front()) {
    value = y.front();
    return;
  }
  if (x >= t.back()) {
    value = y.back();
    return;
  }
  // The interval i with t[i] <= x < t[i + 1] (what upper_bound gives): from the hint when x is in
  // it or the next one, else by binary search.
  size_t i = hint;
  if (!(i + 1 < n && t[i] <= x && x < t[i + 1])) {
    if (i + 2 < n && t[i + 1] <= x && x < t[i + 2]) {
      ++i;
    } else {
      i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
    }
  }
  hint = i;
  const double h = t[i + 1] - t[i];
  const double A = (t[i + 1] - x) / h, B = (x - t[i]) / h;
  value =
      A * y[i] + B * y[i + 1] + ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * h * h / 6.0;
  rate = (y[i + 1] - y[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m[i] +
         (3.0 * B * B - 1.0) / 6.0 * h * m[i + 1];
  accel = A * m[i] + B * m[i + 1];
}

}  // namespace liftplan
