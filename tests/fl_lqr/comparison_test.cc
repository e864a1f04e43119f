#include "controllers/fl_lqr/comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/fl_lqr/tuning.h"
#include "src/opt/pso.h"

namespace pg::fl_lqr {
namespace {

TEST(ComparisonTest, MetricsOfAnExponentialInClosedForm) {
  // h1 = a e^-lambda t (x9 only), u = (c, 0, 0, 0): ISE = a^2 (1 -
  // e^-2 lambda T) / (2 lambda), effort = c^2 T, 2 % band at ln(50)/lambda.
  const double a = 0.4, lambda = 2.0, c = 3.0, dt = 1e-3, horizon = 5.0;
  Trajectory tr;
  for (int n = 0; n <= 5000; ++n) {
    State x = State::Zero();
    x[8] = a * std::exp(-lambda * n * dt);
    tr.t.push_back(n * dt);
    tr.x.push_back(x);
    tr.u.push_back(Input(c, 0, 0, 0));
  }
  const TrackingMetrics m = ComputeTrackingMetrics(tr);
  // trapezoid error ~ dt^2 lambda^2 / 12 relative
  EXPECT_NEAR(m.ise,
              a * a * (1 - std::exp(-2 * lambda * horizon)) / (2 * lambda),
              1e-6);
  EXPECT_NEAR(m.effort, c * c * horizon, 1e-9);
  EXPECT_NEAR(m.convergence_time_s, std::log(50.0) / lambda, dt);
  EXPECT_DOUBLE_EQ(m.peak_error, a);
  EXPECT_DOUBLE_EQ(m.overshoot, 0.0);
  EXPECT_DOUBLE_EQ(m.peak_input[0], c);
}

TEST(ComparisonTest, SeedTwoStateExampleOnlyTracksWithTheStableSign) {
  // printed sign: s^2 - 11.1 s + 123.5, unstable
  EXPECT_FALSE(SimulateSeedTwoState(+1.0, 20.0).finite);
  // stable sign: e'' + (100/9) e' + (10000/81) e = (100/9) w1 + w1' +
  // x2^3 w2, forcing amplitude <= 1.11 + 0.1 + 0.1 at omega ~1 where the
  // gain is 1/|123.5 - 1 + 11.1 i| = 1/123: |e| < 0.0107 after the transient
  const TwoStateRun r = SimulateSeedTwoState(-1.0, 20.0);
  ASSERT_TRUE(r.finite);
  double worst = 0.0;
  for (std::size_t n = 0; n < r.t.size(); ++n) {
    if (r.t[n] > 5.0)
      worst = std::max(worst, std::abs(r.x1[n] - std::sin(r.t[n])));
  }
  EXPECT_LT(worst, 0.0107);
  EXPECT_GT(worst, 0.005);  // the disturbance is felt: not decoupled
}

TEST(ComparisonTest, TwoStateExampleDecouplesAsEpsilonShrinks) {
  // [51]'s structural criterion fails for (203), yet the eps-scaled law
  // attenuates: the dominant forcing (1/eps) w1 = (0.1/eps) sin t meets the
  // gain ~eps^2 at omega = 1, so |y - sin t| ~ 0.1 eps (1 + O(eps)).
  for (double eps : {0.09, 0.03, 0.01}) {
    const TwoStateRun r = SimulateSeedTwoState(-1.0, 20.0, 1e-3, eps);
    ASSERT_TRUE(r.finite);
    double worst = 0.0;
    for (std::size_t n = 0; n < r.t.size(); ++n) {
      if (r.t[n] > 5.0) {
        worst = std::max(worst, std::abs(r.x1[n] - std::sin(r.t[n])));
      }
    }
    EXPECT_NEAR(worst / (0.1 * eps), 1.0, 0.15) << eps;
  }
}

TEST(TuningTest, PsoOnTheSeedFitnessGoesToTheSmallestQOverR) {
  // 1/N grows with Q/R, so in the box [1, 6]^2 the optimum is the corner
  // Q = 1, R = 6 where N = 1.99884, the seed's printed N.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    opt::PsoOptions o;
    o.particles = 20;
    o.iterations = 30;
    o.seed = seed;
    const opt::Bounds box{Eigen::Vector2d(1, 1), Eigen::Vector2d(6, 6)};
    const opt::OptResult r =
        opt::MinimisePso(SeedFitnessObjective(FlLqrParams{}), box, o);
    EXPECT_NEAR(r.best_x[0] / r.best_x[1], 1.0 / 6, 1e-3) << seed;
    EXPECT_NEAR(1 / r.best_f, 1.99884, 1e-5) << seed;
  }
}

TEST(TuningTest, PsoOnRolloutsFindsTheSeedsWeights) {
  // The measured response prefers the fastest loop, i.e. the largest Q/R:
  // in the same box the rollout optimum is the opposite corner Q = 6, R = 1,
  // the seed's printed weights (K = 0.803).
  RolloutFitness f;
  f.duration = 3.0;
  opt::PsoOptions o;
  o.particles = 10;
  o.iterations = 10;
  o.workers = 2;
  const opt::Bounds box{Eigen::Vector2d(1, 1), Eigen::Vector2d(6, 6)};
  const opt::OptResult r = opt::MinimisePso(
      RolloutObjective(SeedQuadParams{}, FlLqrParams{}, SeedInitialState(), f),
      box, o);
  EXPECT_NEAR(r.best_x[0], 6.0, 1e-3);
  EXPECT_NEAR(r.best_x[1], 1.0, 1e-3);
}

TEST(TuningTest, RolloutCostIsTheOutputsIntegralWhenInputsAreFree) {
  // rho = 0: sum_i h_i(0)^2 / (2 lambda) (e^-2 lambda 5 ~ 1e-18); the 1 ms
  // hold slows the decay by ~lambda dt / 2 = 0.2 %
  const FlLqrParams p;
  RolloutFitness f;
  f.rho = 0.0;
  const double cost = RolloutCost(SeedQuadParams{}, p, SeedInitialState(), f);
  const double lambda = ErrorDecayRate(p);
  EXPECT_NEAR(cost, Outputs(SeedInitialState()).squaredNorm() / (2 * lambda),
              5e-3 * cost);
}

TEST(TuningTest, RolloutPsoIsBitIdenticalOnOneAndTwoWorkers) {
  RolloutFitness f;
  f.duration = 1.0;
  const opt::Objective cost =
      RolloutObjective(SeedQuadParams{}, FlLqrParams{}, SeedInitialState(), f);
  const opt::Bounds box{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(10, 10)};
  opt::PsoOptions o;
  o.particles = 6;
  o.iterations = 3;
  const opt::OptResult a = opt::MinimisePso(cost, box, o);
  o.workers = 2;
  const opt::OptResult b = opt::MinimisePso(cost, box, o);
  EXPECT_EQ(a.best_f, b.best_f);
  EXPECT_EQ(a.best_x, b.best_x);
}

}  // namespace
}  // namespace pg::fl_lqr
