#include "src/linsys/state_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/linsys/discretize.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

using Complex = std::complex<double>;

StateSpace FirstOrder(double a, double b) {
  return StateSpace{Eigen::MatrixXd::Constant(1, 1, -a),
                    Eigen::MatrixXd::Constant(1, 1, b),
                    Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
}

TEST(StateSpaceTest, ControllableCanonicalMatchesTf2ss) {
  // (2 s^2 + 3 s + 4)/(s^2 + 5 s + 6): D = 2, C = (3 - 10, 4 - 12)
  const TransferFunction g(Eigen::Vector3d(2, 3, 4), Eigen::Vector3d(1, 5, 6));
  const StateSpace s = ControllableCanonical(g);
  EXPECT_EQ(s.a, (Eigen::Matrix2d() << -5, -6, 1, 0).finished());
  EXPECT_EQ(s.b, Eigen::Vector2d(1, 0));
  EXPECT_EQ(s.c, Eigen::RowVector2d(-7, -8));
  EXPECT_EQ(s.d(0, 0), 2.0);
  // same frequency response
  for (double w : {0.1, 1.0, 10.0}) {
    EXPECT_NEAR(std::abs(FreqResponse(s, {w})[0](0, 0) - g.FreqResponse(w)), 0,
                1e-13);
  }
  const TransferFunction back = ToTransferFunction(s).Normalized();
  EXPECT_TRUE(back.num().isApprox(g.num(), 1e-12));
  EXPECT_TRUE(back.den().isApprox(g.den(), 1e-12));
}

TEST(StateSpaceTest, SeriesAndFeedbackMatchTransferFunctions) {
  const TransferFunction g1(Eigen::VectorXd::Ones(1), Eigen::Vector2d(1, 1));
  const TransferFunction g2(Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 1, 3));
  const StateSpace s1 = ControllableCanonical(g1),
                   s2 = ControllableCanonical(g2);
  const StateSpace ser = Series(s1, s2);
  const StateSpace fb = Feedback(s1, s2, -1);
  const StateSpace fbp =
      Feedback(s1, StaticGain(Eigen::MatrixXd::Constant(1, 1, 0.5)), +1);
  for (double w : {0.2, 2.0, 20.0}) {
    EXPECT_NEAR(std::abs(FreqResponse(ser, {w})[0](0, 0) -
                         Series(g1, g2).FreqResponse(w)),
                0, 1e-13);
    EXPECT_NEAR(std::abs(FreqResponse(fb, {w})[0](0, 0) -
                         Feedback(g1, g2, -1).FreqResponse(w)),
                0, 1e-13);
    EXPECT_NEAR(
        std::abs(FreqResponse(fbp, {w})[0](0, 0) -
                 Feedback(g1, TransferFunction::Gain(0.5), 1).FreqResponse(w)),
        0, 1e-13);
  }
  // feedthrough in both paths: algebraic loop solved exactly
  const StateSpace d1 = StaticGain(Eigen::MatrixXd::Constant(1, 1, 2.0));
  const StateSpace d2 = StaticGain(Eigen::MatrixXd::Constant(1, 1, 3.0));
  EXPECT_NEAR(Feedback(d1, d2, -1).d(0, 0), 2.0 / 7.0, 1e-15);
  const StateSpace bad = StaticGain(Eigen::MatrixXd::Constant(1, 1, 1.0));
  EXPECT_THROW(Feedback(bad, bad, +1), pg::Error);
}

TEST(StateSpaceTest, SimilarityKeepsResponseAndDcGain) {
  const StateSpace s = ControllableCanonical(
      TransferFunction(Eigen::Vector2d(1, 3), Eigen::Vector3d(1, 4, 8)));
  const Eigen::Matrix2d t = (Eigen::Matrix2d() << 2, 1, -1, 3).finished();
  const StateSpace z = Similarity(s, t);
  EXPECT_NEAR((DcGain(z) - DcGain(s)).norm(), 0, 1e-14);
  EXPECT_NEAR(DcGain(s)(0, 0), 3.0 / 8.0, 1e-15);
  EXPECT_NEAR(std::abs(FreqResponse(z, {1.7})[0](0, 0) -
                       FreqResponse(s, {1.7})[0](0, 0)),
              0, 1e-14);
}

