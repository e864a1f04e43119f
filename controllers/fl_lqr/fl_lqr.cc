#include "controllers/fl_lqr/fl_lqr.h"

#include <cmath>
#include <string>

#include "src/linsys/riccati.h"
#include "src/sim/error.h"

namespace pg::fl_lqr {
namespace {

void CheckParams(const FlLqrParams& p) {
  if (!(p.epsilon > 0) || !(p.alpha > 0) || !(p.q >= 0) || !(p.r > 0)) {
    throw pg::Error(
        "FL-LQR: need epsilon > 0, alpha > 0, Q >= 0, R > 0 "
        "(epsilon " +
        std::to_string(p.epsilon) + ", alpha " + std::to_string(p.alpha) +
        ", Q " + std::to_string(p.q) + ", R " + std::to_string(p.r) + ")");
  }
}

}  // namespace

double EpsilonLqrGain(const FlLqrParams& p) {
  CheckParams(p);
  // eq. (50) with r_oi = 1: A = epsilon^-1 A_c, B = epsilon^0 B_r = 1
  const Eigen::MatrixXd a =
      Eigen::MatrixXd::Constant(1, 1, -p.alpha / p.epsilon);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Constant(1, 1, p.q);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Constant(1, 1, p.r);
  return linsys::Lqr(a, b, q, r).k(0, 0);
}

double EpsilonLqrGainClosedForm(const FlLqrParams& p) {
  CheckParams(p);
  const double a = p.alpha / p.epsilon;
  return std::sqrt(a * a + p.q / p.r) - a;
}

double ErrorDecayRate(const FlLqrParams& p) {
  return p.alpha / p.epsilon + (p.use_lqr ? EpsilonLqrGain(p) : 0.0);
}

double LyapunovP(double alpha) { return 1.0 / (2.0 * alpha); }

Output DriftTerm(const SeedQuadParams& m, const State& x) {
  return {x[9], x[1] + m.roll_coupling * x[3] * x[5],
          x[3] + m.pitch_coupling * x[1] * x[5],
          x[5] + m.yaw_coupling * x[1] * x[3]};
}

Input DecouplingDiagonal(const SeedQuadParams& m, const State& x) {
  return {-m.thrust_gain * Delta1(x), m.roll_gain, m.pitch_gain, m.yaw_gain};
}

Input InvertDecoupling(const SeedQuadParams& m, const State& x,
                       const Output& nu, double delta_min,
                       std::int64_t* clamped) {
  Input a = DecouplingDiagonal(m, x);
  const double d = Delta1(x);
  if (std::abs(d) < delta_min) {
    a[0] = -m.thrust_gain * (d < 0 ? -delta_min : delta_min);
    if (clamped) ++*clamped;
  }
  return (nu - DriftTerm(m, x)).cwiseQuotient(a);
}

FlLqrController::FlLqrController(const SeedQuadParams& model,
                                 const FlLqrParams& p, const Output& reference)
    : m_(model),
      p_(p),
      ref_(reference),
      k_(p.use_lqr ? EpsilonLqrGain(p) : (CheckParams(p), 0.0)) {}

Output FlLqrController::VirtualInput(const State& x) const {
  const Output e = Outputs(x) - ref_;
  return -(p_.alpha / p_.epsilon + k_) * e;
}

Input FlLqrController::Compute(double /*t*/, const State& x) {
  return InvertDecoupling(m_, x, VirtualInput(x), p_.delta_min,
                          &delta_clamped_);
}

}  // namespace pg::fl_lqr
