#include "controllers/hunting/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "src/linsys/attitude_chain.h"
#include "src/linsys/riccati.h"
#include "src/sim/error.h"

namespace pg::hunt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// model state (x, y, vx, vy, phi, theta) -> firmware estimate (legacy pitch)
cf::State ToState(const Eigen::VectorXd& x, double z = 1.0, double vz = 0.0,
                  double yaw = 0.0) {
  cf::State s;
  s.position = {x[0], x[1], z};
  s.velocity = {x[2], x[3], vz};
  s.roll_deg = x[4];
  s.pitch_deg = -x[5];
  s.yaw_deg = yaw;
  return s;
}

TrackerReference Hover(double z = 1.0) {
  TrackerReference r;
  r.state.p = Eigen::Vector3d(0, 0, z);
  return r;
}

// model input (u_phi, u_theta) the tracker commands, back in the seed's signs
Eigen::Vector2d ModelInput(const TrackerCommand& c) {
  return {c.roll_deg, -c.pitch_deg};
}

std::vector<std::complex<double>> Sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return s;
}

TEST(HunterTracker, ClosedLoopPolesAreTheLinsysOnes) {
  for (bool discrete : {true, false}) {
    TrackerParams p;
    p.discrete_gain = discrete;
    HunterTracker tr(p);
    // the feedback map the tracker realises, read column by column from its
    // outputs for small state offsets (inside every clamp, so it is linear)
    Eigen::MatrixXd m(2, 6);
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
      x[j] = 1e-3;
      tr.Reset();
      m.col(j) = ModelInput(tr.Update(ToState(x), Hover())) / 1e-3;
    }
    const linsys::AttitudeChain chain = linsys::ComputeAttitudeChain();
    const Eigen::MatrixXd& k =
        discrete ? chain.lqr_discrete.k : chain.lqr_continuous.k;
    // u = -K x, with the roll/pitch signs undone (exact: a linear map)
    EXPECT_LT((m + k).norm(), 1e-9 * k.norm()) << discrete;
    const auto& sys = chain.six_state_d;
    const Eigen::VectorXcd poles = (sys.a + sys.b * m).eigenvalues();
    const auto got = Sorted(poles);
    const auto want =
        Sorted(discrete ? chain.lqr_discrete.closed_loop_poles
                        : (sys.a - sys.b * k).eigenvalues().eval());
    ASSERT_EQ(got.size(), 6u);
    for (size_t i = 0; i < 6; ++i) {
      // the critically damped design has near-double poles, which move by
      // ~sqrt(perturbation): sqrt(1e-13) ~ 3e-7, hence 1e-6
      EXPECT_LT(std::abs(got[i] - want[i]), 1e-6) << discrete << " " << i;
      EXPECT_LT(std::abs(got[i]), 1.0) << "unstable pole " << i;
    }
    EXPECT_LT(std::abs(Sorted(tr.ClosedLoopPoles())[5] - want[5]), 1e-6);
  }
}

TEST(HunterTracker, SignsFollowTheFirmware) {
  HunterTracker tr;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  x[0] = 0.05;  // 5 cm too far along +x: needs -x acceleration = nose up
  TrackerCommand c = tr.Update(ToState(x), Hover());
  EXPECT_GT(c.pitch_deg, 0.0);
  EXPECT_NEAR(c.roll_deg, 0.0, 1e-12);
  x[0] = 0.0;
  x[1] = 0.05;  // too far along +y (left): needs -y = right side down
  c = tr.Update(ToState(x), Hover());
  EXPECT_GT(c.roll_deg, 0.0);
  EXPECT_NEAR(c.pitch_deg, 0.0, 1e-12);
  // facing +y (yaw 90 deg), a world +x error is a body -y error: left
  // side down (negative roll) moves the drone towards world -x
  x << 0.05, 0, 0, 0, 0, 0;
  c = tr.Update(ToState(x, 1.0, 0.0, 90.0), Hover());
  EXPECT_LT(c.roll_deg, 0.0);
  EXPECT_NEAR(c.pitch_deg, 0.0, 1e-9);
  // commands are clamped
  x << 5.0, 0, 0, 0, 0, 0;
  EXPECT_EQ(tr.Update(ToState(x), Hover()).pitch_deg,
            TrackerParams{}.rp_limit_deg);
}

