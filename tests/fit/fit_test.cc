// Residual functors and fits of src/fit on synthetic data with known
// parameters: exact recovery without noise, agreement with the reported
// covariance with noise, and robust losses against outliers.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "src/fit/estimate.h"
#include "src/fit/frequency_response.h"
#include "src/fit/models.h"
#include "src/fit/noise.h"
#include "src/fit/residuals.h"
#include "src/sim/random.h"

namespace pg::fit {
namespace {

// a four-step input like the roll-step experiment
std::shared_ptr<StepInput> Steps() {
  auto u = std::make_shared<StepInput>();
  u->times = {0.5, 2.0, 3.5, 5.0};
  u->levels = {3.0, 0.0, -3.0, 0.0};
  return u;
}

std::vector<double> Times(double t0, double t1, double dt) {
  std::vector<double> t;
  for (double x = t0; x < t1; x += dt) t.push_back(x);
  return t;
}

TEST(FitQuadratic, ExactWithoutNoiseAndCovarianceEqualsLinearTheory) {
  const double a = 0.09, b = 0.07, c = 5e-4, sigma = 1e-3;
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(i / 40.0);
    y.push_back((a * x.back() + b) * x.back() + c);
  }
  double p[3] = {0, 0, 0};
  ceres::Problem problem;
  for (size_t i = 0; i < x.size(); ++i) {
    problem.AddResidualBlock(QuadraticResidual::Create(x[i], y[i], sigma),
                             nullptr, p);
  }
  const FitResult r = Solve(problem, {{p, 3, {"a", "b", "c"}}});
  ASSERT_TRUE(r.covariance_ok);
  // noise-free data of the model itself: only rounding remains
  EXPECT_NEAR(r.value[0], a, 1e-12);
  EXPECT_NEAR(r.value[1], b, 1e-12);
  EXPECT_NEAR(r.value[2], c, 1e-12);
  // linear least squares: cov = sigma^2 (X^T X)^-1, independent of the data
  Eigen::MatrixXd xm(x.size(), 3);
  for (size_t i = 0; i < x.size(); ++i) xm.row(i) << x[i] * x[i], x[i], 1.0;
  const Eigen::MatrixXd cov = sigma * sigma * (xm.transpose() * xm).inverse();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.stddev[k], std::sqrt(cov(k, k)), 1e-9 * std::sqrt(cov(k, k)))
        << k;
  }
}

TEST(FitAffine, MonteCarloSpreadMatchesReportedSigma) {
  // 60 noisy data sets: the spread of the slope estimates must match the
  // covariance sigma; the sample std of 60 draws is within 3 x its relative
  // standard error 1/sqrt(2*59) = 9 % of the truth, so 27 % is the bound
  const int runs = 60;
  std::vector<double> est;
  double reported = 0;
  for (int k = 0; k < runs; ++k) {
    Rng rng(StreamSeed(7, "affine" + std::to_string(k)));
    double p[2] = {0, 0};
    ceres::Problem problem;
    for (int i = 0; i < 50; ++i) {
      const double x = 0.1 * i;
      problem.AddResidualBlock(
          AffineResidual::Create(x, 1.0 + 2.0 * x + 0.05 * rng.Gaussian(),
                                 0.05),
          nullptr, p);
    }
    const FitResult r = Solve(problem, {{p, 2, {"p0", "p1"}}});
    est.push_back(r.value[1]);
    reported = r.stddev[1];
  }
  double mean = 0, ss = 0;
  for (double e : est) mean += e / runs;
  for (double e : est) ss += (e - mean) * (e - mean);
  const double spread = std::sqrt(ss / (runs - 1));
  EXPECT_NEAR(spread / reported, 1.0, 0.27);
  // and the mean is unbiased within 4 standard errors of the mean
  EXPECT_NEAR(mean, 2.0, 4.0 * reported / std::sqrt(runs));
}

FitResult FitFirstOrderSteps(const std::vector<double>& t,
                             const std::vector<double>& y, double sigma,
                             ceres::LossFunction* loss = nullptr) {
  auto u = Steps();
  double p[2] = {1.0, 0.1}, d[1] = {0.0};
  ceres::Problem problem;
  for (size_t i = 0; i < t.size(); ++i) {
    problem.AddResidualBlock(
        FirstOrderStepResidual::Create(u, t[i], y[i], sigma), loss, p, d);
  }
  problem.SetParameterBlockConstant(d);
  problem.SetParameterLowerBound(p, 1, 1e-3);
  return Solve(problem, {{p, 2, {"K", "tau"}}, {d, 1, {"delay"}}});
}

