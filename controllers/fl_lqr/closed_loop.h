// Closed-loop integration of the seed model by classical RK4 (no MuJoCo).
#ifndef PG_CONTROLLERS_FL_LQR_CLOSED_LOOP_H_
#define PG_CONTROLLERS_FL_LQR_CLOSED_LOOP_H_

#include <vector>

#include "controllers/fl_lqr/seed_quad.h"

namespace pg::fl_lqr {

// A control law u(t, x) on the seed model's state.
class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  virtual Input Compute(double t, const State& x) = 0;
  virtual void Reset() {}
};

struct ClosedLoopOptions {
  double dt = 1e-3;        // RK4 step, s
  double duration = 10.0;  // s
  // 0: continuous law, evaluated at every RK4 stage; k >= 1: sampled law,
  // computed every k steps and held (zero-order hold) in between
  int control_every = 1;
  int log_every = 1;  // keep every n-th step (the first and last always)
};

struct Trajectory {
  std::vector<double> t;  // s
  std::vector<State> x;
  std::vector<Input> u;  // input applied from t on
  bool finite = true;    // false if the state left the reals (then cut)
};

// Integrates plant p under `law` from x0 at t = 0. Throws pg::Error on bad
// options.
Trajectory SimulateClosedLoop(const SeedQuadParams& p, ControlLaw& law,
                              const State& x0, const ClosedLoopOptions& o);

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_CLOSED_LOOP_H_
