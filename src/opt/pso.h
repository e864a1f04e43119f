// Particle swarm optimisation (Kennedy and Eberhart), as the seed document
// states it (seed 003, eqs. 5-7 and Steps 1-5):
//   v <- w v + c1 r1 (pbest - x) + c2 r2 (gbest - x),  x <- x + v,
// r1, r2 ~ U[0, 1) per particle and dimension, velocity clamped to
// [-v_max, v_max] and position to the bounds, and the inertia weight falling
// linearly, w_n = w_start - (w_start - w_end) n / T_max at update n = 1..T_max.
// Candidates of one iteration are evaluated in parallel; for a given seed the
// result is bit-identical whatever the number of workers.
#ifndef PG_OPT_PSO_H_
#define PG_OPT_PSO_H_

#include <cstdint>

#include "src/opt/problem.h"

namespace pg::opt {

struct PsoOptions {
  int particles = 30;
  int iterations = 100;  // T_max
  double w_start = 0.9, w_end = 0.4;
  double c1 = 2.0, c2 = 2.0;
  // v_max per dimension as a fraction of (upper - lower); v_min = -v_max
  double v_max_fraction = 0.2;
  // convergence accuracy zeta: stop once the best cost is below it
  double tolerance = -1e300;
  std::uint64_t seed = 1;
  int workers = 1;
};
// Throws pg::Error naming the option at fault.
void CheckPsoOptions(const PsoOptions& o);

// Minimises `cost` over `bounds`. best_per_iteration[0] is the best of the
// initial swarm, entry n the best after update n (length iterations + 1).
OptResult MinimisePso(const Objective& cost, const Bounds& bounds,
                      const PsoOptions& options);
// The same search, each iteration's swarm evaluated by `batch`
// (options.workers unused).
OptResult MinimisePso(const BatchObjective& batch, const Bounds& bounds,
                      const PsoOptions& options);

}  // namespace pg::opt

#endif  // PG_OPT_PSO_H_
