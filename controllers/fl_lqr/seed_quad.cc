#include "controllers/fl_lqr/seed_quad.h"

#include <cmath>
#include <numbers>

namespace pg::fl_lqr {

Eigen::Matrix<double, 12, 2> SeedQuadParams::SeedDisturbanceDirections() {
  Eigen::Matrix<double, 12, 2> q = Eigen::Matrix<double, 12, 2>::Zero();
  q(6, 0) = 1.0;  // theta_1 on dz (eq. 160)
  q(7, 1) = 1.0;  // theta_2 on d(dz) (eq. 161)
  return q;
}

State SeedInitialState() {
  const double pi = std::numbers::pi;
  State x;
  x << pi / 6, 0, pi / 6, 0, pi / 4, 0, 0, 1, -0.1, 0.21, 0.5, 1;
  return x;
}

double Delta1(const State& x) {
  return std::cos(x[0]) * std::sin(x[2]) * std::cos(x[4]) +
         std::sin(x[0]) * std::sin(x[4]);
}

State Derivative(const SeedQuadParams& p, double t, const State& x,
                 const Input& u) {
  const double c1 = std::cos(x[0]), s1 = std::sin(x[0]);
  const double c3 = std::cos(x[2]), s3 = std::sin(x[2]);
  const double c5 = std::cos(x[4]), s5 = std::sin(x[4]);
  State d;
  d[0] = x[1];
  d[1] = p.roll_coupling * x[3] * x[5] + p.roll_gain * u[1];
  d[2] = x[3];
  d[3] = p.pitch_coupling * x[1] * x[5] + p.pitch_gain * u[2];
  d[4] = x[5];
  d[5] = p.yaw_coupling * x[1] * x[3] + p.yaw_gain * u[3];
  d[6] = x[7];
  d[7] = p.gravity - p.thrust_gain * c1 * c3 * u[0];
  d[8] = x[9];
  d[9] = -p.thrust_gain * (c1 * s3 * c5 + s1 * s5) * u[0];
  d[10] = x[11];
  d[11] = -p.thrust_gain * (c1 * s3 * s5 - s1 * c5) * u[0];
  const double theta = p.disturbance_amplitude * std::sin(t);
  d += p.q * Eigen::Vector2d(theta, theta);
  return d;
}

Output Outputs(const State& x) {
  return {x[8] + x[9], x[0] + x[1], x[2] + x[3], x[4] + x[5]};
}

}  // namespace pg::fl_lqr
