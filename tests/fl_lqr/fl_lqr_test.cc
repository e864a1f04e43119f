#include "controllers/fl_lqr/fl_lqr.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "controllers/fl_lqr/closed_loop.h"
#include "src/sim/error.h"

namespace pg::fl_lqr {
namespace {

TEST(FlLqrTest, SeedGainIs0803) {
  // Q = 6, R = 1, epsilon = 0.006: K = sqrt((0.02/0.006)^2 + 6) - 0.02/0.006
  // = 0.803225, the seed's 0.803 to its three digits.
  const FlLqrParams p;
  EXPECT_NEAR(EpsilonLqrGain(p), 0.803, 5e-4);
  EXPECT_NEAR(EpsilonLqrGain(p), 0.803225, 1e-6);
}

TEST(FlLqrTest, RiccatiMatchesClosedFormOffTheDefaults) {
  for (double eps : {0.001, 0.006, 0.05, 0.5}) {
    for (double q : {0.0, 0.1, 6.0, 100.0}) {
      for (double r : {0.2, 1.0, 6.0}) {
        FlLqrParams p;
        p.epsilon = eps;
        p.q = q;
        p.r = r;
        const double k = EpsilonLqrGainClosedForm(p);
        // CARE residual ~1e-16 relative; K is a difference of two numbers
        // ~alpha/epsilon (up to 20), so absolute 1e-10 is rounding
        EXPECT_NEAR(EpsilonLqrGain(p), k, 1e-10) << eps << " " << q << " " << r;
      }
    }
  }
  FlLqrParams bad;
  bad.epsilon = 0.0;
  EXPECT_THROW(EpsilonLqrGain(bad), pg::Error);
}

// RK4 at 1 ms on the continuous law: the outputs' error relative to
// e(0) exp(-lambda t) is ~t lambda (lambda dt)^4 / 120 < 1e-10 for
// lambda < 10, so 1e-8 (relative to |e(0)|) is rounding plus margin.
TEST(FlLqrTest, OutputsFollowTheDesignedErrorDynamics) {
  const SeedQuadParams plant;
  const State x0 = SeedInitialState();
  for (double eps : {0.003, 0.006, 0.02}) {
    for (bool lqr : {true, false}) {
      FlLqrParams p;
      p.epsilon = eps;
      p.use_lqr = lqr;
      FlLqrController law(plant, p);
      const double lambda = ErrorDecayRate(p);
      ClosedLoopOptions o;
      o.control_every = 0;
      o.duration = 3.0;
      const Trajectory tr = SimulateClosedLoop(plant, law, x0, o);
      ASSERT_TRUE(tr.finite);
      const Output h0 = Outputs(x0);
      for (std::size_t n = 0; n < tr.t.size(); n += 100) {
        const Output h = Outputs(tr.x[n]);
        for (int i = 0; i < 4; ++i) {
          EXPECT_NEAR(h[i], h0[i] * std::exp(-lambda * tr.t[n]),
                      1e-8 * std::abs(h0[i]))
              << "eps " << eps << " lqr " << lqr << " h" << i + 1;
        }
      }
      EXPECT_EQ(law.delta_clamped(), 0);
    }
  }
}

TEST(FlLqrTest, SeedDisturbancesNeverReachTheOutputs) {
  // theta_1, theta_2 act on z and dz, on which neither h nor u depend
  // (phi_xi = 0): the outputs are bit-identical with and without them.
  SeedQuadParams quiet, loud;
  quiet.disturbance_amplitude = 0.0;
  loud.disturbance_amplitude = 1.0;
  FlLqrController a(quiet, {}), b(quiet, {});
  ClosedLoopOptions o;
  o.duration = 5.0;
  const Trajectory ta = SimulateClosedLoop(quiet, a, SeedInitialState(), o);
  const Trajectory tb = SimulateClosedLoop(loud, b, SeedInitialState(), o);
  ASSERT_EQ(ta.t.size(), tb.t.size());
  for (std::size_t n = 0; n < ta.t.size(); ++n) {
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(Outputs(ta.x[n])[i]),
                std::bit_cast<std::uint64_t>(Outputs(tb.x[n])[i]));
    }
  }
  // while z does feel them: int_0^5 int sin = 5 - sin 5 = 5.96 m extra
  // from theta_2 plus 1 - cos 5 = 0.72 m from theta_1
  EXPECT_NEAR(tb.x.back()[6] - ta.x.back()[6],
              5 - std::sin(5.0) + 1 - std::cos(5.0), 1e-9);
}

