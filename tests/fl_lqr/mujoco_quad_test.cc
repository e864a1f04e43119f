#include "controllers/fl_lqr/mujoco_quad.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "controllers/fl_lqr/fl_lqr.h"
#include "src/sim/error.h"
#include "src/sim/model.h"
#include "src/sim/random.h"
#include "src/sim/simulation.h"

namespace pg::fl_lqr {
namespace {

ModelPtr Quad() { return LoadModelFile(MjcfPath("fl_quad.xml")); }

State RandomState(Rng& rng) {
  State x;
  for (int i = 0; i < 12; ++i) x[i] = rng.Uniform(-1, 1);
  x[2] = rng.Uniform(-1.2, 1.2);  // |theta| < pi/2: ZYX angles unique
  return x;
}

TEST(MujocoQuadTest, MujocoRefusesTheSeedsInertia) {
  // Jz = 1/4.629 = 0.216 > Jx + Jy = 0.0208: no mass distribution has it
  const std::string xml =
      "<mujoco><worldbody><body><freejoint/><inertial pos='0 0 0' "
      "mass='1.8' diaginertia='0.01 0.0108 0.216'/></body></worldbody>"
      "</mujoco>";
  EXPECT_THROW(LoadModelString(xml, "seed inertia"), pg::Error);
}

TEST(MujocoQuadTest, BodyGivesTheSeedsCoefficientsButYaw) {
  const ModelPtr m = Quad();
  const SeedQuadParams c = CoefficientsOfBody(m.get(), 1);
  const SeedQuadParams seed;
  EXPECT_NEAR(c.roll_gain, seed.roll_gain, 1e-9);
  EXPECT_NEAR(c.pitch_gain, seed.pitch_gain, 5e-3);    // 1/0.0108 = 92.593
  EXPECT_NEAR(c.thrust_gain, seed.thrust_gain, 1e-5);  // 1/1.7986
  EXPECT_NEAR(c.gravity, seed.gravity, 1e-12);
  // Jz = Jx + Jy: yaw gain 1/0.0208 and couplings -1, 1, -0.0385
  EXPECT_NEAR(c.yaw_gain, 1 / 0.0208, 1e-9);
  EXPECT_NEAR(c.roll_coupling, -1.0, 1e-12);
  EXPECT_NEAR(c.pitch_coupling, 1.0, 1e-12);
  EXPECT_NEAR(c.yaw_coupling, -0.0008 / 0.0208, 1e-12);
}

TEST(MujocoQuadTest, StateMapRoundTrips) {
  const ModelPtr m = Quad();
  DataPtr d(mj_makeData(m.get()));
  Rng rng(7);
  for (int k = 0; k < 50; ++k) {
    const State x = k == 0 ? SeedInitialState() : RandomState(rng);
    SetSeedState(m.get(), d.get(), 1, x);
    const State y = SeedStateOf(m.get(), d.get(), 1);
    EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
}

TEST(MujocoQuadTest, AccelerationsMatchTheSeedModel) {
  // MuJoCo's Newton-Euler accelerations equal the seed's rate equations
  // (155, 157, 159) and translational ones (161, 163, 165) at any state, with
  // the body's own coefficients: only the angle kinematics (eq. 144) differ.
  const ModelPtr m = Quad();
  DataPtr d(mj_makeData(m.get()));
  const SeedQuadParams c = [&] {
    SeedQuadParams p = CoefficientsOfBody(m.get(), 1);
    p.disturbance_amplitude = 0.0;
    return p;
  }();
  Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const State x = RandomState(rng);
    const Input u(rng.Uniform(0, 30), rng.Uniform(-1, 1), rng.Uniform(-1, 1),
                  rng.Uniform(-1, 1));
    SetSeedState(m.get(), d.get(), 1, x);
    d->ctrl[0] = u[0];
    d->ctrl[1] = u[1];
    d->ctrl[2] = -u[2];
    d->ctrl[3] = -u[3];
    mj_forward(m.get(), d.get());
    const State f = Derivative(c, 0.0, x, u);
    const double* a = d->qacc;
    // rounding of ~1e2 terms
    EXPECT_NEAR(a[3], f[1], 1e-10) << k;
    EXPECT_NEAR(-a[4], f[3], 1e-10) << k;
    EXPECT_NEAR(-a[5], f[5], 1e-10) << k;
    EXPECT_NEAR(-a[2], f[7], 1e-10) << k;
    EXPECT_NEAR(a[0], f[9], 1e-10) << k;
    EXPECT_NEAR(-a[1], f[11], 1e-10) << k;
  }
}

// Largest |h_mujoco - h_ode| over a run of the FL-LQR designed on the body's
// coefficients, from the seed's initial state with angles scaled by `s`.
double OdeVsMujoco(double s, double duration) {
  const ModelPtr m = Quad();
  SeedQuadParams c = CoefficientsOfBody(m.get(), 1);
  c.disturbance_amplitude = 0.0;
  State x0 = SeedInitialState();
  for (int i : {0, 2, 4}) x0[i] *= s;
  auto law = std::make_shared<FlLqrController>(c, FlLqrParams{});
  ClosedLoopOptions o;
  o.duration = duration;
  FlLqrController ode_law(c, FlLqrParams{});
  const Trajectory ode = SimulateClosedLoop(c, ode_law, x0, o);
  Simulation sim(Quad());
  sim.AddController(std::make_shared<SeedLawController>(law, 1e-3));
  SetSeedState(sim.model(), sim.data(), 1, x0);
  mj_forward(sim.model(), sim.data());
  double worst = 0.0;
  for (std::size_t n = 1; n < ode.t.size(); ++n) {
    sim.Step();
    const State x = SeedStateOf(sim.model(), sim.data(), 1);
    worst =
        std::max(worst, (Outputs(x) - Outputs(ode.x[n])).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(MujocoQuadTest, OdeAndMujocoPartQuadraticallyInTheAngles) {
  // Same coefficients, same sampled law, both RK4 at 1 ms: what differs is
  // eq. (144) (Euler rates = body rates), whose error is a product of an
  // angle and a rate, so the output gap grows as the square of the initial
  // angles: measured 4.3e-8, 4.3e-6, 4.4e-4 at scales 0.001, 0.01, 0.1 and
  // 0.060 at the seed's pi/6, pi/6, pi/4 (3 s runs).
  const double d3 = OdeVsMujoco(0.001, 3.0), d2 = OdeVsMujoco(0.01, 3.0),
               d1 = OdeVsMujoco(0.1, 3.0), seed = OdeVsMujoco(1.0, 3.0);
  EXPECT_LT(d3, 1e-7);
  EXPECT_NEAR(d2 / d3, 100.0, 20.0);
  EXPECT_NEAR(d1 / d2, 100.0, 20.0);
  EXPECT_GT(seed, 0.03);
}

}  // namespace
}  // namespace pg::fl_lqr
