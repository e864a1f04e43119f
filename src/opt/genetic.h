// Real-coded genetic algorithm: tournament selection, blend crossover
// (BLX-alpha: each child gene uniform on the parents' interval widened by
// alpha of its length on both sides) applied to a pair with probability
// crossover_rate, Gaussian mutation of each gene with probability
// mutation_rate (standard deviation mutation_scale of the bound width,
// shrinking over the generations: Michalewicz's non-uniform mutation),
// clamping to the bounds, and elitism. Children of one generation are
// evaluated in parallel; for a given seed the result is bit-identical
// whatever the number of workers.
#ifndef PG_OPT_GENETIC_H_
#define PG_OPT_GENETIC_H_

#include <cstdint>
#include <vector>

#include "src/opt/problem.h"

namespace pg::opt {

struct GaOptions {
  int population = 160;
  int generations = 100;
  double crossover_rate = 0.6;  // probability a selected pair is crossed
  double mutation_rate = 0.4;   // probability each gene of a child mutates
  double mutation_scale = 0.1;  // sigma as a fraction of (upper - lower)
  // non-uniform mutation: sigma at generation g is mutation_scale
  // (1 - (g - 1) / generations)^mutation_shrink (0: constant sigma)
  double mutation_shrink = 2.0;
  double blend_alpha = 0.3;
  int tournament = 2;         // candidates drawn per selection
  int elite = 2;              // best kept unchanged (not re-evaluated)
  double tolerance = -1e300;  // stop once the best cost is below it
  std::uint64_t seed = 1;
  int workers = 1;
  // optional first members of the initial population (clamped to the
  // bounds; at most `population`); the rest are drawn uniformly as without
  // them, from the same random numbers
  std::vector<Eigen::VectorXd> initial;
};
// Throws pg::Error naming the option at fault.
void CheckGaOptions(const GaOptions& o);

// Minimises `cost` over `bounds`. best_per_iteration[0] is the best of the
// initial population, entry g the best after generation g.
OptResult MinimiseGa(const Objective& cost, const Bounds& bounds,
                     const GaOptions& options);
// The same search, each generation's children evaluated by `batch`
// (options.workers unused).
OptResult MinimiseGa(const BatchObjective& batch, const Bounds& bounds,
                     const GaOptions& options);

}  // namespace pg::opt

#endif  // PG_OPT_GENETIC_H_
