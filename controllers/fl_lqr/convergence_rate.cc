#include "controllers/fl_lqr/convergence_rate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pg::fl_lqr {

ConvergenceRate ComputeConvergenceRate(const FlLqrParams& p,
                                       const RateConstants& c) {
  ConvergenceRate r;
  const double pl = LyapunovP(p.alpha);  // P = nabla_min* = nabla_max*
  const double eps = p.epsilon, m = c.channels;
  r.k_gain = p.use_lqr ? EpsilonLqrGain(p) : 0.0;
  r.k_eps = c.k_factor * std::sqrt(eps);
  r.h11 = 8 * c.alpha_x - 81.0 / 18.0 * c.omega_non3 * c.omega_non3 /
                              c.omega_non1 * c.phi_eta_norm * c.phi_eta_norm;
  r.h12 = -c.omega_non3 * c.m_non / std::sqrt(2 * r.k_eps * c.omega_non1 * pl);
  r.h22 = 1 / (eps * pl) - m * r.k_gain * pl / (pl / 2) -
          m * 81.0 / 18.0 * r.k_eps * c.phi_xi_norm * c.phi_xi_norm * pl * pl /
              (eps * eps * pl / 2);
  const double d = r.h11 - r.h22;
  r.alpha_s = (r.h11 + r.h22 - std::sqrt(d * d + 4 * r.h12 * r.h12)) / 4;
  r.n = 2 * r.alpha_s;
  r.n2 = std::min(c.omega_non1, r.k_eps / 2 * pl);
  r.delta_max = std::max(c.omega_non2, r.k_eps / 2 * pl);
  r.h_positive_definite = r.h11 > 0 && r.h11 * r.h22 - r.h12 * r.h12 > 0;
  return r;
}

double SeedFitness(const FlLqrParams& p, const RateConstants& c) {
  const ConvergenceRate r = ComputeConvergenceRate(p, c);
  if (!r.h_positive_definite || !(r.n > 0)) {
    return std::numeric_limits<double>::infinity();
  }
  return 1.0 / r.n;
}

}  // namespace pg::fl_lqr
