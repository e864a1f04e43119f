// The quasi-LPV model of seed 004 against MuJoCo's own dynamics of our arm.
#include "controllers/arm/lpv_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "controllers/arm/dynamics.h"
#include "src/sim/random.h"
#include "tests/arm/arm_test_util.h"

namespace pg::arm {
namespace {

using test::kDeg;

// MuJoCo's p'' = T q'' with q'' = M^-1 (tau - bias - damping qd), the wrist
// (q4..q6) locked: its rows and columns are left out, qd4..6 = 0.
Vector6 MujocoDerivative(ArmDynamics* dyn, const ArmVector& q,
                         const ArmVector& qd, const Eigen::Vector3d& u) {
  ArmMatrix mass;
  ArmVector bias;
  dyn->Evaluate(q, qd, &mass, &bias);
  const Eigen::Vector3d f =
      u - bias.head<3>() - dyn->DampingTorque(qd).head<3>();
  const Eigen::Vector3d qdd = mass.topLeftCorner<3, 3>().ldlt().solve(f);
  Vector6 x;
  x << qd[0], qd[1], qd[1] + qd[2], qdd[0], qdd[1], qdd[1] + qdd[2];
  return x;
}

TEST(LpvModel, IdentificationIsExactOnTheSeedsBasis) {
  auto model = test::ArmScene();
  const LpvArmConstants b =
      IdentifyLpvConstants(model.get(), Eigen::Vector3d::Zero());
  // the basis (cos^2, sin sin, cos(q2 - q3~), sin) is exact for our arm's
  // links (centres of mass on the link axes): residuals are round-off
  EXPECT_LT(b.mass_residual, 1e-12);
  EXPECT_LT(b.gravity_residual, 1e-10);
  // physics: the yaw cross term and the M23 cosine share one constant,
  // b3 = 2 sum m l23 lc (docs/LPV.md), and upright is unstable
  EXPECT_NEAR(b.a23, b.b3 / 2, 1e-12);
  EXPECT_GT(b.g2, 0);
  EXPECT_GT(b.g3, 0);
  // M23's constant is minus j3's armature plus the forearm's own inertia
  EXPECT_GT(b.m22, b.m33);
}

TEST(LpvModel, EqualsMujocoDynamicsAtRandomStates) {
  auto model = test::ArmScene();
  ArmDynamics dyn(model.get());
  const LpvArmConstants b =
      IdentifyLpvConstants(model.get(), Eigen::Vector3d::Zero());
  const ArmModel& arm = dyn.arm();
  Rng rng(7);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    ArmVector q = ArmVector::Zero(), qd = ArmVector::Zero();
    for (int i = 0; i < 3; ++i) {
      q[i] = rng.Uniform(arm.q_min[i], arm.q_max[i]);
      qd[i] = rng.Uniform(-arm.qd_max[i], arm.qd_max[i]);
    }
    const Eigen::Vector3d u(rng.Uniform(-100, 100), rng.Uniform(-150, 150),
                            rng.Uniform(-80, 80));
    const Vector6 ref = MujocoDerivative(&dyn, q, qd, u);
    const Vector6 lpv = LpvDerivative(b, LpvState({q, qd}), u);
    worst = std::max(worst, (lpv - ref).cwiseAbs().maxCoeff() /
                                (1 + ref.cwiseAbs().maxCoeff()));
  }
  // exact model (same rigid bodies), so only round-off of M^-1 with
  // condition ~1e2: 1e-10 relative
  EXPECT_LT(worst, 1e-10);
}

TEST(LpvModel, WristAtTheHittingPoseCostsLittle) {
  // the ping-pong pose turns q4 to ~74 deg: the paddle's unequal inertias
  // turn with it, which the identification at q4 = 0 does not know
  auto model = test::ArmScene();
  ArmDynamics dyn(model.get());
  const LpvArmConstants b =
      IdentifyLpvConstants(model.get(), Eigen::Vector3d::Zero());
  Rng rng(8);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    ArmVector q = ArmVector::Zero(), qd = ArmVector::Zero();
    q[1] = rng.Uniform(-1.5, 1.5);
    q[2] = rng.Uniform(-1.9, 1.9);
    q[3] = 74 * kDeg;
    qd[0] = rng.Uniform(-3, 3);
    const Eigen::Vector3d u(50, 50, 20);
    const Vector6 ref = MujocoDerivative(&dyn, q, qd, u);
    const Vector6 lpv = LpvDerivative(b, LpvState({q, qd}), u);
    worst = std::max(
        worst, (lpv - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
  }
  // paddle inertia difference 1.7e-4 kg m^2 against ~0.5 kg m^2 joint
  // inertias: below 0.1 %
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(worst, 1e-9);  // but not zero: the wrist does enter
}

TEST(LpvModel, ParametersSitInTheSeedsPlaces) {
  LpvArmConstants b;
  b.b5 = 1;
  b.m22 = 2;
  b.m33 = 1;
  b.g2 = 10;
  b.g3 = 5;
  Vector5 rho;
  rho << 0.3, -0.2, 1, 0, 0;
  const Theta th = AffineParameters(b, rho);
  const Matrix6 a = StateMatrix(th);
  // no coupling in M: q2'' = g2 sin(q2)/m22, q3~'' = g3 sin(q3~)/m33
  EXPECT_NEAR(a(4, 1) * 0.3, 10 * std::sin(0.3) / 2, 1e-12);
  EXPECT_NEAR(a(5, 2) * -0.2, 5 * std::sin(-0.2) / 1, 1e-12);
  EXPECT_EQ(a(3, 4), 0.0);
  EXPECT_EQ(a(3, 5), 0.0);
  EXPECT_EQ(InputMatrix(th)(3, 0), 1.0);
  EXPECT_DOUBLE_EQ(InputMatrix(th)(4, 2), -0.5);  // tau3 reacts on q2
}

}  // namespace
}  // namespace pg::arm
