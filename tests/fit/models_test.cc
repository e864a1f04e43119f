// The model functions of src/fit/models.h against closed forms.
#include "src/fit/models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace pg::fit {
namespace {

TEST(FitModels, FirstOrderStepClosedForm) {
  EXPECT_EQ(FirstOrderUnitStep(-0.1, 0.2), 0.0);
  EXPECT_EQ(FirstOrderUnitStep(0.0, 0.2), 0.0);
  // one time constant: 1 - 1/e
  EXPECT_NEAR(FirstOrderUnitStep(0.2, 0.2), 1.0 - std::exp(-1.0), 1e-15);
}

TEST(FitModels, SecondOrderUnderdampedOvershoot) {
  // the peak of the under-damped response is at pi / wd with overshoot
  // exp(-zeta pi / sqrt(1 - zeta^2)) (textbook); double rounding only
  const double wn = 6.0, zeta = 0.5;
  const double tp = std::numbers::pi / (wn * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(SecondOrderUnitStep(tp, wn, zeta) - 1.0,
              SecondOrderOvershootPct(zeta) / 100.0, 1e-12);
}

TEST(FitModels, SecondOrderContinuousAcrossCriticalDamping) {
  // critically damped closed form 1 - e^(-wn t)(1 + wn t); the three
  // branches meet it to O(|1 - zeta|) = 1e-7 relative
  const double wn = 10.0;
  for (double t : {0.01, 0.1, 0.3, 1.0}) {
    const double crit = 1.0 - std::exp(-wn * t) * (1.0 + wn * t);
    EXPECT_NEAR(SecondOrderUnitStep(t, wn, 1.0), crit, 1e-12) << t;
    EXPECT_NEAR(SecondOrderUnitStep(t, wn, 1.0 - 1e-7), crit, 1e-6) << t;
    EXPECT_NEAR(SecondOrderUnitStep(t, wn, 1.0 + 1e-7), crit, 1e-6) << t;
  }
}

TEST(FitModels, SecondOrderOverdampedIsFiniteForLongTimes) {
  // heavily over-damped and late: the cosh/sinh form overflows, ours is 1
  const double y = SecondOrderUnitStep(50.0, 200.0, 4.0);
  EXPECT_TRUE(std::isfinite(y));
  EXPECT_NEAR(y, 1.0, 1e-9);
  // and equals the two-pole partial fractions at a moderate time
  const double wn = 5.0, zeta = 2.0, t = 0.4;
  const double p1 = -wn * (zeta - std::sqrt(zeta * zeta - 1));
  const double p2 = -wn * (zeta + std::sqrt(zeta * zeta - 1));
  const double ref =
      1.0 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2);
  EXPECT_NEAR(SecondOrderUnitStep(t, wn, zeta), ref, 1e-12);
}

TEST(FitModels, FrequencyResponsesMatchComplexArithmetic) {
  const double w = 3.7, k = 1.3, tau = 0.2, wn = 9.0, zeta = 0.4, d = 0.02;
  const std::complex<double> s(0.0, w);
  const std::complex<double> g1 = k * std::exp(-s * d) / (tau * s + 1.0);
  const std::complex<double> g2 =
      k * wn * wn * std::exp(-s * d) / (s * s + 2.0 * zeta * wn * s + wn * wn);
  double re, im;
  FirstOrderFrequency(w, k, tau, d, &re, &im);
  EXPECT_NEAR(re, g1.real(), 1e-14);
  EXPECT_NEAR(im, g1.imag(), 1e-14);
  SecondOrderFrequency(w, k, wn, zeta, d, &re, &im);
  EXPECT_NEAR(re, g2.real(), 1e-14);
  EXPECT_NEAR(im, g2.imag(), 1e-14);
}

}  // namespace
}  // namespace pg::fit
