// Our trajectory estimator: a Ceres fit of the flight model (initial
// position and velocity at the last observation, drag coefficient, and the
// spin components that the measurements can see) to all observations of
// the flight so far, one residual block per observation, a robust (Huber)
// loss, optional Gaussian priors, and the parameter covariance; the fitted
// model is then integrated (RK4) to a given time or plane, with the
// covariance propagated to the predicted point.
//
// World frame (z up), metres, seconds; spin in rad/s (world).
#ifndef PG_CONTROLLERS_BALL_FLIGHT_FIT_H_
#define PG_CONTROLLERS_BALL_FLIGHT_FIT_H_

#include <array>
#include <vector>

#include "controllers/ball/ball_flight.h"
#include "controllers/ball/ball_observation.h"

namespace pg {

struct FlightFitOptions {
  // mass, gravity, air density, radius, C_L (Magnus gain), and the start
  // values of C_D and spin
  BallFlightModel model;
  bool fit_drag = true;
  // spin components to estimate; (false, true, false) for a flight in a
  // vertical x-z plane: only spin about y bends the path within it
  std::array<bool, 3> fit_spin{false, true, false};
  double drag_prior_sigma = 0;  // 0: no prior; else around model's C_D
  double spin_prior_sigma = 0;  // rad/s; 0: no prior; else around model.spin
  double huber_sigmas = 3.0;    // Huber loss scale in sigmas; 0: squares
  double max_step = 0.005;      // s, RK4 step inside the fit
  int max_iterations = 30;
  bool covariance = true;
};

struct FlightFitResult {
  bool ok = false;
  int iterations = 0;
  int observations = 0;
  double t_ref = 0;             // s, the last observation's time
  std::array<double, 3> pos{};  // m, at t_ref
  std::array<double, 3> vel{};  // m/s, at t_ref
  double drag_coefficient = 0;
  std::array<double, 3> spin{};  // rad/s
  // covariance of [pos vel C_D spin], row-major 10x10 (zero for parameters
  // held fixed; NaN if it could not be computed)
  std::array<double, 100> cov{};
  bool covariance_ok = false;
  double rms = 0;  // RMS of the normalised residuals (about 1 if sigmas fit)

  BallFlightModel Model(const FlightFitOptions& o) const;
  BallState State() const;
  double Stddev(int i) const;
};

// Fits the observations (at least 4, any order). `warm` (a previous fit of
// the same flight) supplies the start values, else a quadratic fit does.
FlightFitResult FitFlight(const std::vector<BallObservation>& obs,
                          const FlightFitOptions& o,
                          const FlightFitResult* warm = nullptr);

// Integrates the fitted flight to `target`; `step` is the RK4 step (s).
BallPrediction PredictFlight(const FlightFitResult& fit,
                             const FlightFitOptions& o,
                             const PredictionTarget& target,
                             double step = 0.002, double max_horizon = 3.0);

}  // namespace pg

#endif  // PG_CONTROLLERS_BALL_FLIGHT_FIT_H_
