// The direct solve's mixed LCP (engine/physics/private/mixed_lcp.h) against the brute-force
// solution: every free set tried, the one whose solution satisfies every condition taken. For a
// positive definite K there is exactly one.
#include "engine/physics/private/mixed_lcp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace liftplan {
namespace {

struct Problem {
  int n = 0;
  std::vector<double> K, b;
  std::vector<char> unilateral;
};

// K = B B^T + eps I, with off-diagonal coupling as strong as `coupling` asks.
Problem Random(std::mt19937_64& rng, int n, double coupling) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Problem p;
  p.n = n;
  std::vector<double> B(static_cast<size_t>(n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      B[static_cast<size_t>(i * n + j)] = (i == j ? 1.0 : coupling) * u(rng);
  }
  p.K.assign(static_cast<size_t>(n * n), 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double s = i == j ? 1e-3 : 0.0;
      for (int k = 0; k < n; ++k)
        s += B[static_cast<size_t>(i * n + k)] * B[static_cast<size_t>(j * n + k)];
      p.K[static_cast<size_t>(i * n + j)] = s;
    }
  }
  p.b.resize(static_cast<size_t>(n));
  p.unilateral.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    p.b[static_cast<size_t>(i)] = u(rng);
    p.unilateral[static_cast<size_t>(i)] = u(rng) < 0.6 ? 1 : 0;
  }
  return p;
}

// Every free set (bilateral rows always in), solved by Gaussian elimination; the one that is a
// solution.
std::vector<double> BruteForce(const Problem& p) {
  const int n = p.n;
  for (int mask = 0; mask < (1 << n); ++mask) {
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) ok = p.unilateral[static_cast<size_t>(i)] || (mask >> i & 1);
    if (!ok) continue;
    std::vector<int> f;
    for (int i = 0; i < n; ++i) {
      if (mask >> i & 1) f.push_back(i);
    }
    const int m = static_cast<int>(f.size());
    std::vector<double> a(static_cast<size_t>(m * (m + 1)));
    for (int r = 0; r < m; ++r) {
      for (int c = 0; c < m; ++c)
        a[static_cast<size_t>(r * (m + 1) + c)] = p.K[static_cast<size_t>(f[r] * n + f[c])];
      a[static_cast<size_t>(r * (m + 1) + m)] = p.b[static_cast<size_t>(f[r])];
    }
    for (int c = 0; c < m; ++c) {  // no pivoting needed: positive definite
      for (int r = c + 1; r < m; ++r) {
        const double q =
            a[static_cast<size_t>(r * (m + 1) + c)] / a[static_cast<size_t>(c * (m + 1) + c)];
        for (int k = c; k <= m; ++k)
          a[static_cast<size_t>(r * (m + 1) + k)] -= q * a[static_cast<size_t>(c * (m + 1) + k)];
      }
    }
    std::vector<double> x(static_cast<size_t>(n), 0.0);
    for (int r = m - 1; r >= 0; --r) {
      double s = a[static_cast<size_t>(r * (m + 1) + m)];
      for (int k = r + 1; k < m; ++k)
        s -= a[static_cast<size_t>(r * (m + 1) + k)] * x[static_cast<size_t>(f[k])];
      x[static_cast<size_t>(f[r])] = s / a[static_cast<size_t>(r * (m + 1) + r)];
    }
    for (int i = 0; i < n && ok; ++i) {
      if (!p.unilateral[static_cast<size_t>(i)]) continue;
      double w = -p.b[static_cast<size_t>(i)];
      for (int k = 0; k < n; ++k)
        w += p.K[static_cast<size_t>(i * n + k)] * x[static_cast<size_t>(k)];
      ok = (mask >> i & 1) ? x[static_cast<size_t>(i)] >= -1e-12 : w >= -1e-12;
    }
    if (ok) return x;
  }
  ADD_FAILURE() << "no free set solves it";
  return {};
}

TEST(MixedLcp, MatchesTheBruteForceSolutionFromAnyStartingSet) {
  std::mt19937_64 rng(7);
  MixedLcp lcp;
  int cases = 0, single_pivot_cases = 0;
  for (double coupling : {0.1, 0.5, 1.0, 3.0}) {
    for (int n = 1; n <= 10; ++n) {
      for (int trial = 0; trial < 100; ++trial) {
        const Problem p = Random(rng, n, coupling);
        const std::vector<double> want = BruteForce(p);
        std::vector<char> free_set(static_cast<size_t>(n));
        for (char& f : free_set) f = rng() % 2 ? 1 : 0;  // any start
        std::vector<double> x(static_cast<size_t>(n));
        MixedLcpStats stats;
        ASSERT_TRUE(
            lcp.Solve(p.K.data(), p.b.data(), p.unilateral.data(), n, free_set, x.data(), &stats));
        for (int i = 0; i < n; ++i) {
          EXPECT_NEAR(x[static_cast<size_t>(i)], want[static_cast<size_t>(i)],
                      1e-9 * (1 + std::abs(want[static_cast<size_t>(i)])))
              << "n " << n << " coupling " << coupling << " trial " << trial << " row " << i;
          if (p.unilateral[static_cast<size_t>(i)]) {
            EXPECT_GE(x[static_cast<size_t>(i)], 0.0);
          }
        }
        ++cases;
        single_pivot_cases += stats.single_pivots > 0 ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(cases, 4 * 10 * 100);
  // Strongly coupled rows make the block steps cycle now and then: Murty's single pivots ran and
  // settled them.
  EXPECT_GT(single_pivot_cases, 0);
}

TEST(MixedLcp, StartingFromTheSolutionsSetTakesOneFactorisation) {
  std::mt19937_64 rng(11);
  MixedLcp lcp;
  for (int trial = 0; trial < 50; ++trial) {
    const Problem p = Random(rng, 8, 0.5);
    std::vector<double> x(8);
    std::vector<char> free_set(8, 0);
    ASSERT_TRUE(lcp.Solve(p.K.data(), p.b.data(), p.unilateral.data(), 8, free_set, x.data()));
    MixedLcpStats stats;
    ASSERT_TRUE(
        lcp.Solve(p.K.data(), p.b.data(), p.unilateral.data(), 8, free_set, x.data(), &stats));
    EXPECT_EQ(stats.passes, 1);
  }
}

TEST(MixedLcp, RefusesABlockThatIsNotPositiveDefinite) {
  // Two bilateral rows that are the same row: K singular.
  const std::vector<double> K = {1, 1, 1, 1};
  const std::vector<double> b = {1, 1};
  const std::vector<char> unilateral = {0, 0};
  std::vector<char> free_set = {1, 1};
  std::vector<double> x(2);
  MixedLcp lcp;
  EXPECT_FALSE(lcp.Solve(K.data(), b.data(), unilateral.data(), 2, free_set, x.data()));
}

}  // namespace
}  // namespace liftplan
