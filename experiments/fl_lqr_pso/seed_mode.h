// fl_lqr_pso's seed mode: PSO on the weights, then every controller flown
// on the seed's ODE model from its initial state (eq. 170); CSV per run,
// the comparison table, metrics and plots in the seed's figure layout.
#ifndef PG_EXPERIMENTS_FL_LQR_PSO_SEED_MODE_H_
#define PG_EXPERIMENTS_FL_LQR_PSO_SEED_MODE_H_

#include "experiments/fl_lqr_pso/setup.h"
#include "src/io/experiment.h"

namespace pg::fl_lqr_pso {

void RunSeedMode(RunContext& ctx, const Setup& setup);

}  // namespace pg::fl_lqr_pso

#endif  // PG_EXPERIMENTS_FL_LQR_PSO_SEED_MODE_H_
