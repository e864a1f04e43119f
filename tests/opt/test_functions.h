// Standard test functions with known minima, for the optimiser tests.
#ifndef PG_TESTS_OPT_TEST_FUNCTIONS_H_
#define PG_TESTS_OPT_TEST_FUNCTIONS_H_

#include <Eigen/Dense>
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

inline Bounds Box(int dim, double lo, double hi) {
  return {Eigen::VectorXd::Constant(dim, lo),
          Eigen::VectorXd::Constant(dim, hi)};
}

}  // namespace pg::opt::testing

#endif  // PG_TESTS_OPT_TEST_FUNCTIONS_H_
