// Standard test functions with known minima, for the optimiser tests.
#ifndef PG_TESTS_OPT_TEST_FUNCTIONS_H_
#define PG_TESTS_OPT_TEST_FUNCTIONS_H_

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cstdint>

#include "src/opt/problem.h"

namespace pg::opt::testing {

// f = |x|^2, minimum 0 at x = 0.
inline double Sphere(const Eigen::VectorXd& x, std::uint64_t) {
  return x.squaredNorm();
}

// f = sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, minimum 0 at x = (1, .., 1).
inline double Rosenbrock(const Eigen::VectorXd& x, std::uint64_t) {
  double f = 0.0;
  for (int i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

// A rollout that uses its stream: the sphere plus noise drawn from it, so
// that bit-identity also covers the per-candidate streams.
inline double NoisySphere(const Eigen::VectorXd& x, std::uint64_t stream) {
  SearchRng rng(stream);
  double f = x.squaredNorm();
  for (int k = 0; k < 8; ++k) f += 1e-3 * rng.Gaussian();
  return f;
}

// Two results equal bit for bit: the per-iteration best and mean, and the
// best point (same evaluation count for the GA).
inline void ExpectBitIdentical(const OptResult& a, const OptResult& b) {
  ASSERT_EQ(a.best_per_iteration.size(), b.best_per_iteration.size());
  ASSERT_EQ(a.evaluations, b.evaluations);
  for (std::size_t n = 0; n < a.best_per_iteration.size(); ++n) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.best_per_iteration[n]),
              std::bit_cast<std::uint64_t>(b.best_per_iteration[n]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.mean_per_iteration[n]),
              std::bit_cast<std::uint64_t>(b.mean_per_iteration[n]));
  }
  ASSERT_EQ(a.best_x.size(), b.best_x.size());
  for (int j = 0; j < a.best_x.size(); ++j) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.best_x[j]),
              std::bit_cast<std::uint64_t>(b.best_x[j]));
  }
}

inline Bounds Box(int dim, double lo, double hi) {
  return {Eigen::VectorXd::Constant(dim, lo),
          Eigen::VectorXd::Constant(dim, hi)};
}

}  // namespace pg::opt::testing

#endif  // PG_TESTS_OPT_TEST_FUNCTIONS_H_
