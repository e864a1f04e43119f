// Ceres pieces of the ball-flight fit (flight_fit.h): the flight model of
// ball_aerodynamics.h written for Jets, a cache that integrates the model
// once per parameter point with forward sensitivities, and one residual
// block per observation that reads that cache.
//
// Parameters, 10 in four blocks, all at the reference time t_ref:
//   position {x, y, z} (m, world), velocity {vx, vy, vz} (m/s, world),
//   drag coefficient {C_D}, spin {wx, wy, wz} (rad/s, world; the Magnus
//   term uses the model's C_L).
// Each residual is (model position - observed) / sigma per axis.
#ifndef PG_CONTROLLERS_BALL_FLIGHT_RESIDUALS_H_
#define PG_CONTROLLERS_BALL_FLIGHT_RESIDUALS_H_

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "controllers/ball/ball_flight.h"
#include "controllers/ball/ball_observation.h"

namespace pg {

constexpr int kFlightParams = 10;

// Constants of  a = -kd C_D |v| v + kl (w x v) + g.
struct FlightConstants {
  double kd = 0;              // rho S / (2 m), 1/m per unit C_D
  double kl = 0;              // rho S C_L r / m, per rad
  std::array<double, 3> g{};  // m/s^2
};
FlightConstants MakeFlightConstants(const BallFlightModel& m);

template <typename T>
void FlightAcceleration(const FlightConstants& c, const T* v, const T& cd,
                        const T* w, T* a) {
  using std::sqrt;
  const T speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const T drag = -c.kd * cd * speed;
  a[0] = drag * v[0] + c.kl * (w[1] * v[2] - w[2] * v[1]) + c.g[0];
  a[1] = drag * v[1] + c.kl * (w[2] * v[0] - w[0] * v[2]) + c.g[1];
  a[2] = drag * v[2] + c.kl * (w[0] * v[1] - w[1] * v[0]) + c.g[2];
}

// One classical RK4 step of length h (may be negative) on (p, v).
template <typename T>
void FlightRk4Step(const FlightConstants& c, const T& cd, const T* w, double h,
                   T* p, T* v) {
  T k1v[3], k2v[3], k3v[3], k4v[3], vt[3];
  FlightAcceleration(c, v, cd, w, k1v);
  for (int i = 0; i < 3; ++i) vt[i] = v[i] + 0.5 * h * k1v[i];
  FlightAcceleration(c, vt, cd, w, k2v);
  T v2[3] = {vt[0], vt[1], vt[2]};
  for (int i = 0; i < 3; ++i) vt[i] = v[i] + 0.5 * h * k2v[i];
  FlightAcceleration(c, vt, cd, w, k3v);
  T v3[3] = {vt[0], vt[1], vt[2]};
  for (int i = 0; i < 3; ++i) vt[i] = v[i] + h * k3v[i];
  FlightAcceleration(c, vt, cd, w, k4v);
  for (int i = 0; i < 3; ++i) {
    // position derivative is v at each stage
    p[i] = p[i] + h / 6.0 * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + vt[i]);
    v[i] = v[i] + h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
  }
}

// Positions at `times` and their derivatives with respect to the 10
// parameters at t_ref, from one Jet integration per new parameter point
// (steps of at most max_step, landing on every time).
class FlightSensitivities {
 public:
  FlightSensitivities(const FlightConstants& c, double t_ref,
                      std::vector<double> times, double max_step);
  // Recomputes unless theta equals the last point.
  void Update(const double* theta);
  const double* Position(int i) const {
    return &pos_[3 * static_cast<size_t>(i)];
  }
  // row-major 3 x kFlightParams
  const double* Jacobian(int i) const {
    return &jac_[3 * kFlightParams * static_cast<size_t>(i)];
  }
  // velocity at times[i] (for plane-crossing sensitivities)
  const double* Velocity(int i) const {
    return &vel_[3 * static_cast<size_t>(i)];
  }

 private:
  FlightConstants c_;
  double t_ref_;
  std::vector<double> times_;
  double max_step_;
  bool valid_ = false;
  std::array<double, kFlightParams> theta_{};
  std::vector<double> pos_, vel_, jac_;
};

// One observation against the cached trajectory. Blocks: position (3),
// velocity (3), C_D (1), spin (3).
class ObservationResidual : public ceres::SizedCostFunction<3, 3, 3, 1, 3> {
 public:
  static ceres::CostFunction* Create(std::shared_ptr<FlightSensitivities> cache,
                                     int index, const BallObservation& obs) {
    return new ObservationResidual(std::move(cache), index, obs);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  ObservationResidual(std::shared_ptr<FlightSensitivities> cache, int index,
                      const BallObservation& obs)
      : cache_(std::move(cache)), index_(index), obs_(obs) {}
  std::shared_ptr<FlightSensitivities> cache_;
  int index_;
  BallObservation obs_;
};

// A Gaussian prior (x - mean) / sigma on a block of N values.
template <int N>
struct GaussianPrior {
  GaussianPrior(const std::array<double, N>& mean,
                const std::array<double, N>& sigma)
      : mean_(mean), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < N; ++i) r[i] = (x[i] - T(mean_[i])) / T(sigma_[i]);
    return true;
  }
  static ceres::CostFunction* Create(const std::array<double, N>& mean,
                                     const std::array<double, N>& sigma) {
    return new ceres::AutoDiffCostFunction<GaussianPrior, N, N>(
        new GaussianPrior(mean, sigma));
  }

 private:
  std::array<double, N> mean_, sigma_;
};

}  // namespace pg

#endif  // PG_CONTROLLERS_BALL_FLIGHT_RESIDUALS_H_