TEST(HunterTracker, AccelerationFeedForward) {
  HunterTracker tr;
  // on the reference, tilted as the reference acceleration requires: the
  // command is exactly that tilt (steady state of phi' = a (u - phi))
  TrackerReference ref = Hover();
  ref.state.a = Eigen::Vector3d(0.5, -0.3, 0.0);
  const double theta = 0.5 / (9.81 * kDeg), phi = 0.3 / (9.81 * kDeg);
  Eigen::VectorXd x(6);
  x << 0, 0, 0, 0, phi, theta;
  const TrackerCommand c = tr.Update(ToState(x), ref);
  EXPECT_NEAR(c.roll_deg, phi, 1e-12);
  EXPECT_NEAR(c.pitch_deg, -theta, 1e-12);
}

TEST(HunterTracker, TracksAStepOnTheModel) {
  // closed loop on the ZOH model from a 1 m offset in x and -0.5 m in y
  HunterTracker tr;
  const auto& sys = tr.model();
  Eigen::VectorXd x(6);
  x << 1.0, -0.5, 0, 0, 0, 0;
  double max_tilt = 0.0;
  for (int k = 0; k < 1000; ++k) {  // 10 s
    const TrackerCommand c = tr.Update(ToState(x), Hover());
    max_tilt =
        std::max({max_tilt, std::abs(c.roll_deg), std::abs(c.pitch_deg)});
    x = sys.a * x + sys.b * ModelInput(c);
  }
  // critically damped design settles in ~3 s; 1 mm at 10 s leaves margin
  EXPECT_LT(x.head<2>().norm(), 1e-3);
  EXPECT_LE(max_tilt, TrackerParams{}.rp_limit_deg);
}

TEST(HunterTracker, ThrustMapHeightAndYaw) {
  EXPECT_EQ(SeedThrustMap(-1.0, 10000, 60000), 10000);
  EXPECT_EQ(SeedThrustMap(0.0, 10000, 60000), 35000);
  EXPECT_EQ(SeedThrustMap(1.0, 10000, 60000), 60000);
  EXPECT_EQ(SeedThrustMap(3.0, 10000, 60000), 60000);
  // height: z'' = g a_z - 0.5 (a constant push down the integral removes),
  // the idealised plant for which the seed's map is "a_z in g"
  HunterTracker tr;
  double z = 0.0, vz = 0.0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  for (int k = 0; k < 3000; ++k) {  // 30 s
    const TrackerCommand c = tr.Update(ToState(x, z, vz), Hover(1.0));
    EXPECT_GE(c.thrust_pwm, 10000.0);
    EXPECT_LE(c.thrust_pwm, 60000.0);
    const double az = (c.thrust_pwm - 35000.0) / 25000.0;  // map inverse
    vz += 0.01 * (9.81 * az - 0.5);
    z += 0.01 * vz;
  }
  // integral action: no steady error; 1 mm is a small fraction of the
  // 0.13 m the disturbance would leave with kp alone (0.5 / (9.81 * 0.4))
  EXPECT_NEAR(z, 1.0, 1e-3);
  // yaw PD: error wrapped through +-180
  HunterTracker ty;
  TrackerReference ref = Hover();
  ref.yaw_deg = -170.0;
  const TrackerCommand c = ty.Update(ToState(x, 1.0, 0.0, 170.0), ref);
  EXPECT_NEAR(c.yawrate_dps, 2.0 * 20.0, 1e-9);  // +20 deg error, kp 2
  EXPECT_THROW(HunterTracker(TrackerParams{.dt = 0.0}), pg::Error);
}

}  // namespace
}  // namespace pg::hunt
