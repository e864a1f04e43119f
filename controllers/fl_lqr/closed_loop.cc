#include "controllers/fl_lqr/closed_loop.h"

#include <cmath>
#include <string>

#include "src/sim/error.h"

namespace pg::fl_lqr {
namespace {

State Rk4(const SeedQuadParams& p, ControlLaw& law, bool continuous,
          const Input& held, double t, const State& x, double h) {
  auto f = [&](double ts, const State& xs) {
    return Derivative(p, ts, xs, continuous ? law.Compute(ts, xs) : held);
  };
  const State k1 = f(t, x);
  const State k2 = f(t + h / 2, x + h / 2 * k1);
  const State k3 = f(t + h / 2, x + h / 2 * k2);
  const State k4 = f(t + h, x + h * k3);
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

}  // namespace

Trajectory SimulateClosedLoop(const SeedQuadParams& p, ControlLaw& law,
                              const State& x0, const ClosedLoopOptions& o) {
  if (!(o.dt > 0) || !(o.duration >= 0) || o.control_every < 0 ||
      o.log_every < 1) {
    throw pg::Error(
        "closed loop: need dt > 0, duration >= 0, control_every "
        ">= 0 and log_every >= 1 (dt " +
        std::to_string(o.dt) + ", duration " + std::to_string(o.duration) +
        ")");
  }
  law.Reset();
  const long steps = std::lround(o.duration / o.dt);
  const bool continuous = o.control_every == 0;
  Trajectory tr;
  State x = x0;
  Input u = Input::Zero();
  for (long n = 0; n <= steps; ++n) {
    const double t = n * o.dt;
    if (continuous || n % o.control_every == 0) u = law.Compute(t, x);
    if (n % o.log_every == 0 || n == steps) {
      tr.t.push_back(t);
      tr.x.push_back(x);
      tr.u.push_back(u);
    }
    if (!x.allFinite() || !u.allFinite()) {
      tr.finite = false;
      break;
    }
    if (n < steps) x = Rk4(p, law, continuous, u, t, x, o.dt);
  }
  return tr;
}

}  // namespace pg::fl_lqr
