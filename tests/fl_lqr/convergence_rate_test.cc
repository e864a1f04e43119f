#include "controllers/fl_lqr/convergence_rate.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace pg::fl_lqr {
namespace {

TEST(ConvergenceRateTest, SeedsPrintedFactors) {
  // H11 = 2, H12 = -0.02/eps^(1/4), H22 = 1/(25 eps) - 8 K, N2 = 1 and
  // Delta_max = k P / 2 = 400 sqrt(0.006) 25 / 2 = 387.3 (the seed's 387).
  const FlLqrParams p;
  const ConvergenceRate r = ComputeConvergenceRate(p);
  EXPECT_DOUBLE_EQ(r.h11, 2.0);
  EXPECT_NEAR(r.h12, -0.02 / std::pow(0.006, 0.25), 1e-12);
  EXPECT_NEAR(r.h22, 1 / (25 * 0.006) - 8 * EpsilonLqrGain(p), 1e-12);
  EXPECT_DOUBLE_EQ(r.n2, 1.0);
  EXPECT_NEAR(r.delta_max, 387.3, 0.05);
  EXPECT_EQ(std::round(r.delta_max), 387.0);
}

TEST(ConvergenceRateTest, NIsTheSmallestEigenvalueOfH) {
  // eq. (104): nabla_min(H) = 2 alpha_s = N, checked by an eigen solver
  for (double qr : {0.01, 1.0 / 6, 1.0, 6.0}) {
    FlLqrParams p;
    p.q = qr;
    const ConvergenceRate r = ComputeConvergenceRate(p);
    Eigen::Matrix2d h;
    h << r.h11, r.h12, r.h12, r.h22;
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(h)
                            .eigenvalues()
                            .minCoeff();
    EXPECT_NEAR(r.n, lmin, 1e-12) << qr;
  }
}

TEST(ConvergenceRateTest, SeedsNComesFromQOverROfOneSixth) {
  // Finding: the seed's N = 1.99884 (alpha_s = 0.99942, printed 1.00058)
  // is what Q/R = 1/6 gives; its K = 0.803 is what Q/R = 6 gives, where
  // N = 0.2379. The seed's reported numbers mix the two.
  FlLqrParams sixth;
  sixth.q = 1.0;
  sixth.r = 6.0;
  EXPECT_NEAR(ComputeConvergenceRate(sixth).n, 1.99884, 5e-6);
  EXPECT_NEAR(ComputeConvergenceRate(sixth).alpha_s, 0.99942, 5e-6);
  const ConvergenceRate six = ComputeConvergenceRate(FlLqrParams{});
  EXPECT_NEAR(six.n, 0.2379, 1e-4);
  EXPECT_TRUE(six.h_positive_definite);
}

TEST(ConvergenceRateTest, FitnessFallsWithQOverRAndHLosesDefinitenessNear6p25) {
  // N depends on Q and R only through K(Q/R), and K grows with Q/R, so 1/N
  // grows with Q/R: PSO on it is driven to the smallest Q/R of its box. H
  // stays positive definite while H22 > H12^2/H11, i.e. K < 0.8330, Q/R <
  // 6.247 at epsilon = 0.006.
  double last = 0.0;
  for (double qr : {0.01, 0.1, 1.0, 3.0, 6.0, 6.2}) {
    FlLqrParams p;
    p.q = qr;
    const double f = SeedFitness(p);
    EXPECT_GT(f, last) << qr;
    last = f;
  }
  FlLqrParams edge;
  edge.q = 6.25;
  EXPECT_TRUE(std::isinf(SeedFitness(edge)));
}

}  // namespace
}  // namespace pg::fl_lqr
