// A positioning-system model (Lighthouse or motion capture: position fixes
// at a fixed rate with white noise from an explicitly seeded stream) and a
// small per-axis Kalman filter that fuses those fixes with the
// accelerometer, standing in for the firmware's extended Kalman filter.
#ifndef CONTROLLERS_CRAZYFLIE_ESTIMATOR_H_
#define CONTROLLERS_CRAZYFLIE_ESTIMATOR_H_

#include <array>
#include <cstdint>

#include "src/sim/random.h"

namespace pg::cf {

struct PositioningConfig {
  // fix rate [Hz]: Lighthouse base stations sweep at 60 rev/s, the deck
  // computes positions at 120 Hz (seed 002 sec. 2.1)
  double rate_hz = 120.0;
  // per-axis standard deviation of a fix [m]; Taffanel et al. 2021
  // (arXiv:2104.11523) report sub-centimetre Lighthouse precision, 1 mm is
  // this project's default
  double noise_std_m = 0.001;
  bool noise = true;
  std::uint64_t seed = 1;
  // process noise of the filter: accelerometer error [m/s^2, 1 sigma]
  double accel_std = 0.5;
};

// Fixes of a true position at the configured rate.
class PositioningSystem {
 public:
  explicit PositioningSystem(const PositioningConfig& cfg = {});
  // True at the first call at or after each 1/rate_hz instant; then `fix`
  // holds the noisy measurement of `truth` [m, world].
  bool Sample(double t, const std::array<double, 3>& truth,
              std::array<double, 3>& fix);
  void Reset();

 private:
  PositioningConfig cfg_;
  Rng rng_;  // platform-independent stream (src/sim/random.h)
  double next_ = 0.0;
};

// Constant-acceleration Kalman filter per world axis, state (p, v).
class PositionEstimator {
 public:
  explicit PositionEstimator(const PositioningConfig& cfg = {});
  void Reset(const std::array<double, 3>& p, const std::array<double, 3>& v);
  // Propagates by dt [s] with the world-frame acceleration [m/s^2]
  // (specific force rotated to world, gravity removed).
  void Predict(double dt, const std::array<double, 3>& acc_world);
  // Corrects with a position fix [m].
  void Correct(const std::array<double, 3>& fix);
  const std::array<double, 3>& position() const { return p_; }
  const std::array<double, 3>& velocity() const { return v_; }

 private:
  double q_, r_;
  std::array<double, 3> p_{}, v_{};
  // covariance per axis: P00 P01 P11
  std::array<std::array<double, 3>, 3> cov_{};
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_ESTIMATOR_H_
