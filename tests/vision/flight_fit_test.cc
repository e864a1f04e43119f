#include "controllers/ball/flight_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controllers/ball/seed_estimator.h"
#include "tests/vision/flight_truth.h"

namespace pg {
namespace {

constexpr double kPlaneX = 1.37;  // m, where the paddle meets the ball

BallFlightModel TrueModel() {
  BallFlightModel m;
  m.aero.drag_coefficient = 0.5;
  m.spin = {0, -100, 0};  // backspin
  return m;
}

BallState Launch() {
  BallState s;
  s.pos = {-1.5, 0, 1.2};
  s.vel = {3.55, 0, 3.55};
  return s;
}

double Distance(const std::array<double, 3>& a,
                const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

FlightFitOptions StartFromNominal() {
  FlightFitOptions o;  // C_D starts at 0.45, spin at 0
  return o;
}

TEST(FlightFitTest, NoiseFreeFitRecoversDragAndLandingPoint) {
  const auto flight = test::SampleFlight(TrueModel(), Launch(), 165, 1.2);
  const BallState truth = test::CrossingOfX(TrueModel(), Launch(), kPlaneX);
  ASSERT_GT(truth.t, 0.75);
  for (double t_obs : {0.3, 0.7}) {
    const auto obs = test::Observe(flight, t_obs, {1e-3, 1e-3, 1e-3}, nullptr);
    const FlightFitResult fit = FitFlight(obs, StartFromNominal());
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR(fit.drag_coefficient, 0.5, 2e-4) << t_obs;
    EXPECT_NEAR(fit.spin[1], -100.0, 0.5) << t_obs;
    EXPECT_EQ(fit.spin[0], 0.0);  // held: not observable in the plane
    const BallPrediction p = PredictFlight(
        fit, StartFromNominal(), PredictionTarget::AtPlane(0, kPlaneX));
    ASSERT_TRUE(p.ok);
    EXPECT_LT(Distance(p.pos, truth.pos), 1e-4) << t_obs;  // sub-millimetre
    EXPECT_NEAR(p.t, truth.t, 1e-5);
  }
}

TEST(FlightFitTest, SeedEstimatorIsWorseThanTheFit) {
  const auto flight = test::SampleFlight(TrueModel(), Launch(), 165, 1.2);
  const BallState truth = test::CrossingOfX(TrueModel(), Launch(), kPlaneX);
  Rng rng(7);
  for (double t_obs : {0.3, 0.7}) {
    // 0.5 mm: a quarter pixel at 1920x1200 and 2.8 m
    const auto obs = test::Observe(flight, t_obs, {5e-4, 5e-4, 5e-4}, &rng);
    const auto target = PredictionTarget::AtPlane(0, kPlaneX);
    const BallPrediction seed = SeedPredict(obs, target);
    const FlightFitResult fit = FitFlight(obs, StartFromNominal());
    const BallPrediction ours = PredictFlight(fit, StartFromNominal(), target);
    ASSERT_TRUE(seed.ok);
    ASSERT_TRUE(ours.ok);
    const double e_seed = Distance(seed.pos, truth.pos);
    const double e_ours = Distance(ours.pos, truth.pos);
    EXPECT_LT(e_ours, e_seed) << t_obs;
    if (t_obs > 0.5) {
      EXPECT_LT(e_ours, 0.003);
    }
    // with C_D known from earlier flights (a tight prior) 0.3 s suffice
    FlightFitOptions known = StartFromNominal();
    known.model.aero.drag_coefficient = 0.5;
    known.drag_prior_sigma = 0.005;
    const BallPrediction k =
        PredictFlight(FitFlight(obs, known), known, target);
    EXPECT_LT(Distance(k.pos, truth.pos), e_ours + 1e-4) << t_obs;
    EXPECT_LT(Distance(k.pos, truth.pos), 0.02) << t_obs;
    std::printf("t %.1f  seed %.1f mm  ours %.1f mm  ours(C_D known) %.1f mm\n",
                t_obs, 1e3 * e_seed, 1e3 * e_ours,
                1e3 * Distance(k.pos, truth.pos));
    // the propagated covariance covers the error
    const double sigma = std::sqrt(ours.cov[0] + ours.cov[4] + ours.cov[8]);
    EXPECT_LT(e_ours, 4 * sigma + 1e-4) << t_obs;
  }
}

TEST(FlightFitTest, HuberLossRejectsOutliers) {
  const auto flight = test::SampleFlight(TrueModel(), Launch(), 165, 1.2);
  const BallState truth = test::CrossingOfX(TrueModel(), Launch(), kPlaneX);
  Rng rng(11);
  auto obs = test::Observe(flight, 0.7, {1e-3, 1e-3, 1e-3}, &rng);
  // every 10th detection 5 cm off (a distractor mistaken for the ball)
  for (size_t i = 5; i < obs.size(); i += 10) obs[i].pos[2] += 0.05;
  FlightFitOptions robust = StartFromNominal();
  FlightFitOptions plain = robust;
  plain.huber_sigmas = 0;
  const auto target = PredictionTarget::AtPlane(0, kPlaneX);
  const double e_robust = Distance(
      PredictFlight(FitFlight(obs, robust), robust, target).pos, truth.pos);
  const double e_plain = Distance(
      PredictFlight(FitFlight(obs, plain), plain, target).pos, truth.pos);
  EXPECT_LT(e_robust, 0.01);
  EXPECT_LT(e_robust, e_plain);
}

TEST(FlightFitTest, WarmStartGivesTheSameFit) {
  const auto flight = test::SampleFlight(TrueModel(), Launch(), 165, 1.2);
  Rng rng(3);
  const auto early = test::Observe(flight, 0.4, {1e-3, 1e-3, 1e-3}, &rng);
  auto later = early;
  for (const auto& b : test::Observe(flight, 0.5, {1e-3, 1e-3, 1e-3}, &rng)) {
    if (b.t > early.back().t) later.push_back(b);
  }
  const FlightFitResult first = FitFlight(early, StartFromNominal());
  const FlightFitResult warm = FitFlight(later, StartFromNominal(), &first);
  const FlightFitResult cold = FitFlight(later, StartFromNominal());
  EXPECT_NEAR(warm.drag_coefficient, cold.drag_coefficient, 1e-6);
  EXPECT_LT(Distance(warm.pos, cold.pos), 1e-7);
  EXPECT_LE(warm.iterations, cold.iterations);
}

TEST(SeedEstimatorTest, PolynomialGivesTheStateOfAParabola) {
  // drag-free flight is a parabola: the quadratic fit is exact
  std::vector<BallObservation> obs;
  for (int k = 0; k < 10; ++k) {
    const double t = k / 165.0;
    obs.push_back({t, {1 + 2 * t, 0, 1 + 3 * t - 4.905 * t * t}, {}});
  }
  const auto s = SeedInitialState(obs);
  ASSERT_TRUE(s.has_value());
  const double tp = 9 / 165.0;
  EXPECT_NEAR(s->vel[0], 2.0, 1e-9);
  EXPECT_NEAR(s->vel[2], 3 - 9.81 * tp, 1e-9);
  EXPECT_NEAR(s->pos[2], 1 + 3 * tp - 4.905 * tp * tp, 1e-12);
}

}  // namespace
}  // namespace pg
