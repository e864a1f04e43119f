// Second-order sliding mode control, eqs. (18)-(30), on the nominal model
// (eq. (1) with the controller's own mass and inertia, the true state, no
// noise or wind): in the reaching phase S follows the reaching law's
// closed form, and from the seed's initial attitude all six sliding
// variables go to zero.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/payload/coupled_model.h"
#include "controllers/payload/frame_law.h"
#include "experiments/payload/scenario.h"

namespace pg::payload {
namespace {

CoupledModel Nominal() {
  const CoupledBody b = MakeCoupledBody(QuadParams{}, FrameParams{}, 1.8);
  return CoupledModel::From(b, 4);
}

// one RK4 step of eq. (1) with the input held
Vec12 Rk4(const CoupledModel& m, const Vec12& x, const Vec4& u, double dt) {
  const Vec12 k1 = m.Derivative(x, u, 0);
  const Vec12 k2 = m.Derivative(x + 0.5 * dt * k1, u, 0);
  const Vec12 k3 = m.Derivative(x + 0.5 * dt * k2, u, 0);
  const Vec12 k4 = m.Derivative(x + dt * k3, u, 0);
  return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(Sosmc, YawReachingPhaseFollowsTheReachingLaw) {
  // level hover on the target with a yaw error: the translational and
  // roll/pitch channels stay at rest, S_psi obeys dS/dt = kappa - Y S
  // (S < 0, sign switching), S(t) = k/Y + (S0 - k/Y) exp(-Y t)
  const CoupledModel m = Nominal();
  SosmcGains g = FlyingGains();
  g.switching = "sign";
  auto law = MakeSosmc(m, g, LawLimits{});
  Vec12 x = Vec12::Zero();
  x[kZ] = 2;
  x[kPsi] = 0.5;
  Reference r;
  r.pos = {0, 0, 2};
  const double dt = 1e-4, k = g.kappa[5], y = g.upsilon[5];
  const double s0 = -g.alpha1[5] * 0.5;
  double worst = 0, t = 0;
  for (int i = 0; i < 2000; ++i, t += dt) {
    const LawOutput o = law->Compute(x, r, dt, 0);
    const double expect = k / y + (s0 - k / y) * std::exp(-y * t);
    if (expect < -0.05) worst = std::max(worst, std::abs(o.s[5] - expect));
    x = Rk4(m, x, o.wrench, dt);
  }
  // zero-order hold of the input over 0.1 ms: O(dt |dS/dt|) ~ 1e-3
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(x[kPhi], 0, 1e-12);
  EXPECT_NEAR(x[kX], 0, 1e-12);
}

TEST(Sosmc, SlidingVariablesGoToZeroFromTheSeedsInitialAttitude) {
  const CoupledModel m = Nominal();
  auto law = MakeSosmc(m, FlyingGains(), LawLimits{});
  Vec12 x = Vec12::Zero();
  x[kPhi] = 0.3;
  x[kTheta] = 0.5;
  x[kPsi] = 0.6;
  x[kX] = 1.25;
  x[kY] = 1.25;
  Reference r;
  r.pos = {2, 2, 2};
  const double dt = 1e-4;
  LawOutput o;
  double v_at_10 = 0;
  for (int i = 0; i < 400000; ++i) {
    o = law->Compute(x, r, dt, 0);
    x = Rk4(m, x, o.wrench, dt);
    if (i == 200000) {
      for (double s : o.s) v_at_10 += 0.5 * s * s;
    }
  }
  double v = 0;
  for (double s : o.s) {
    EXPECT_LT(std::abs(s), 1e-4);
    v += 0.5 * s * s;
  }
  EXPECT_LT(v, v_at_10);
  EXPECT_NEAR(x[kX], 2, 1e-4);
  EXPECT_NEAR(x[kY], 2, 1e-4);
  EXPECT_NEAR(x[kZ], 2, 1e-4);
}

TEST(Sosmc, TableTwoRollPairDivergesInTheCascade) {
  // the reason FlyingGains() gives roll pitch's pair: with Table 2's roll
  // pair (error time constant alpha2/alpha1 = 1.7 s, slower than the y
  // loop's 0.76 s) the same start leaves the nominal model's y unbounded
  const CoupledModel m = Nominal();
  SosmcGains g = FlyingGains();
  const SosmcGains table2;
  g.alpha1[3] = table2.alpha1[3];
  g.alpha2[3] = table2.alpha2[3];
  g.upsilon[3] = table2.upsilon[3];
  g.kappa[3] = table2.kappa[3];
  auto law = MakeSosmc(m, g, LawLimits{});
  Vec12 x = Vec12::Zero();
  x[kPhi] = 0.3;
  x[kTheta] = 0.5;
  x[kPsi] = 0.6;
  x[kX] = 1.25;
  x[kY] = 1.25;
  Reference r;
  r.pos = {2, 2, 2};
  double worst_y = 0;
  for (int i = 0; i < 200000; ++i) {
    const LawOutput o = law->Compute(x, r, 1e-4, 0);
    x = Rk4(m, x, o.wrench, 1e-4);
    worst_y = std::max(worst_y, std::abs(x[kY] - 2));
  }
  EXPECT_GT(worst_y, 5.0);
}

}  // namespace
}  // namespace pg::payload
