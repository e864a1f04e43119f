#include "src/linsys/transfer_function.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "src/linsys/polynomial.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

using Complex = std::complex<double>;

TEST(PolynomialTest, MulAddEvalRoots) {
  // (s + 1)(s + 2) = s^2 + 3 s + 2
  const Eigen::VectorXd p =
      PolyMul(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 2));
  EXPECT_EQ(p, Eigen::Vector3d(1, 3, 2));
  EXPECT_EQ(PolyAdd(p, Eigen::Vector2d(1, 1)), Eigen::Vector3d(1, 4, 3));
  EXPECT_NEAR(std::abs(PolyEval(p, Complex(0, 1)) - Complex(1, 3)), 0.0, 1e-15);
  std::vector<Complex> r = PolyRoots(p);
  std::sort(r.begin(), r.end(),
            [](Complex a, Complex b) { return a.real() < b.real(); });
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].real(), -2.0, 1e-12);
  EXPECT_NEAR(r[1].real(), -1.0, 1e-12);
  EXPECT_TRUE(PolyFromRoots(r).isApprox(p, 1e-12));
  EXPECT_EQ(PolyDegree(Eigen::Vector3d(0, 0, 5)), 0);
  EXPECT_EQ(PolyTrim(Eigen::Vector3d(0, 2, 5)), Eigen::Vector2d(2, 5));
}

TEST(TransferFunctionTest, FirstOrderFrequencyResponse) {
  // G = a/(s + a): |G(ja)| = 1/sqrt(2), phase -45 deg
  const double a = 3.0;
  const TransferFunction g(Eigen::VectorXd::Constant(1, a),
                           Eigen::Vector2d(1, a));
  EXPECT_NEAR(std::abs(g.FreqResponse(a)), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(std::arg(g.FreqResponse(a)), -std::numbers::pi / 4, 1e-15);
  EXPECT_DOUBLE_EQ(g.DcGain(), 1.0);
  const BodeData b = Bode(g, {a});
  EXPECT_NEAR(b.mag_db[0], -10.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(b.phase_deg[0], -45.0, 1e-12);
}

TEST(TransferFunctionTest, SeriesParallelFeedback) {
  const TransferFunction g1(Eigen::VectorXd::Ones(1), Eigen::Vector2d(1, 1));
  const TransferFunction g2(Eigen::VectorXd::Constant(1, 2),
                            Eigen::Vector2d(1, 3));
  const Complex s(0.3, 0.7);
  EXPECT_NEAR(std::abs(Series(g1, g2).Eval(s) - g1.Eval(s) * g2.Eval(s)), 0,
              1e-14);
  EXPECT_NEAR(std::abs(Parallel(g1, g2).Eval(s) - g1.Eval(s) - g2.Eval(s)), 0,
              1e-14);
  const Complex neg = g1.Eval(s) / (1.0 + g1.Eval(s) * g2.Eval(s));
  const Complex pos = g1.Eval(s) / (1.0 - g1.Eval(s) * g2.Eval(s));
  EXPECT_NEAR(std::abs(Feedback(g1, g2, -1).Eval(s) - neg), 0, 1e-14);
  EXPECT_NEAR(std::abs(Feedback(g1, g2, +1).Eval(s) - pos), 0, 1e-14);
  EXPECT_THROW(Feedback(g1, g2, 0), pg::Error);
}

TEST(TransferFunctionTest, UnityFeedbackOfIntegratorIsFirstOrder) {
  // k/s in unity negative feedback = k/(s + k), pole at -k
  const TransferFunction cl = Feedback(
      Series(TransferFunction::Gain(4.0), TransferFunction::Integrator()),
      TransferFunction::Gain(1.0));
  ASSERT_EQ(cl.order(), 1);
  EXPECT_NEAR(cl.Poles()[0].real(), -4.0, 1e-14);
  EXPECT_DOUBLE_EQ(cl.DcGain(), 1.0);
}

TEST(TransferFunctionTest, PolesZerosProperness) {
  // (s + 5)/(s^2 + 2 s + 5): zero -5, poles -1 +- 2j
  const TransferFunction g(Eigen::Vector2d(1, 5), Eigen::Vector3d(1, 2, 5));
  EXPECT_TRUE(g.IsStrictlyProper());
  EXPECT_NEAR(g.Zeros()[0].real(), -5.0, 1e-14);
  for (Complex p : g.Poles()) {
    EXPECT_NEAR(p.real(), -1.0, 1e-12);
    EXPECT_NEAR(std::abs(p.imag()), 2.0, 1e-12);
  }
  EXPECT_FALSE(TransferFunction::Pid(1, 1, 1).IsProper());
  EXPECT_THROW(TransferFunction::Integrator().DcGain(), pg::Error);
  EXPECT_THROW(
      TransferFunction(Eigen::VectorXd::Ones(1), Eigen::Vector2d(0, 0)),
      pg::Error);
}

TEST(TransferFunctionTest, DifferentiateAndNormalize) {
  const TransferFunction g(Eigen::VectorXd::Constant(1, 4),
                           Eigen::Vector2d(2, 4));
  const TransferFunction n = g.Normalized();
  EXPECT_EQ(n.den(), Eigen::Vector2d(1, 2));
  EXPECT_EQ(n.num(), Eigen::VectorXd::Constant(1, 2));
  const Complex s(0.0, 1.5);
  EXPECT_NEAR(std::abs(Differentiate(g).Eval(s) - s * g.Eval(s)), 0, 1e-14);
}

TEST(TransferFunctionTest, LogSpaceEndsAndPhaseUnwrap) {
  const std::vector<double> w = LogSpace(0.1, 100.0, 31);
  EXPECT_NEAR(w.front(), 0.1, 1e-15);
  EXPECT_NEAR(w.back(), 100.0, 1e-12);
  // triple pole: phase goes to -270 deg without wrapping to +90
  const TransferFunction g(
      Eigen::VectorXd::Ones(1),
      PolyMul(PolyMul(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)),
              Eigen::Vector2d(1, 1)));
  const BodeData b = Bode(g, LogSpace(0.01, 1000, 200));
  EXPECT_NEAR(b.phase_deg.back(), -270.0, 0.5);
}

}  // namespace
}  // namespace pg::linsys