TEST(MatrixExpTest, RotationAndDiagonal) {
  // exp([0 -w; w 0] t) is a rotation by w t; norm 50 forces squarings
  const double th = 50.0;
  const Eigen::Matrix2d m = (Eigen::Matrix2d() << 0, -th, th, 0).finished();
  const Eigen::MatrixXd e = MatrixExp(m);
  EXPECT_NEAR(e(0, 0), std::cos(th), 1e-12);
  EXPECT_NEAR(e(1, 0), std::sin(th), 1e-12);
  const Eigen::MatrixXd d = MatrixExp(Eigen::Vector3d(-1, 0.5, 2).asDiagonal());
  EXPECT_NEAR(d(0, 0), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(d(2, 2), std::exp(2.0), 1e-14);
  // nilpotent: exp([0 1; 0 0]) = [1 1; 0 1]
  const Eigen::MatrixXd n =
      MatrixExp((Eigen::Matrix2d() << 0, 1, 0, 0).finished());
  EXPECT_NEAR((n - (Eigen::Matrix2d() << 1, 1, 0, 1).finished()).norm(), 0,
              1e-15);
}

TEST(DiscretizeZohTest, FirstOrderAndDoubleIntegrator) {
  // x' = -a x + b u: Ad = exp(-a dt), Bd = b/a (1 - exp(-a dt))
  const double a = 5.0, b = 2.0, dt = 0.01;
  const StateSpace d = DiscretizeZoh(FirstOrder(a, b), dt);
  EXPECT_NEAR(d.a(0, 0), std::exp(-a * dt), 1e-15);
  EXPECT_NEAR(d.b(0, 0), b / a * (1 - std::exp(-a * dt)), 1e-15);
  EXPECT_DOUBLE_EQ(d.ts, dt);
  // double integrator: Ad = [1 dt; 0 1], Bd = [dt^2/2; dt]
  const StateSpace di{(Eigen::Matrix2d() << 0, 1, 0, 0).finished(),
                      Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0),
                      Eigen::MatrixXd::Zero(1, 1)};
  const StateSpace dd = DiscretizeZoh(di, 0.1);
  EXPECT_NEAR(dd.a(0, 1), 0.1, 1e-16);
  EXPECT_NEAR(dd.b(0, 0), 0.005, 1e-16);
  EXPECT_NEAR(dd.b(1, 0), 0.1, 1e-16);
  EXPECT_THROW(DiscretizeZoh(di, 0.0), pg::Error);
  EXPECT_THROW(DiscretizeZoh(dd, 0.1), pg::Error);
  // discrete dc gain equals continuous dc gain
  EXPECT_NEAR(DcGain(d)(0, 0), b / a, 1e-13);
}

TEST(StepResponseTest, FirstOrderIsExactAtSamples) {
  const double a = 2.0, b = 3.0;
  const StepData sd = StepResponse(FirstOrder(a, b), 2.0, 0.05);
  ASSERT_EQ(sd.t.size(), 41u);
  for (size_t k = 0; k < sd.t.size(); ++k) {
    EXPECT_NEAR(sd.y(k, 0), b / a * (1 - std::exp(-a * sd.t[k])), 1e-14);
  }
  EXPECT_NEAR(StepValueAt(FirstOrder(a, b), 0.37)[0],
              b / a * (1 - std::exp(-a * 0.37)), 1e-15);
}

TEST(StateSpaceTest, ValidateNamesBadDimensions) {
  StateSpace s = FirstOrder(1, 1);
  s.c = Eigen::MatrixXd::Ones(1, 2);
  EXPECT_THROW(s.Validate(), pg::Error);
  EXPECT_THROW(ControllableCanonical(TransferFunction::Pid(1, 1, 1)),
               pg::Error);
}

}  // namespace
}  // namespace pg::linsys
