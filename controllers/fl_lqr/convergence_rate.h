// The convergence-rate factor of seed 003's Theorem 1 (eqs. 56-68) for the
// quadrotor design of section IV, and the PSO fitness built on it.
//
// With r_oi = 1 and A_c = -alpha on all m = 4 channels, P = 1/(2 alpha) is a
// scalar, so nabla_min* = nabla_max* = P and ||B^T P|| = ||P|| = P:
//   H11 = 8 alpha_x - (81/18) w3^2 / w1 ||phi_eta||^2
//   H12 = -w3 M_non / sqrt(2 k w1 P)
//   H22 = 1/(epsilon P) - m K P / (P/2)
//         - m (81/18) k ||phi_xi||^2 P^2 / (epsilon^2 P/2)
//   alpha_s = (H11 + H22 - sqrt((H11 - H22)^2 + 4 H12^2)) / 4,  N = 2 alpha_s
//   N2 = min{w1, k P / 2},  Delta_max = max{w2, k P / 2},  k = 400 sqrt(eps).
// The seed's quadrotor: w1 = w2 = 1, w3 = 2, M_non = sqrt 2 (eqs. 198-201),
// phi_eta = phi_xi = 0 (the disturbances act on z, which neither the
// outputs nor the seed's eta depend on), and alpha_x = 1/4: eq. (202) gives
// dV/dt = -2 V = -8 alpha_x V, and the seed's own H11 = 2 = 8 alpha_x (its
// printed "alpha_x = 1" contradicts both). Then
//   H11 = 2, H12 = -0.02 / epsilon^(1/4), H22 = 1/(25 epsilon) - 8 K,
// which are the seed's printed H11, H12, H22.
#ifndef PG_CONTROLLERS_FL_LQR_CONVERGENCE_RATE_H_
#define PG_CONTROLLERS_FL_LQR_CONVERGENCE_RATE_H_

#include "controllers/fl_lqr/fl_lqr.h"

namespace pg::fl_lqr {

struct RateConstants {
  double alpha_x = 0.25;
  double omega_non1 = 1.0, omega_non2 = 1.0, omega_non3 = 2.0;
  double m_non = 1.4142135623730951;  // sqrt 2
  double k_factor = 400.0;            // k(epsilon) = k_factor sqrt(epsilon)
  int channels = 4;                   // m
  double phi_eta_norm = 0.0, phi_xi_norm = 0.0;
};

struct ConvergenceRate {
  double k_gain = 0.0;  // LQR K
  double k_eps = 0.0;   // k(epsilon)
  double h11 = 0.0, h12 = 0.0, h22 = 0.0;
  double alpha_s = 0.0, n = 0.0, n2 = 0.0, delta_max = 0.0;
  bool h_positive_definite = false;
  // the seed's rate formula N N2 / Delta_max (eq. 67), 1/s
  double rate() const { return n * n2 / delta_max; }
};

ConvergenceRate ComputeConvergenceRate(const FlLqrParams& p,
                                       const RateConstants& c = {});

// The seed's PSO fitness: 1/N (to be minimised, i.e. N maximised);
// +infinity where H is not positive definite (Theorem 1 does not apply).
double SeedFitness(const FlLqrParams& p, const RateConstants& c = {});

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_CONVERGENCE_RATE_H_
