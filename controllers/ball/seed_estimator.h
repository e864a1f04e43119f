// Seed 004's trajectory predictor, the baseline: quadratic polynomials
// x(t), y(t), z(t) fitted (least squares) to the last `window` observations
// give the state at the last observation time t_p (p(t_p) and
// v(t_p) = 2 a t_p + b), which forward Euler integrates under the drag-only
// model  dv/dt = -K_m |v| v - g  (no spin) with step T_s.
#ifndef PG_CONTROLLERS_BALL_SEED_ESTIMATOR_H_
#define PG_CONTROLLERS_BALL_SEED_ESTIMATOR_H_

#include <optional>
#include <vector>

#include "controllers/ball/ball_flight.h"
#include "controllers/ball/ball_observation.h"

namespace pg {

struct SeedEstimatorOptions {
  int window = 10;                // last data points fitted (seed: 10)
  double drag_constant = 0.1351;  // K_m, 1/m (C_D = 0.45 for our ball)
  double gravity = 9.81;          // m/s^2, along -z
  double step = 0.001;            // T_s, s
  double max_horizon = 3.0;       // s, give up on a plane not reached by then
};

// State at the last observation from the polynomial fits; nullopt with
// fewer than 3 observations.
std::optional<BallState> SeedInitialState(
    const std::vector<BallObservation>& obs,
    const SeedEstimatorOptions& o = {});

// Forward-Euler prediction from the observations (time order) to `target`.
BallPrediction SeedPredict(const std::vector<BallObservation>& obs,
                           const PredictionTarget& target,
                           const SeedEstimatorOptions& o = {});

}  // namespace pg

#endif  // PG_CONTROLLERS_BALL_SEED_ESTIMATOR_H_
