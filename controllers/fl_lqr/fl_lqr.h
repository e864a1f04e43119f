// The composite controller of seed 003's Theorem 1 on its quadrotor:
// feedback linearisation of the four relative-degree-one outputs plus an
// epsilon-scaled LQR on the linear subsystem (eqs. 46-55, 171-183):
//   u = A(x)^-1 (-u_b + u_v + v_LQR),
//   A = diag(-k Delta_1, b_roll, b_pitch, b_yaw)   (eq. 175; 1/k = m)
//   u_b = L_f h = [x10, x2 + c_roll x4 x6, x4 + c_pitch x2 x6,
//                  x6 + c_yaw x2 x4]                (eq. 178)
//   u_v = -(alpha/epsilon) (h - y_d) (+ dy_d/dt)   (eq. 54 with r = 1)
//   v_LQR = -K (h - y_d)                            (eqs. 55, 172-175)
// K from the scalar Riccati equation (50/98) with A_c = -alpha, B = 1:
//   2 (-alpha/epsilon) S - S^2 / R + Q = 0,  K = S / R
//        = sqrt(alpha^2/epsilon^2 + Q/R) - alpha/epsilon,
// so on the nominal model each output error obeys
//   de_i/dt = -(alpha/epsilon + K) e_i + (dh_i/dx) q theta.
// Here y_d = 0 (the seed's regulation task) unless a constant is given.
#ifndef PG_CONTROLLERS_FL_LQR_FL_LQR_H_
#define PG_CONTROLLERS_FL_LQR_FL_LQR_H_

#include <cstdint>

#include "controllers/fl_lqr/closed_loop.h"
#include "controllers/fl_lqr/seed_quad.h"

namespace pg::fl_lqr {

struct FlLqrParams {
  double alpha = 0.02;      // alpha_1^i, A_c^i = -alpha (seed)
  double epsilon = 0.006;   // seed
  double q = 6.0, r = 1.0;  // LQR weights (seed's PSO result)
  bool use_lqr = true;      // false: u_v only (the seed's "without LQR")
  // |Delta_1| below this is held at this value (with its sign), so that u1
  // stays finite where the x-channel loses control authority
  double delta_min = 1e-9;
};

// K of eq. (50) solved by pg::linsys::Lqr (1x1 CARE); throws pg::Error for
// epsilon <= 0, alpha <= 0, q < 0 or r <= 0.
double EpsilonLqrGain(const FlLqrParams& p);
// Closed form of the same: sqrt(a^2 + Q/R) - a, a = alpha/epsilon.
double EpsilonLqrGainClosedForm(const FlLqrParams& p);
// Rate of the designed error dynamics, alpha/epsilon + K (1/s).
double ErrorDecayRate(const FlLqrParams& p);
// Lyapunov solution of (31) for A_c = -alpha: P = 1 / (2 alpha).
double LyapunovP(double alpha);

class FlLqrController : public ControlLaw {
 public:
  // `model` is the nominal model the law inverts (it may differ from the
  // plant it flies); reference y_d is constant.
  FlLqrController(const SeedQuadParams& model, const FlLqrParams& p,
                  const Output& reference = Output::Zero());
  Input Compute(double t, const State& x) override;
  void Reset() override { delta_clamped_ = 0; }

  double k() const { return k_; }
  // calls in which |Delta_1| was held at delta_min
  std::int64_t delta_clamped() const { return delta_clamped_; }
  // the virtual input nu = u_v + v_LQR that the outputs should follow
  Output VirtualInput(const State& x) const;

 private:
  SeedQuadParams m_;
  FlLqrParams p_;
  Output ref_;
  double k_;
  std::int64_t delta_clamped_ = 0;
};

// L_f h (eq. 178) and the decoupling matrix diagonal (eq. 175).
Output DriftTerm(const SeedQuadParams& m, const State& x);
Input DecouplingDiagonal(const SeedQuadParams& m, const State& x);
// u = A^-1 (-u_b + nu) for a virtual input nu; counts clamps in *clamped.
Input InvertDecoupling(const SeedQuadParams& m, const State& x,
                       const Output& nu, double delta_min,
                       std::int64_t* clamped);

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_FL_LQR_H_
