#include "src/linsys/riccati.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "src/linsys/discretize.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

Eigen::MatrixXd M1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

TEST(CareTest, ScalarClosedForm) {
  // 2 a x - b^2 x^2 / r + q = 0 -> x = r (a + sqrt(a^2 + b^2 q / r)) / b^2
  for (double a : {-1.0, 0.0, 2.0}) {
    const double b = 1.5, q = 2.0, r = 0.5;
    const double x = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    EXPECT_NEAR(SolveCare(M1(a), M1(b), M1(q), M1(r))(0, 0), x, 1e-13 * x);
  }
}

TEST(CareTest, DoubleIntegratorLqrClosedForm) {
  // x'' = u, Q = diag(q1, q2), R = r:
  // K = [sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))], X = [[k1 k2 r, k1 r], [k1 r,
  // k2 r]]
  const double q1 = 4.0, q2 = 1.0, r = 0.25;
  const Eigen::Matrix2d a = (Eigen::Matrix2d() << 0, 1, 0, 0).finished();
  const Eigen::Vector2d b(0, 1);
  const Eigen::Matrix2d q = Eigen::Vector2d(q1, q2).asDiagonal();
  const LqrResult l = Lqr(a, b, q, M1(r));
  const double k1 = std::sqrt(q1 / r), k2 = std::sqrt(q2 / r + 2 * k1);
  EXPECT_NEAR(l.k(0, 0), k1, 1e-12);
  EXPECT_NEAR(l.k(0, 1), k2, 1e-12);
  EXPECT_NEAR(l.x(0, 0), k1 * k2 * r, 1e-12);
  EXPECT_NEAR(l.x(0, 1), k1 * r, 1e-12);
  EXPECT_NEAR(l.x(1, 1), k2 * r, 1e-12);
  EXPECT_LT(CareResidual(a, b, q, M1(r), l.x), 1e-13);
  for (int i = 0; i < 2; ++i) EXPECT_LT(l.closed_loop_poles[i].real(), 0.0);
}

TEST(CareTest, RandomSystemsResidualAndStability) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 7, m = 1 + trial % 3;
    Eigen::MatrixXd a(n, n), b(n, m), cq(n, n);
    for (int i = 0; i < a.size(); ++i) a.data()[i] = nd(rng);
    for (int i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    for (int i = 0; i < cq.size(); ++i) cq.data()[i] = nd(rng);
    const Eigen::MatrixXd q = cq * cq.transpose();
    const Eigen::MatrixXd r =
        Eigen::MatrixXd::Identity(m, m) * (0.1 + trial % 4);
    const LqrResult l = Lqr(a, b, q, r);
    // 1e-9: one of these draws is nearly unstabilisable (||X|| ~ 1e6), where
    // the attainable relative residual is ~1e-16 ||X|| ||G|| / ||Q||
    EXPECT_LT(CareResidual(a, b, q, r, l.x), 1e-9) << "trial " << trial;
    EXPECT_LT((l.x - l.x.transpose()).norm(), 1e-12 * l.x.norm());
    for (int i = 0; i < n; ++i) EXPECT_LT(l.closed_loop_poles[i].real(), 0.0);
  }
}

TEST(CareTest, RejectsUnstabilisable) {
  // unstable mode not reached by u
  const Eigen::Matrix2d a = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  EXPECT_THROW(
      SolveCare(a, Eigen::Vector2d(0, 1), Eigen::Matrix2d::Identity(), M1(1)),
      pg::Error);
  EXPECT_THROW(
      SolveCare(a, Eigen::Vector2d(0, 1), Eigen::Matrix2d::Identity(), M1(-1)),
      pg::Error);
}

TEST(DareTest, ScalarGoldenRatio) {
  // a = b = q = r = 1: x = x - x^2/(1 + x) + 1 -> x^2 = x + 1
  EXPECT_NEAR(SolveDare(M1(1), M1(1), M1(1), M1(1))(0, 0),
              0.5 * (1 + std::sqrt(5.0)), 1e-14);
  // a = 0: x = q
  EXPECT_NEAR(SolveDare(M1(0), M1(1), M1(3), M1(1))(0, 0), 3.0, 1e-15);
}

TEST(DareTest, DoubleIntegratorApproachesContinuous) {
  // dlqr of the ZOH model with Q dt, R dt tends to the continuous lqr gain
  const Eigen::Matrix2d a = (Eigen::Matrix2d() << 0, 1, 0, 0).finished();
  const Eigen::Vector2d b(0, 1);
  const Eigen::Matrix2d q = Eigen::Matrix2d::Identity();
  const LqrResult lc = Lqr(a, b, q, M1(1));
  const double dt = 1e-4;
  const StateSpace sd = DiscretizeZoh(
      StateSpace{a, b, Eigen::RowVector2d(1, 0), Eigen::MatrixXd::Zero(1, 1)},
      dt);
  const LqrResult ld = Dlqr(sd.a, sd.b, q * dt, M1(dt));
  EXPECT_LT(DareResidual(sd.a, sd.b, q * dt, M1(dt), ld.x), 1e-12);
  EXPECT_NEAR((ld.k - lc.k).norm(), 0.0, 1e-3);
  for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(ld.closed_loop_poles[i]), 1.0);
}

TEST(DareTest, RandomSystemsResidual) {
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 6, m = 1 + trial % 2;
    Eigen::MatrixXd a(n, n), b(n, m);
    for (int i = 0; i < a.size(); ++i) a.data()[i] = nd(rng);
    for (int i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(m, m);
    const LqrResult l = Dlqr(a, b, q, r);
    EXPECT_LT(DareResidual(a, b, q, r, l.x), 1e-10) << "trial " << trial;
    for (int i = 0; i < n; ++i)
      EXPECT_LT(std::abs(l.closed_loop_poles[i]), 1.0);
  }
}

}  // namespace
}  // namespace pg::linsys