std::vector<double> FirstOrderData(const std::vector<double>& t, double k,
                                   double tau) {
  auto u = Steps();
  std::vector<double> y;
  for (double ti : t) {
    double v = 0, p[2] = {k, tau}, d[1] = {0};
    FirstOrderStepResidual(u, ti, 0.0, 1.0)(p, d, &v);
    y.push_back(v);
  }
  return y;
}

TEST(FitFirstOrderSteps, RecoversParameters) {
  const auto t = Times(0.0, 6.5, 0.005);
  const auto y = FirstOrderData(t, 1.07, 0.16);
  const FitResult clean = FitFirstOrderSteps(t, y, 0.1);
  EXPECT_NEAR(clean.value[0], 1.07, 1e-9);
  EXPECT_NEAR(clean.value[1], 0.16, 1e-9);
  EXPECT_EQ(clean.stddev[2], 0.0);  // constant delay block
  // with noise: within 4 sigma of the truth (fails 1 in 16000 per entry)
  std::vector<double> yn = y;
  Rng rng(StreamSeed(3, "first"));
  Corrupt(yn, {0.1, 0.0, 0.0}, rng);
  const FitResult noisy = FitFirstOrderSteps(t, yn, 0.1);
  ASSERT_TRUE(noisy.covariance_ok);
  EXPECT_NEAR(noisy.value[0], 1.07, 4 * noisy.stddev[0]);
  EXPECT_NEAR(noisy.value[1], 0.16, 4 * noisy.stddev[1]);
  // the sigmas given were the truth, so chi^2 per dof is ~1 (+-3/sqrt(dof))
  EXPECT_NEAR(noisy.reduced_chi2, 1.0, 3.0 / std::sqrt(t.size()));
}

TEST(FitFirstOrderSteps, RobustLossRejectsOutliersThatBreakLeastSquares) {
  const auto t = Times(0.0, 6.5, 0.005);
  std::vector<double> y = FirstOrderData(t, 1.07, 0.16);
  Rng rng(StreamSeed(5, "outliers"));
  Corrupt(y, {0.1, 0.0, 0.0}, rng);
  // one-sided gross errors at 3 % of the samples, all during the +3 deg step
  int n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] > 1.0 && t[i] < 2.0 && i % 7 == 0) {
      y[i] += 5.0;
      ++n;
    }
  }
  ASSERT_GT(n, 20);
  const FitResult plain = FitFirstOrderSteps(t, y, 0.1);
  const FitResult robust =
      FitFirstOrderSteps(t, y, 0.1, new ceres::CauchyLoss(2.0));
  // plain least squares is pulled far outside its own error bars ...
  EXPECT_GT(std::abs(plain.value[0] - 1.07), 10 * plain.stddev[0]);
  // ... the robust fit stays within 4 of its sigmas
  EXPECT_NEAR(robust.value[0], 1.07, 4 * robust.stddev[0]);
  EXPECT_NEAR(robust.value[1], 0.16, 4 * robust.stddev[1]);
}

TEST(FitSecondOrderSteps, RecoversParametersWithDelay) {
  auto u = Steps();
  const double truth[3] = {1.0, 9.0, 0.6}, delay = 0.015;
  const auto t = Times(0.0, 6.5, 0.005);
  std::vector<double> y;
  for (double ti : t) {
    double v = 0, d[1] = {delay};
    SecondOrderStepResidual(u, ti, 0.0, 1.0)(truth, d, &v);
    y.push_back(v);
  }
  auto fit = [&](const std::vector<double>& data) {
    double p[3] = {1.1, 7.0, 0.8}, d[1] = {0.005};
    ceres::Problem problem;
    for (size_t i = 0; i < t.size(); ++i) {
      problem.AddResidualBlock(
          SecondOrderStepResidual::Create(u, t[i], data[i], 0.05), nullptr, p,
          d);
    }
    problem.SetParameterLowerBound(d, 0, 0.0);
    return Solve(problem, {{p, 3, {"K", "wn", "zeta"}}, {d, 1, {"delay"}}});
  };
  const FitResult clean = fit(y);
  EXPECT_NEAR(clean.value[0], 1.0, 1e-8);
  EXPECT_NEAR(clean.value[1], 9.0, 1e-7);
  EXPECT_NEAR(clean.value[2], 0.6, 1e-8);
  EXPECT_NEAR(clean.value[3], delay, 1e-9);
  std::vector<double> yn = y;
  Rng rng(StreamSeed(11, "second"));
  Corrupt(yn, {0.05, 0.0, 0.0}, rng);
  const FitResult noisy = fit(yn);
  ASSERT_TRUE(noisy.covariance_ok);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(noisy.value[k], truth[k], 4 * noisy.stddev[k]) << k;
  EXPECT_NEAR(noisy.value[3], delay, 4 * noisy.stddev[3]);
}

