#include "engine/physics/private/mixed_lcp.h"

#include <cmath>

namespace liftplan {

bool Cholesky(double* a, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (int k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double l = std::sqrt(d);
    a[j * n + j] = l;
    for (int i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (int k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = s / l;
    }
  }
  return true;
}

void ForwardSub(const double* __restrict l, int n, double* __restrict x) {
  for (int i = 0; i < n; ++i) {
    double s = x[i];
    const double* li = l + i * n;
    for (int k = 0; k < i; ++k) s -= li[k] * x[k];
    x[i] = s / li[i];
  }
}

void BackSub(const double* __restrict l, int n, double* __restrict x) {
  for (int i = n - 1; i >= 0; --i) {
    const double xi = x[i] / l[i * n + i];
    x[i] = xi;
    const double* li = l + i * n;
    for (int k = 0; k < i; ++k) x[k] -= li[k] * xi;
  }
}

void CholeskySolve(const double* l, int n, double* x) {
  ForwardSub(l, n, x);
  BackSub(l, n, x);
}

double Dot(const double* a, const double* b, int n) {
  double s = 0;
  for (int k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

// A unilateral row off its cone: free and pulling negative, or at zero with a negative residual.
bool MixedLcp::Infeasible(const double* K, const double* b, const char* unilateral, int n,
                          const std::vector<char>& free_set, const double* x, int i) const {
  if (!unilateral[i]) return false;
  if (free_set[static_cast<size_t>(i)]) return x[i] < 0;
  return Dot(K + static_cast<size_t>(i) * static_cast<size_t>(n), x, n) - b[i] < 0;
}

bool MixedLcp::Solve(const double* K, const double* b, const char* unilateral, int n,
                     std::vector<char>& free_set, double* x, MixedLcpStats* stats) {
  MixedLcpStats local;
  MixedLcpStats& st = stats ? *stats : local;
  st = MixedLcpStats();
  for (int i = 0; i < n; ++i) {
    if (!unilateral[i]) free_set[static_cast<size_t>(i)] = 1;
  }
  int best = n + 1;
  int failures = 0;
  const int max_passes = 10 * n + 20;
  for (int pass = 0; pass < max_passes; ++pass) {
    ++st.passes;
    index_f_.clear();
    for (int i = 0; i < n; ++i) {
      if (free_set[static_cast<size_t>(i)]) index_f_.push_back(i);
    }
    const int nf = static_cast<int>(index_f_.size());
    K_ff_.resize(static_cast<size_t>(nf * nf));
    x_f_.resize(static_cast<size_t>(nf));
    for (int a = 0; a < nf; ++a) {
      const int ia = index_f_[static_cast<size_t>(a)];
      x_f_[static_cast<size_t>(a)] = b[ia];
      for (int c = 0; c <= a; ++c) {
        K_ff_[static_cast<size_t>(a * nf + c)] = K[ia * n + index_f_[static_cast<size_t>(c)]];
      }
    }
    if (!Cholesky(K_ff_.data(), nf)) return false;
    CholeskySolve(K_ff_.data(), nf, x_f_.data());
    for (int i = 0; i < n; ++i) x[i] = 0.0;
    for (int a = 0; a < nf; ++a) {
      const double v = x_f_[static_cast<size_t>(a)];
      if (!std::isfinite(v)) return false;
      x[index_f_[static_cast<size_t>(a)]] = v;
    }
    flip_.assign(static_cast<size_t>(n), 0);
    int count = 0, last = -1;
    for (int i = 0; i < n; ++i) {
      if (Infeasible(K, b, unilateral, n, free_set, x, i)) {
        flip_[static_cast<size_t>(i)] = 1;
        ++count;
        last = i;
      }
    }
    if (count == 0) return true;
    if (count < best) {
      best = count;
      failures = 0;
    } else {
      ++failures;
    }
    if (failures < 3) {  // every infeasible row changes side
      for (int i = 0; i < n; ++i) free_set[static_cast<size_t>(i)] ^= flip_[static_cast<size_t>(i)];
    } else {  // Murty: the last infeasible row alone
      free_set[static_cast<size_t>(last)] ^= 1;
      ++st.single_pivots;
    }
  }
  return false;
}

}  // namespace liftplan
