// Tracking metrics for the seed-model comparisons, and the seed's
// two-state example (203)-(205).
#ifndef PG_CONTROLLERS_FL_LQR_COMPARISON_H_
#define PG_CONTROLLERS_FL_LQR_COMPARISON_H_

#include <vector>

#include "controllers/fl_lqr/closed_loop.h"

namespace pg::fl_lqr {

struct TrackingMetrics {
  // first time after which max_i |h_i| stays below `band` x max_i |h_i(0)|
  // (s; the run's duration if never)
  double convergence_time_s = 0.0;
  double peak_error = 0.0;  // max over t > 0 and i of |h_i|
  double overshoot = 0.0;   // max over t, i of -sign(h_i(0)) h_i (>= 0)
  double ise = 0.0;         // sum_i int h_i^2 dt (trapezoid)
  double effort = 0.0;      // sum_j int u_j^2 dt (mixed N^2 s, N^2 m^2 s)
  Input peak_input = Input::Zero();  // max |u_j|
};

TrackingMetrics ComputeTrackingMetrics(const Trajectory& tr,
                                       double band = 0.02);

// Seed eqs. (203)-(205): dx1 = x2 + w1, dx2 = u + x2^3 w2, y = x1, w1 = w2 =
// 0.1 sin t, tracking y_d = sin t with
//   u = s (100/9)(x2 - cos t) - (10000/81)(x1 - sin t) - sin t,
// printed with s = +1, which is unstable (characteristic s^2 - 11.1 s +
// 123.5); s = -1 gives s^2 + (1/eps) s + 1/eps^2 with eps = 0.09. Other
// eps: u = s (1/eps)(x2 - cos t) - (1/eps^2)(x1 - sin t) - sin t.
struct TwoStateRun {
  std::vector<double> t, x1, x2, u;
  bool finite = true;
};
TwoStateRun SimulateSeedTwoState(double rate_sign, double duration,
                                 double dt = 1e-3, double eps = 0.09);

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_COMPARISON_H_
