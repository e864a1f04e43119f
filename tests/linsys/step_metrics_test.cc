#include "src/linsys/step_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/sim/error.h"

namespace pg::linsys {
namespace {

StateSpace SecondOrder(double wn, double zeta) {
  return StateSpace{
      (Eigen::Matrix2d() << 0, 1, -wn * wn, -2 * zeta * wn).finished(),
      Eigen::Vector2d(0, wn * wn), Eigen::RowVector2d(1, 0),
      Eigen::MatrixXd::Zero(1, 1)};
}

TEST(StepInfoTest, FirstOrderClosedForm) {
  // a/(s + a): rise ln(9)/a, 2% settling ln(50)/a, no overshoot
  const double a = 5.5759;
  const StateSpace s{Eigen::MatrixXd::Constant(1, 1, -a),
                     Eigen::MatrixXd::Constant(1, 1, a),
                     Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  const StepMetrics m = StepInfo(s);
  EXPECT_NEAR(m.rise_time, std::log(9.0) / a, 1e-9);
  EXPECT_NEAR(m.settling_time, std::log(50.0) / a, 1e-9);
  EXPECT_DOUBLE_EQ(m.overshoot_pct, 0.0);
  EXPECT_NEAR(m.steady_state, 1.0, 1e-14);
}

TEST(StepInfoTest, SecondOrderOvershootAndPeakTime) {
  // overshoot 100 exp(-zeta pi / sqrt(1 - zeta^2)), peak at pi / wd
  for (double zeta : {0.2, 0.5, 0.6673}) {
    const double wn = 6.1058;
    const StepMetrics m = StepInfo(SecondOrder(wn, zeta));
    const double beta = std::sqrt(1 - zeta * zeta);
    EXPECT_NEAR(m.overshoot_pct,
                100 * std::exp(-zeta * std::numbers::pi / beta), 1e-8);
    EXPECT_NEAR(m.peak_time, std::numbers::pi / (wn * beta), 1e-6);
    EXPECT_NEAR(m.peak, 1 + std::exp(-zeta * std::numbers::pi / beta), 1e-10);
  }
}

TEST(StepInfoTest, SecondOrderRiseTimeAgainstBisectionOfFormula) {
  // y(t) = 1 - e^{-z w t} (cos(wd t) + z/beta sin(wd t)); crossing times by
  // bisection on the closed form
  const double wn = 2.0, zeta = 0.5, beta = std::sqrt(1 - zeta * zeta);
  auto y = [&](double t) {
    return 1 -
           std::exp(-zeta * wn * t) * (std::cos(wn * beta * t) +
                                       zeta / beta * std::sin(wn * beta * t));
  };
  auto cross = [&](double level) {
    double lo = 0,
           hi = 1.5;  // y rises monotonically to the first peak at 1.81 s
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (y(mid) < level ? lo : hi) = mid;
    }
    return lo;
  };
  const StepMetrics m = StepInfo(SecondOrder(wn, zeta));
  EXPECT_NEAR(m.rise_time, cross(0.9) - cross(0.1), 1e-9);
}

TEST(StepMetricsFromSamplesTest, InterpolatesCrossings) {
  // linear ramp to 1 at t = 1, then flat: rise 0.8 s, settles at 0.98 s
  std::vector<double> t, y;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i * 0.01);
    y.push_back(std::min(1.0, t.back()));
  }
  const StepMetrics m = StepMetricsFromSamples(t, y, 1.0);
  EXPECT_NEAR(m.rise_time, 0.8, 1e-12);
  EXPECT_NEAR(m.settling_time, 0.98, 1e-12);
  EXPECT_DOUBLE_EQ(m.overshoot_pct, 0.0);
  EXPECT_THROW(
      StepMetricsFromSamples(t, std::vector<double>(t.size(), 0.0), 1.0),
      pg::Error);
}

}  // namespace
}  // namespace pg::linsys
