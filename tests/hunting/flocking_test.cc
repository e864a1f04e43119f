#include "controllers/hunting/flocking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/sim/error.h"

namespace pg::hunt {
namespace {

TEST(Flocking, BumpFunction) {
  const double h = 0.2;
  for (double z : {0.0, 0.05, 0.1, 0.19999}) EXPECT_EQ(Bump(z, h), 1.0);
  EXPECT_EQ(Bump(h, h), 1.0);  // cos(0): continuous at h
  EXPECT_NEAR(Bump(1.0, h), 0.0, 1e-16);
  EXPECT_EQ(Bump(1.01, h), 0.0);
  EXPECT_EQ(Bump(-0.1, h), 0.0);
  EXPECT_NEAR(Bump(0.6, h), 0.5, 1e-15);  // midpoint of the decay
  // monotone decay on [h, 1]; C1: one-sided slopes at h and 1 vanish
  double prev = 1.0;
  for (double z = h; z <= 1.0; z += 0.01) {
    EXPECT_LE(Bump(z, h), prev + 1e-15);
    prev = Bump(z, h);
  }
  const double e = 1e-6;
  // slope ~ pi^2 e / (4 (1 - h)^2) ~ 4e-6 over a step e: ratio ~ 1e-5
  EXPECT_LT(std::abs(Bump(h + e, h) - 1.0) / e, 1e-4);
  EXPECT_LT(std::abs(Bump(1.0 - e, h)) / e, 1e-4);
}

TEST(Flocking, SigmaNormAndItsGradient) {
  const double eps = 0.1;
  EXPECT_EQ(SigmaNorm(Eigen::Vector3d::Zero(), eps), 0.0);
  const Eigen::Vector3d z(0.3, -0.7, 1.1);
  // (sqrt(1 + eps |z|^2) - 1) / eps
  EXPECT_NEAR(SigmaNorm(z, eps),
              (std::sqrt(1 + eps * z.squaredNorm()) - 1) / eps, 1e-15);
  // gradient = sigma_eps(z), checked by central differences: truncation
  // O(h^2 |f'''|) ~ 1e-12 and rounding eps_mach / h ~ 1e-10 for h = 1e-6
  const double hh = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = hh;
    const double num =
        (SigmaNorm(z + d, eps) - SigmaNorm(z - d, eps)) / (2 * hh);
    EXPECT_NEAR(num, SigmaGrad(z, eps)[k], 1e-9);
  }
  // the gradient is bounded by 1/sqrt(eps) (the reason for the sigma-norm)
  EXPECT_LT(SigmaGrad(Eigen::Vector3d(1e6, 0, 0), eps).norm(),
            1 / std::sqrt(eps));
}

TEST(Flocking, ActionFunctions) {
  const double d_beta = SigmaNorm(0.4, 0.1), h = 0.9;
  for (double z = 0.0; z < d_beta; z += d_beta / 50)
    EXPECT_LT(PhiBeta(z, d_beta, h), 0.0);
  EXPECT_NEAR(PhiBeta(d_beta, d_beta, h), 0.0, 1e-15);
  for (double z : {1.0001 * d_beta, 2 * d_beta, 10.0})
    EXPECT_EQ(PhiBeta(z, d_beta, h), 0.0);
  // stronger repulsion closer in: phi_beta increases on [0, d_beta]
  for (double z = 0.0; z + 0.01 < d_beta; z += 0.01) {
    EXPECT_LE(PhiBeta(z, d_beta, h), PhiBeta(z + 0.01, d_beta, h) + 1e-15);
  }
  // phi_alpha: the uneven sigmoid vanishes at 0, so the pair force is zero at
  // the lattice distance d_alpha, repulsive below, attractive to r_alpha
  const double a = 5, b = 5.5, da = 1.0, ra = 1.2 * da;
  EXPECT_NEAR(PhiSigmoid(0.0, a, b), 0.0, 1e-14);
  EXPECT_NEAR(PhiAlpha(da, da, ra, 0.2, a, b), 0.0, 1e-14);
  EXPECT_LT(PhiAlpha(0.5 * da, da, ra, 0.2, a, b), 0.0);
  EXPECT_GT(PhiAlpha(1.1 * da, da, ra, 0.2, a, b), 0.0);
  EXPECT_EQ(PhiAlpha(1.3 * da, da, ra, 0.2, a, b), 0.0);
}

TEST(Flocking, CorrectionPushesApartAndMatchesVelocities) {
  FlockingParams p;
  p.max_accel = 0.0;
  // two hunters 0.2 m apart along x, closing at 0.2 m/s
  const std::vector<Eigen::Vector3d> q{{0, 0, 1}, {0.2, 0, 1}};
  const std::vector<Eigen::Vector3d> v{{0.1, 0, 0}, {-0.1, 0, 0}};
  const auto u = FlockingCorrection(q, v, p);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_LT(u[0].x(), 0.0);  // away from the other one
  EXPECT_GT(u[1].x(), 0.0);
  EXPECT_LT((u[0] + u[1]).norm(), 1e-15);  // equal and opposite
  EXPECT_NEAR(u[0].y(), 0.0, 1e-15);
  // value: c1 phi_beta(z) n + c2 b (v1 - v0)
  const double z = SigmaNorm(0.2, p.eps), db = SigmaNorm(p.d, p.eps);
  const double n = SigmaGrad(Eigen::Vector3d(0.2, 0, 0), p.eps).x();
  EXPECT_NEAR(u[0].x(),
              p.c1 * PhiBeta(z, db, p.h) * n + p.c2 * Bump(z / db, p.h) * -0.2,
              1e-14);
  // beyond d' nothing acts
  const auto far = FlockingCorrection({{0, 0, 1}, {0.41, 0, 1}}, v, p);
  EXPECT_EQ(far[0], Eigen::Vector3d::Zero());
  // clamp
  p.max_accel = 0.1;
  EXPECT_NEAR(FlockingCorrection(q, v, p)[0].norm(), 0.1, 1e-15);
  EXPECT_THROW(FlockingCorrection(q, {v[0]}, p), pg::Error);
}

TEST(Flocking, VerticalScaleReachesFurtherAlongZ) {
  // stacked 0.6 m apart: outside a 0.4 m sphere, inside a z_scale 2 ellipsoid
  FlockingParams p;
  const std::vector<Eigen::Vector3d> q{{0, 0, 1.6}, {0, 0, 1.0}};
  const std::vector<Eigen::Vector3d> v(2, Eigen::Vector3d::Zero());
  EXPECT_EQ(FlockingCorrection(q, v, p)[0], Eigen::Vector3d::Zero());
  p.z_scale = 2.0;
  const auto u = FlockingCorrection(q, v, p);
  EXPECT_GT(u[0].z(), 0.0);  // the upper one is pushed up
  EXPECT_LT(u[1].z(), 0.0);
}

// two agents flying head-on under the correction alone (double integrator,
// 100 Hz) never come closer than a fraction of d'
TEST(Flocking, HeadOnAgentsDoNotCollide) {
  FlockingParams p;
  std::vector<Eigen::Vector3d> q{{-1, 0.01, 1}, {1, -0.01, 1}};
  std::vector<Eigen::Vector3d> v{{0.5, 0, 0}, {-0.5, 0, 0}};
  double dmin = 1e9;
  for (int k = 0; k < 600; ++k) {
    const auto u = FlockingCorrection(q, v, p);
    for (int i = 0; i < 2; ++i) {
      v[i] += 0.01 * u[i];
      q[i] += 0.01 * v[i];
    }
    dmin = std::min(dmin, (q[0] - q[1]).norm());
  }
  EXPECT_GT(dmin, 0.15);  // a Crazyflie spans 0.092 m rotor to rotor
}

}  // namespace
}  // namespace pg::hunt