TEST(FlLqrTest, ZeroDynamicsDecayAsTheSeedsLyapunovFunctionSays) {
  // The seed's internal coordinates eta = (x9, x1, x3, x5) obey
  // d eta/dt = -eta + e with e = e(0) exp(-lambda t), so
  // eta(t) = eta0 e^-t + e0 (e^-t - e^-lambda t) / (lambda - 1);
  // with e(0) = 0, V_non = |eta|^2 = V(0) e^-2t (eq. 202 with alpha_x = 1/4).
  const SeedQuadParams plant;
  const FlLqrParams p;
  const double lambda = ErrorDecayRate(p);
  State on_manifold = SeedInitialState();
  for (int i : {0, 2, 4}) on_manifold[i + 1] = -on_manifold[i];
  on_manifold[9] = -on_manifold[8];
  for (const State& x0 : {SeedInitialState(), on_manifold}) {
    FlLqrController law(plant, p);
    ClosedLoopOptions o;
    o.control_every = 0;
    o.duration = 8.0;
    const Trajectory tr = SimulateClosedLoop(plant, law, x0, o);
    const int eta[4] = {8, 0, 2, 4};
    const Output e0 = Outputs(x0);
    const int channel[4] = {0, 1, 2, 3};
    for (std::size_t n = 0; n < tr.t.size(); n += 250) {
      const double t = tr.t[n];
      for (int k = 0; k < 4; ++k) {
        const double expect = x0[eta[k]] * std::exp(-t) +
                              e0[channel[k]] *
                                  (std::exp(-t) - std::exp(-lambda * t)) /
                                  (lambda - 1);
        EXPECT_NEAR(tr.x[n][eta[k]], expect, 1e-8) << "t " << t << " k " << k;
      }
    }
  }
}

TEST(FlLqrTest, AltitudeIsLeftUncontrolledAndTheThrustTendsToAConstant) {
  // Finding: u1 serves the x-output alone. As t grows the numerator of u1
  // (-x10 - lambda h1 -> C9 e^-t) and Delta_1 (-> sin x3 -> C3 e^-t) vanish
  // together, so u1 -> -C9 / (k C3) with C9 = x9(0) + h1(0)/(lambda - 1)
  // and C3 = x3(0) + h3(0)/(lambda - 1): 0.169 N against the 17.6 N of
  // hover, and the vehicle falls at ~9.7 m/s^2.
  const SeedQuadParams plant;
  const FlLqrParams p;
  const double lambda = ErrorDecayRate(p);
  const State x0 = SeedInitialState();
  const double c9 = x0[8] + Outputs(x0)[0] / (lambda - 1);
  const double c3 = x0[2] + Outputs(x0)[2] / (lambda - 1);
  const double u1_limit = -c9 / (plant.thrust_gain * c3);
  FlLqrController law(plant, p);
  ClosedLoopOptions o;
  o.duration = 12.0;
  o.control_every = 0;  // continuous law (a 1 ms hold shifts u1 by ~3e-3)
  const Trajectory tr = SimulateClosedLoop(plant, law, x0, o);
  // the x1 x5 part of Delta_1 and the slower modes fade as e^-t: 6e-6 at 12 s
  EXPECT_NEAR(tr.u.back()[0], u1_limit, 1e-3 * u1_limit);
  EXPECT_NEAR(u1_limit, 0.169, 1e-3);
  const double accel = plant.gravity - plant.thrust_gain * u1_limit;
  EXPECT_GT(accel, 9.7);
  EXPECT_GT(tr.x.back()[7], 0.9 * accel * 12.0);  // falling, > 100 m/s
}

TEST(FlLqrTest, DisturbanceOnAnOutputShrinksWithEpsilon) {
  // The seed's theta never reaches h (test above), so to measure almost
  // disturbance decoupling we put theta = sin t on the roll acceleration
  // (q = e2): de2/dt = -lambda e2 + sin t, whose steady amplitude is
  // 1 / sqrt(lambda^2 + 1) with lambda = 0.02/epsilon + K(epsilon) -> the
  // effect falls roughly in proportion to epsilon.
  SeedQuadParams plant;
  plant.q = Eigen::Matrix<double, 12, 2>::Zero();
  plant.q(1, 0) = 1.0;
  double last = 1e9;
  for (double eps : {0.1, 0.03, 0.01, 0.006, 0.003}) {
    FlLqrParams p;
    p.epsilon = eps;
    FlLqrController law(plant, p);
    ClosedLoopOptions o;
    o.duration = 30.0;
    o.control_every = 0;
    const Trajectory tr = SimulateClosedLoop(plant, law, SeedInitialState(), o);
    double peak = 0.0;
    for (std::size_t n = 0; n < tr.t.size(); ++n) {
      if (tr.t[n] >= 20.0) peak = std::max(peak, std::abs(Outputs(tr.x[n])[1]));
    }
    const double lambda = ErrorDecayRate(p);
    // sampled at 1 ms the peak is missed by at most 1 - cos(0.5 ms) ~ 1e-7
    EXPECT_NEAR(peak, 1 / std::sqrt(lambda * lambda + 1), 1e-4 * peak) << eps;
    EXPECT_LT(peak, last);
    last = peak;
  }
}

}  // namespace
}  // namespace pg::fl_lqr
