// Measured ball positions and predictions, shared by the trajectory
// estimators (seed_estimator.h, flight_fit.h). World frame (z up), metres,
// seconds of simulated time.
#ifndef PG_CONTROLLERS_BALL_BALL_OBSERVATION_H_
#define PG_CONTROLLERS_BALL_BALL_OBSERVATION_H_

#include <array>
#include <cmath>

namespace pg {

struct BallObservation {
  double t = 0;                                   // s
  std::array<double, 3> pos{};                    // m, world
  std::array<double, 3> sigma{1e-3, 1e-3, 1e-3};  // m, noise per axis
};

// Where a prediction is asked for: a time, or the first crossing of the
// plane {p : p[axis] = value} after the last observation.
struct PredictionTarget {
  enum class Kind { kTime, kPlane };
  Kind kind = Kind::kPlane;
  double time = 0;   // s (kTime)
  int axis = 0;      // 0 x, 1 y, 2 z (kPlane)
  double value = 0;  // m (kPlane)
  static PredictionTarget AtTime(double t) { return {Kind::kTime, t, 0, 0}; }
  static PredictionTarget AtPlane(int axis, double v) {
    return {Kind::kPlane, 0, axis, v};
  }
};

struct BallPrediction {
  bool ok = false;  // false: not enough data, or the plane is not reached
  double t = NAN;   // s, when the ball is there
  std::array<double, 3> pos{NAN, NAN, NAN};  // m
  std::array<double, 3> vel{NAN, NAN, NAN};  // m/s
  // position covariance, m^2, row-major 3x3 (for a plane target: of the
  // crossing point, including the uncertainty of the crossing time); NaN
  // where the estimator gives none
  std::array<double, 9> cov{NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
};

}  // namespace pg

#endif  // PG_CONTROLLERS_BALL_BALL_OBSERVATION_H_
