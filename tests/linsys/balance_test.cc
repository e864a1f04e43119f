#include "src/linsys/balance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/sim/error.h"

namespace pg::linsys {
namespace {

StateSpace Ss(const Eigen::VectorXd& num, const Eigen::VectorXd& den) {
  return ControllableCanonical(TransferFunction(num, den));
}

TEST(LyapunovTest, ScalarAndResidual) {
  // a x + x a + q = 0 -> x = -q / (2a)
  const Eigen::MatrixXd x = SolveLyapunov(Eigen::MatrixXd::Constant(1, 1, -3.0),
                                          Eigen::MatrixXd::Constant(1, 1, 6.0));
  EXPECT_NEAR(x(0, 0), 1.0, 1e-15);
  // complex eigenvalues, non-symmetric q
  const Eigen::Matrix3d a =
      (Eigen::Matrix3d() << -1, 4, 0, -4, -1, 1, 0, 0, -2).finished();
  const Eigen::Matrix3d q =
      (Eigen::Matrix3d() << 2, 1, 0, 0, 3, 1, 1, 0, 1).finished();
  const Eigen::MatrixXd y = SolveLyapunov(a, q);
  EXPECT_LT((a * y + y * a.transpose() + q).norm(), 1e-13);
  EXPECT_THROW(SolveLyapunov((Eigen::Matrix2d() << 0, 1, -1, 0).finished(),
                             Eigen::Matrix2d::Identity()),
               pg::Error);
}

TEST(BalanceTest, FirstOrderHankelValue) {
  // b/(s + a): hsv = |b| / (2 a)
  const Eigen::VectorXd hsv = HankelSingularValues(
      Ss(Eigen::VectorXd::Constant(1, 3.0), Eigen::Vector2d(1, 2)));
  ASSERT_EQ(hsv.size(), 1);
  EXPECT_NEAR(hsv[0], 0.75, 1e-15);
}

TEST(BalanceTest, AllPassHasUnitHankelValues) {
  // every hsv of a stable all-pass system is 1
  const Eigen::VectorXd h1 =
      HankelSingularValues(Ss(Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1)));
  EXPECT_NEAR(h1[0], 1.0, 1e-14);
  const Eigen::VectorXd h2 = HankelSingularValues(
      Ss(Eigen::Vector3d(1, -2, 2), Eigen::Vector3d(1, 2, 2)));
  EXPECT_NEAR(h2[0], 1.0, 1e-12);
  EXPECT_NEAR(h2[1], 1.0, 1e-12);
}

TEST(BalanceTest, TwoModalStatesClosedForm) {
  // x1' = -a x1 + u, x2' = -b x2 + u, y = x1 + c x2: gramians in closed
  // form Wc_ij = 1/(l_i + l_j), Wo_ij = c_i c_j/(l_i + l_j); hsv^2 = eig(Wc Wo)
  const double a = 1.0, b = 4.0, c = -2.0;
  StateSpace s{Eigen::Vector2d(-a, -b).asDiagonal(), Eigen::Vector2d(1, 1),
               Eigen::RowVector2d(1, c), Eigen::MatrixXd::Zero(1, 1)};
  Eigen::Matrix2d wc, wo;
  wc << 1 / (2 * a), 1 / (a + b), 1 / (a + b), 1 / (2 * b);
  wo << 1 / (2 * a), c / (a + b), c / (a + b), c * c / (2 * b);
  EXPECT_NEAR((ControllabilityGramian(s) - wc).norm(), 0, 1e-15);
  EXPECT_NEAR((ObservabilityGramian(s) - wo).norm(), 0, 1e-15);
  const Eigen::Matrix2d p = wc * wo;
  const double tr = p.trace(), det = p.determinant();
  const double l1 = 0.5 * (tr + std::sqrt(tr * tr - 4 * det));
  const double l2 = 0.5 * (tr - std::sqrt(tr * tr - 4 * det));
  const BalancedRealization br = Balance(s);
  EXPECT_NEAR(br.hsv[0], std::sqrt(l1), 1e-14);
  EXPECT_NEAR(br.hsv[1], std::sqrt(l2), 1e-14);
  // balanced: both gramians equal diag(hsv)
  const Eigen::MatrixXd d = br.hsv.asDiagonal();
  EXPECT_NEAR((ControllabilityGramian(br.sys) - d).norm(), 0, 1e-13);
  EXPECT_NEAR((ObservabilityGramian(br.sys) - d).norm(), 0, 1e-13);
  EXPECT_GE(br.sys.b(0, 0), 0.0);
  EXPECT_GE(br.sys.b(1, 0), 0.0);
}

TEST(BalanceTest, TruncationBoundAndMatchDc) {
  // (s+3)(s+4)(s+6) / ((s+1)(s+2)(s+5)(s+10))
  const StateSpace s =
      Ss(Eigen::Vector4d(1, 13, 54, 72),
         (Eigen::VectorXd(5) << 1, 18, 97, 180, 100).finished());
  const Eigen::VectorXd hsv = HankelSingularValues(s);
  for (int r = 1; r < 4; ++r) {
    const double bound = 2.0 * hsv.tail(4 - r).sum();
    for (Elimination m : {Elimination::kTruncate, Elimination::kMatchDc}) {
      const StateSpace red = BalancedReduce(s, r, m);
      ASSERT_EQ(red.states(), r);
      // ||G - Gr||_inf <= 2 sum of discarded hsv, checked on a grid
      for (double w : LogSpace(1e-3, 1e3, 400)) {
        const auto e =
            FreqResponse(s, {w})[0](0, 0) - FreqResponse(red, {w})[0](0, 0);
        // (the bound is attained at w -> 0 for this relaxation system)
        EXPECT_LE(std::abs(e), bound * (1 + 1e-7));
      }
    }
    // residualisation keeps the dc gain, truncation keeps D
    EXPECT_NEAR(DcGain(BalancedReduce(s, r, Elimination::kMatchDc))(0, 0),
                DcGain(s)(0, 0), 1e-12);
    EXPECT_EQ(BalancedReduce(s, r, Elimination::kTruncate).d(0, 0), 0.0);
  }
  EXPECT_THROW(BalancedReduce(s, 0, Elimination::kTruncate), pg::Error);
}

TEST(BalanceTest, RejectsUnstableAndNonMinimal) {
  EXPECT_THROW(HankelSingularValues(
                   Ss(Eigen::VectorXd::Ones(1), Eigen::Vector2d(1, -1))),
               pg::Error);
  // (s + 1)/((s + 1)(s + 2)) in companion form is unobservable
  EXPECT_THROW(
      HankelSingularValues(Ss(Eigen::Vector2d(1, 1), Eigen::Vector3d(1, 3, 2))),
      pg::Error);
}

}  // namespace
}  // namespace pg::linsys
