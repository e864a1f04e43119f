#include "controllers/fl_lqr/tuning.h"

#include <limits>

#include "controllers/fl_lqr/convergence_rate.h"

namespace pg::fl_lqr {

FlLqrParams WithWeights(const FlLqrParams& base, const Eigen::VectorXd& x) {
  FlLqrParams p = base;
  p.q = x[0];
  p.r = x[1];
  return p;
}

opt::Objective SeedFitnessObjective(const FlLqrParams& base) {
  return [base](const Eigen::VectorXd& x, std::uint64_t) {
    return SeedFitness(WithWeights(base, x));
  };
}

double RolloutCost(const SeedQuadParams& plant, const FlLqrParams& p,
                   const State& x0, const RolloutFitness& f) {
  FlLqrController law(plant, p);
  ClosedLoopOptions o;
  o.dt = f.dt;
  o.duration = f.duration;
  const Trajectory tr = SimulateClosedLoop(plant, law, x0, o);
  if (!tr.finite) return std::numeric_limits<double>::infinity();
  double cost = 0.0;
  for (std::size_t n = 1; n < tr.t.size(); ++n) {
    const double dt = tr.t[n] - tr.t[n - 1];
    cost +=
        dt / 2 *
        (Outputs(tr.x[n]).squaredNorm() + Outputs(tr.x[n - 1]).squaredNorm() +
         f.rho * (tr.u[n].squaredNorm() + tr.u[n - 1].squaredNorm()));
  }
  return cost;
}

opt::Objective RolloutObjective(const SeedQuadParams& plant,
                                const FlLqrParams& base, const State& x0,
                                const RolloutFitness& f) {
  return [=](const Eigen::VectorXd& x, std::uint64_t) {
    return RolloutCost(plant, WithWeights(base, x), x0, f);
  };
}

}  // namespace pg::fl_lqr