TEST(FitLaggedQuadratic, RecoversMapAndTimeConstant) {
  auto x = std::make_shared<StepInput>();
  x->u0 = 0.1;
  x->times = {0.5, 1.0, 1.5, 2.0};
  x->levels = {0.5, 1.0, 0.3, 0.7};
  const double truth[3] = {0.0915, 0.0677, 5.5e-4}, tau[1] = {0.072};
  const auto t = Times(0.0, 2.5, 0.001);
  std::vector<double> y;
  for (double ti : t) {
    double v = 0;
    LaggedQuadraticResidual(x, 4.0, ti, 0.0, 1.0)(truth, tau, &v);
    y.push_back(v);
  }
  double p[3] = {0.05, 0.05, 0.0}, q[1] = {0.05};
  ceres::Problem problem;
  for (size_t i = 0; i < t.size(); ++i) {
    problem.AddResidualBlock(
        LaggedQuadraticResidual::Create(x, 4.0, t[i], y[i], 1e-3), nullptr, p,
        q);
  }
  const FitResult r =
      Solve(problem, {{p, 3, {"a", "b", "c"}}, {q, 1, {"tau"}}});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.value[k], truth[k], 1e-10) << k;
  EXPECT_NEAR(r.value[3], 0.072, 1e-10);
}

TEST(FitFrequency, EmpiricalResponseOfAChirpRecoversFirstOrder) {
  // exact discrete simulation of K/(tau s + 1) under a zero-order-hold chirp
  // that starts and ends at rest; the DFT ratio then equals the continuous
  // G(jw) up to the hold (w dt / 2 = 0.013 rad phase at 4 Hz), which the
  // fitted tau absorbs to well under 1 % (dt/2 = 0.5 ms of 160 ms)
  const double k = 1.1, tau = 0.16, dt = 0.001;
  std::vector<double> t, u, y;
  double state = 0;
  const double a = std::exp(-dt / tau);
  for (int i = 0; i < 12000; ++i) {
    const double ti = i * dt;
    const double len = 9.0;
    const double env = ti < len ? std::sin(std::numbers::pi * ti / len) : 0.0;
    const double ui =
        env * std::sin(2 * std::numbers::pi * (0.2 * ti + 0.25 * ti * ti));
    t.push_back(ti);
    u.push_back(ui);
    y.push_back(state);
    state = a * state + (1 - a) * k * ui;
  }
  const auto pts = EmpiricalFrequencyResponse(
      t, u, y,
      LogSpace(2 * std::numbers::pi * 0.3, 2 * std::numbers::pi * 4, 20), 0.01);
  double p[2] = {1.0, 0.1}, d[1] = {0.0};
  ceres::Problem problem;
  for (const auto& q : pts) {
    problem.AddResidualBlock(
        FirstOrderFrequencyResidual::Create(q.w, q.re, q.im, q.sigma), nullptr,
        p, d);
  }
  problem.SetParameterLowerBound(d, 0, 0.0);
  const FitResult r = Solve(problem, {{p, 2, {"K", "tau"}}, {d, 1, {"delay"}}});
  EXPECT_NEAR(r.value[0], k, 1e-3 * k);
  EXPECT_NEAR(r.value[1], tau, 5e-3 * tau);
  // the sample-and-hold acts as a delay of about dt / 2 .. dt
  EXPECT_LT(r.value[2], 1.5 * dt);
}

TEST(FitNoise, CorruptIsDeterministicAndMarksOutliers) {
  std::vector<double> a(1000, 0.0), b(1000, 0.0);
  Rng r1(StreamSeed(1, "n")), r2(StreamSeed(1, "n"));
  const auto oa = Corrupt(a, {0.1, 0.02, 5.0}, r1);
  const auto ob = Corrupt(b, {0.1, 0.02, 5.0}, r2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(oa, ob);
  // 2 % of 1000: 20 expected, binomial sd 4.4
  EXPECT_GT(oa.size(), 5u);
  EXPECT_LT(oa.size(), 40u);
  for (int i : oa) EXPECT_GT(std::abs(a[i]), 4.0);
}

}  // namespace
}  // namespace pg::fit
