// PSO on the FL-LQR weights Q, R (seed 003, section IV and Fig. 6).
//   seed fitness: 1/N of Theorem 1 (closed form, no simulation);
//   rollout fitness: sum_i int h_i^2 dt + rho sum_j int u_j^2 dt of a
//     closed-loop run of the seed model (one RK4 rollout per candidate).
// The search box stands for the seed's lost Table 1 (docs/FL_LQR_PSO.md).
#ifndef PG_CONTROLLERS_FL_LQR_TUNING_H_
#define PG_CONTROLLERS_FL_LQR_TUNING_H_

#include "controllers/fl_lqr/closed_loop.h"
#include "controllers/fl_lqr/fl_lqr.h"
#include "src/opt/pso.h"

namespace pg::fl_lqr {

struct RolloutFitness {
  double duration = 5.0;  // s
  double dt = 1e-3;       // s
  double rho = 1e-3;      // weight of the input energy
};

// x = (Q, R) applied to `base`.
FlLqrParams WithWeights(const FlLqrParams& base, const Eigen::VectorXd& x);

// Seed fitness 1/N at (Q, R) = x.
opt::Objective SeedFitnessObjective(const FlLqrParams& base);
// Rollout fitness at (Q, R) = x, plant = nominal model, from x0.
opt::Objective RolloutObjective(const SeedQuadParams& plant,
                                const FlLqrParams& base, const State& x0,
                                const RolloutFitness& f);
// Cost of one rollout (the objective's body).
double RolloutCost(const SeedQuadParams& plant, const FlLqrParams& p,
                   const State& x0, const RolloutFitness& f);

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_TUNING_H_
