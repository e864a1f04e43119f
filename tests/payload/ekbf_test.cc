// The continuous-discrete EKBF of eqs. (7)-(11): on a linear system with
// measurements at period dt and R_k = R_c / dt its covariance follows the
// Kalman-Bucy Riccati equation, whose closed form and steady state (CARE)
// it must reach as dt -> 0 (first order in dt); the component-wise update
// equals the matrix update of eqs. (8)-(9); the model's Jacobian equals
// finite differences of eq. (1).
#include "controllers/payload/ekbf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/payload/coupled_model.h"
#include "src/linsys/riccati.h"
#include "src/sim/random.h"

namespace pg::payload {
namespace {

// dP/dt = 2 a P + q - P^2 / r (scalar Kalman-Bucy), closed form through its
// roots p+- = r (a +- sqrt(a^2 + q / r))
double KalmanBucyP(double a, double q, double r, double p0, double t) {
  const double beta = std::sqrt(a * a + q / r);
  const double pp = r * (a + beta), pm = r * (a - beta);
  const double c = (p0 - pp) / (p0 - pm) * std::exp(-2 * beta * t);
  return (pp - c * pm) / (1 - c);
}

// largest |P_filter(t) - P_closed(t)| over 0..2 s at measurement period dt
double ScalarError(double dt) {
  const double a = -0.7, q = 0.4, r = 0.05, p0 = 2.0;
  Ekbf<1, 1> f;
  f.Reset(Eigen::Matrix<double, 1, 1>(0.0), Eigen::Matrix<double, 1, 1>(p0));
  const Eigen::Matrix<double, 1, 1> fa(a), fq(q), h(1.0), rk(r / dt);
  double worst = 0;
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int k = 1; k <= steps; ++k) {
    f.Predict(fa * f.x(), fa, fq, dt);
    f.Update(Eigen::Matrix<double, 1, 1>(0.0), h * f.x(), h, rk);
    worst = std::max(worst,
                     std::abs(f.P()(0, 0) - KalmanBucyP(a, q, r, p0, k * dt)));
  }
  return worst;
}

TEST(Ekbf, ScalarCovarianceFollowsTheKalmanBucyClosedForm) {
  const double e1 = ScalarError(1e-4), e2 = ScalarError(5e-5);
  // P ~ 0.1..2 here: at the seed's 0.1 ms the gap is O(dt) ~ 1e-4
  EXPECT_LT(e1, 5e-4);
  // and it halves with dt (first order), to within 10 %
  EXPECT_NEAR(e1 / e2, 2.0, 0.2);
}

TEST(Ekbf, DoubleIntegratorReachesTheCareSteadyState) {
  // x = [pos, vel], dx = A x dt + dw, z = pos: P_inf solves the filter
  // CARE A P + P A^T - P H^T R^-1 H P + Q = 0 (the dual of the LQR CARE)
  Eigen::Matrix2d a;
  a << 0, 1, 0, -0.5;
  const Eigen::Matrix2d q = Eigen::Vector2d(1e-3, 4e-2).asDiagonal();
  Eigen::Matrix<double, 1, 2> h;
  h << 1, 0;
  const double r = 1e-3, dt = 1e-4;
  const Eigen::MatrixXd care = linsys::SolveCare(
      a.transpose(), h.transpose(), q, Eigen::MatrixXd::Constant(1, 1, r));
  Ekbf<2, 1> f;
  f.Reset(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
  const Eigen::Matrix<double, 1, 1> rk(r / dt), z(0.0);
  for (int k = 0; k < 200000; ++k) {
    f.Predict(a * f.x(), a, q, dt);
    f.Update(z, h * f.x(), h, rk);
  }
  // 20 s is many time constants; the O(dt) gap as above
  EXPECT_LT((f.P() - care).norm(), 2e-3 * care.norm());
}

TEST(Ekbf, ComponentwiseUpdateEqualsTheMatrixUpdate) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 12, 12> l;
    for (int i = 0; i < 144; ++i) l(i) = rng.Uniform(-1, 1);
    const Mat12 p = l * l.transpose() + 0.1 * Mat12::Identity();
    Vec12 x, z, r;
    for (int i = 0; i < 12; ++i) {
      x[i] = rng.Uniform(-1, 1);
      z[i] = rng.Uniform(-1, 1);
      r[i] = rng.Uniform(1e-4, 1.0);
    }
    Ekbf<12, 12> a, b;
    a.Reset(x, p);
    b.Reset(x, p);
    a.Update(z, x, Mat12::Identity(), Mat12(r.asDiagonal()));
    b.UpdateIdentityDiagonal(z, r);
    EXPECT_LT((a.x() - b.x()).norm(), 1e-9);
    EXPECT_LT((a.P() - b.P()).norm(), 1e-9 * p.norm());
  }
}

TEST(CoupledModel, JacobianMatchesFiniteDifferences) {
  CoupledModel m;
  m.mass_kg = 9.0;
  m.inertia_kg_m2 = {11.3, 11.9, 22.6};
  m.rotor_inertia_kg_m2 = 4 * 3.35e-5;
  Rng rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    Vec12 x;
    for (int i = 0; i < 12; ++i) x[i] = rng.Uniform(-0.8, 0.8);
    const Vec4 u(rng.Uniform(50, 150), rng.Uniform(-5, 5), rng.Uniform(-5, 5),
                 rng.Uniform(-1, 1));
    const double om = rng.Uniform(-300, 300);
    const Mat12 f = m.Jacobian(x, u, om);
    for (int j = 0; j < 12; ++j) {
      const double h = 1e-6;
      Vec12 xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const Vec12 col =
          (m.Derivative(xp, u, om) - m.Derivative(xm, u, om)) / (2 * h);
      // central differences: O(h^2) truncation, ~1e-9 rounding
      EXPECT_LT((col - f.col(j)).norm(), 1e-6) << j;
    }
    Mat12 p;
    for (int i = 0; i < 144; ++i) p(i) = rng.Uniform(-1, 1);
    EXPECT_LT((m.JacobianTimes(x, u, om, p) - f * p).norm(), 1e-12 * p.norm());
  }
}

}  // namespace
}  // namespace pg::payload
