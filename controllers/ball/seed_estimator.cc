#include "controllers/ball/seed_estimator.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace pg {

std::optional<BallState> SeedInitialState(
    const std::vector<BallObservation>& obs, const SeedEstimatorOptions& o) {
  const int n = std::min<int>(o.window, static_cast<int>(obs.size()));
  if (n < 3) return std::nullopt;
  const size_t first = obs.size() - static_cast<size_t>(n);
  const double tp = obs.back().t;
  // p(t) = c2 (t - tp)^2 + c1 (t - tp) + c0, centred for conditioning
  Eigen::MatrixXd a(n, 3);
  Eigen::MatrixXd y(n, 3);
  for (int i = 0; i < n; ++i) {
    const BallObservation& b = obs[first + static_cast<size_t>(i)];
    const double s = b.t - tp;
    a.row(i) << s * s, s, 1.0;
    for (int k = 0; k < 3; ++k) y(i, k) = b.pos[static_cast<size_t>(k)];
  }
  const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(y);
  BallState s;
  s.t = tp;
  for (int k = 0; k < 3; ++k) {
    s.pos[static_cast<size_t>(k)] = c(2, k);
    s.vel[static_cast<size_t>(k)] = c(1, k);
  }
  return s;
}

BallPrediction SeedPredict(const std::vector<BallObservation>& obs,
                           const PredictionTarget& target,
                           const SeedEstimatorOptions& o) {
  BallPrediction out;
  const auto start = SeedInitialState(obs, o);
  if (!start) return out;
  BallState s = *start;
  auto euler = [&](const BallState& x, double h) {
    BallState y = x;
    const double speed = std::hypot(x.vel[0], x.vel[1], x.vel[2]);
    for (size_t k = 0; k < 3; ++k) {
      y.pos[k] = x.pos[k] + h * x.vel[k];
      double acc = -o.drag_constant * speed * x.vel[k];
      if (k == 2) acc -= o.gravity;
      y.vel[k] = x.vel[k] + h * acc;
    }
    y.t = x.t + h;
    return y;
  };
  const double t_end = target.kind == PredictionTarget::Kind::kTime
                           ? target.time
                           : s.t + o.max_horizon;
  const size_t ax = static_cast<size_t>(target.axis);
  while (s.t < t_end - 1e-12) {
    const double h = std::min(o.step, t_end - s.t);
    const BallState next = euler(s, h);
    if (target.kind == PredictionTarget::Kind::kPlane) {
      const double a = s.pos[ax] - target.value,
                   b = next.pos[ax] - target.value;
      if (a == 0 || a * b < 0) {
        // linear interpolation inside the step
        const double f = a == 0 ? 0.0 : a / (a - b);
        out.ok = true;
        out.t = s.t + f * h;
        for (size_t k = 0; k < 3; ++k) {
          out.pos[k] = s.pos[k] + f * (next.pos[k] - s.pos[k]);
          out.vel[k] = s.vel[k] + f * (next.vel[k] - s.vel[k]);
        }
        return out;
      }
    }
    s = next;
  }
  if (target.kind == PredictionTarget::Kind::kTime) {
    out.ok = true;
    out.t = s.t;
    out.pos = s.pos;
    out.vel = s.vel;
  }
  return out;
}

}  // namespace pg
