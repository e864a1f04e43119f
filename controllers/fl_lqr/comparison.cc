#include "controllers/fl_lqr/comparison.h"

#include <algorithm>
#include <cmath>

namespace pg::fl_lqr {

TrackingMetrics ComputeTrackingMetrics(const Trajectory& tr, double band) {
  TrackingMetrics m;
  if (tr.t.empty()) return m;
  const Output h0 = Outputs(tr.x[0]);
  const double limit = band * h0.cwiseAbs().maxCoeff();
  m.convergence_time_s = tr.t.back();
  bool inside = false;
  for (std::size_t n = 0; n < tr.t.size(); ++n) {
    const Output h = Outputs(tr.x[n]);
    const bool in = h.cwiseAbs().maxCoeff() < limit;
    if (in && !inside) m.convergence_time_s = tr.t[n];
    inside = in;
    m.peak_error = std::max(m.peak_error, h.cwiseAbs().maxCoeff());
    for (int i = 0; i < 4; ++i) {
      const double s = h0[i] >= 0 ? 1.0 : -1.0;
      m.overshoot = std::max(m.overshoot, -s * h[i]);
    }
    m.peak_input = m.peak_input.cwiseMax(tr.u[n].cwiseAbs());
    if (n > 0) {
      const double dt = tr.t[n] - tr.t[n - 1];
      const Output hp = Outputs(tr.x[n - 1]);
      m.ise += dt / 2 * (h.squaredNorm() + hp.squaredNorm());
      m.effort += dt / 2 * (tr.u[n].squaredNorm() + tr.u[n - 1].squaredNorm());
    }
  }
  if (!inside) m.convergence_time_s = tr.t.back();
  return m;
}

TwoStateRun SimulateSeedTwoState(double rate_sign, double duration, double dt,
                                 double eps) {
  auto f = [&](double t, const Eigen::Vector2d& x, double* u_out) {
    const double u = rate_sign / eps * (x[1] - std::cos(t)) -
                     (x[0] - std::sin(t)) / (eps * eps) - std::sin(t);
    if (u_out) *u_out = u;
    const double w = 0.1 * std::sin(t);
    return Eigen::Vector2d(x[1] + w, u + x[1] * x[1] * x[1] * w);
  };
  TwoStateRun r;
  Eigen::Vector2d x(0.0, 0.0);
  const long steps = std::lround(duration / dt);
  for (long n = 0; n <= steps; ++n) {
    const double t = n * dt;
    double u = 0.0;
    f(t, x, &u);
    r.t.push_back(t);
    r.x1.push_back(x[0]);
    r.x2.push_back(x[1]);
    r.u.push_back(u);
    if (!x.allFinite() || x.norm() > 1e12) {
      r.finite = false;
      break;
    }
    const Eigen::Vector2d k1 = f(t, x, nullptr);
    const Eigen::Vector2d k2 = f(t + dt / 2, x + dt / 2 * k1, nullptr);
    const Eigen::Vector2d k3 = f(t + dt / 2, x + dt / 2 * k2, nullptr);
    const Eigen::Vector2d k4 = f(t + dt, x + dt * k3, nullptr);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return r;
}

}  // namespace pg::fl_lqr
