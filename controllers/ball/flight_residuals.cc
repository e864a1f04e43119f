#include "controllers/ball/flight_residuals.h"

#include <algorithm>
#include <numbers>
#include <numeric>

namespace pg {

FlightConstants MakeFlightConstants(const BallFlightModel& m) {
  const double s = std::numbers::pi * m.aero.radius * m.aero.radius;
  FlightConstants c;
  c.kd = m.aero.air_density * s / (2.0 * m.mass);
  c.kl =
      m.aero.air_density * s * m.aero.lift_coefficient * m.aero.radius / m.mass;
  c.g = m.gravity;
  return c;
}

FlightSensitivities::FlightSensitivities(const FlightConstants& c, double t_ref,
                                         std::vector<double> times,
                                         double max_step)
    : c_(c), t_ref_(t_ref), times_(std::move(times)), max_step_(max_step) {
  pos_.resize(3 * times_.size());
  vel_.resize(3 * times_.size());
  jac_.resize(3 * kFlightParams * times_.size());
}

void FlightSensitivities::Update(const double* theta) {
  if (valid_ && std::equal(theta, theta + kFlightParams, theta_.begin()))
    return;
  std::copy(theta, theta + kFlightParams, theta_.begin());
  valid_ = true;
  using J = ceres::Jet<double, kFlightParams>;
  // visit the times outwards from t_ref: after it ascending, before it
  // descending, integrating from t_ref each way
  std::vector<int> order(times_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return times_[a] < times_[b]; });
  const auto split = std::partition_point(
      order.begin(), order.end(), [&](int i) { return times_[i] < t_ref_; });
  std::vector<int> before(order.begin(), split), after(split, order.end());
  std::reverse(before.begin(), before.end());
  for (const std::vector<int>* seq : {&after, &before}) {
    J p[3], v[3], w[3];
    for (int i = 0; i < 3; ++i) {
      p[i] = J(theta[i], i);
      v[i] = J(theta[3 + i], 3 + i);
      w[i] = J(theta[7 + i], 7 + i);
    }
    const J cd(theta[6], 6);
    double t = t_ref_;
    for (int idx : *seq) {
      const double span = times_[idx] - t;
      const int n =
          static_cast<int>(std::ceil(std::abs(span) / max_step_ - 1e-9));
      for (int k = 0; k < n; ++k) FlightRk4Step(c_, cd, w, span / n, p, v);
      t = times_[idx];
      for (int r = 0; r < 3; ++r) {
        pos_[3 * idx + r] = p[r].a;
        vel_[3 * idx + r] = v[r].a;
        for (int j = 0; j < kFlightParams; ++j) {
          jac_[(3 * idx + r) * kFlightParams + j] = p[r].v[j];
        }
      }
    }
  }
}

bool ObservationResidual::Evaluate(double const* const* parameters,
                                   double* residuals,
                                   double** jacobians) const {
  double theta[kFlightParams];
  std::copy(parameters[0], parameters[0] + 3, theta);
  std::copy(parameters[1], parameters[1] + 3, theta + 3);
  theta[6] = parameters[2][0];
  std::copy(parameters[3], parameters[3] + 3, theta + 7);
  cache_->Update(theta);
  const double* p = cache_->Position(index_);
  const double* jac = cache_->Jacobian(index_);
  for (int r = 0; r < 3; ++r) {
    residuals[r] = (p[r] - obs_.pos[r]) / obs_.sigma[r];
  }
  if (jacobians == nullptr) return true;
  // columns of the blocks in theta: 0-2, 3-5, 6, 7-9
  const int offset[4] = {0, 3, 6, 7};
  const int size[4] = {3, 3, 1, 3};
  for (int b = 0; b < 4; ++b) {
    if (jacobians[b] == nullptr) continue;
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < size[b]; ++j) {
        jacobians[b][r * size[b] + j] =
            jac[r * kFlightParams + offset[b] + j] / obs_.sigma[r];
      }
    }
  }
  return true;
}

}  // namespace pg
