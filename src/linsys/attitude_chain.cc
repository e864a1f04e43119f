#include "src/linsys/attitude_chain.h"

#include <cmath>
#include <numbers>

#include "src/linsys/balance.h"
#include "src/linsys/discretize.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double Round4(double v) { return std::round(v * 1e4) / 1e4; }

// angle output system plus its derivative as a second output
StateSpace WithRateOutput(const StateSpace& angle) {
  if (angle.d.cwiseAbs().maxCoeff() != 0.0) {
    throw pg::Error("WithRateOutput: angle channel must be strictly proper");
  }
  StateSpace s = angle;
  s.c.resize(2, angle.states());
  s.c << angle.c, angle.c * angle.a;
  s.d.resize(2, 1);
  s.d << angle.d, angle.c * angle.b;
  return s;
}

void FillTranslation(Eigen::MatrixXd& a, double gravity) {
  const double g = gravity * kDegToRad;
  a(0, 2) = 1.0;
  a(1, 3) = 1.0;
  a(2, 5) = g;   // x'' = g theta
  a(3, 4) = -g;  // y'' = -g phi
}

}  // namespace

StateSpace SixStateModel(double a, double b, double gravity) {
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(6, 6);
  FillTranslation(s.a, gravity);
  s.a(4, 4) = -a;
  s.a(5, 5) = -a;
  s.b = Eigen::MatrixXd::Zero(6, 2);
  s.b(4, 0) = b;
  s.b(5, 1) = b;
  s.c = Eigen::MatrixXd::Identity(6, 6);
  s.d = Eigen::MatrixXd::Zero(6, 2);
  return s;
}

StateSpace EightStateModel(double wn, double zeta, double gravity) {
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(8, 8);
  FillTranslation(s.a, gravity);
  s.a(4, 6) = 1.0;
  s.a(5, 7) = 1.0;
  for (int i = 6; i < 8; ++i) {
    s.a(i, i - 2) = -wn * wn;
    s.a(i, i) = -2.0 * zeta * wn;
  }
  s.b = Eigen::MatrixXd::Zero(8, 2);
  s.b(6, 0) = wn * wn;
  s.b(7, 1) = wn * wn;
  s.c = Eigen::MatrixXd::Identity(8, 8);
  s.d = Eigen::MatrixXd::Zero(8, 2);
  return s;
}

AttitudeChain ComputeAttitudeChain(const AttitudeChainParams& params) {
  if (params.q_diag.size() != 6 || params.r_diag.size() != 2) {
    throw pg::Error("ComputeAttitudeChain: q_diag needs 6, r_diag 2 entries");
  }
  AttitudeChain c;
  c.params = params;
  // cascade loops with unity feedback
  const TransferFunction plant(Eigen::VectorXd::Constant(1, params.plant_gain),
                               Eigen::Vector2d(1.0, 0.0));
  const TransferFunction one = TransferFunction::Gain(1.0);
  c.rate_pid =
      TransferFunction::Pid(params.rate.kp, params.rate.ki, params.rate.kd);
  c.attitude_pid = TransferFunction::Pid(params.attitude.kp, params.attitude.ki,
                                         params.attitude.kd);
  c.inner_closed_loop = Feedback(Series(c.rate_pid, plant), one).Normalized();
  const TransferFunction integ = TransferFunction::Integrator();
  c.outer_closed_loop =
      Feedback(Series(Series(c.attitude_pid, c.inner_closed_loop), integ), one)
          .Normalized();
  c.inner_poles = c.inner_closed_loop.Poles();
  c.outer_poles = c.outer_closed_loop.Poles();
  c.outer_ss = ControllableCanonical(c.outer_closed_loop);
  c.hsv = HankelSingularValues(c.outer_ss);
  // first order: truncation, then y = C x coordinates
  c.first_balanced = BalancedReduce(c.outer_ss, 1, Elimination::kTruncate);
  c.first_a = -c.first_balanced.a(0, 0);
  c.first_b = c.first_balanced.c(0, 0) * c.first_balanced.b(0, 0);
  c.first_tf = TransferFunction(Eigen::VectorXd::Constant(1, c.first_b),
                                Eigen::Vector2d(1.0, c.first_a));
  c.first_avg = 0.5 * (c.first_a + c.first_b);
  c.first_match_dc = BalancedReduce(c.outer_ss, 1, Elimination::kMatchDc);
  // second order: truncation of (angle, rate)
  const StateSpace angle_rate = WithRateOutput(c.outer_ss);
  c.hsv_angle_rate = HankelSingularValues(angle_rate);
  c.second_balanced = BalancedReduce(angle_rate, 2, Elimination::kTruncate);
  c.second_angle_tf = ToTransferFunction(c.second_balanced, 0);
  c.second_rate_tf = ToTransferFunction(c.second_balanced, 1);
  // second order from rise time and overshoot
  c.outer_step = StepInfo(c.outer_ss);
  c.rise_time = c.outer_step.rise_time;
  c.overshoot_pct = c.outer_step.overshoot_pct;
  if (params.seed_rounding) {
    c.rise_time = Round4(c.rise_time);
    c.overshoot_pct = Round4(c.overshoot_pct);
  }
  const double l = std::log(c.overshoot_pct / 100.0);
  c.wn = 1.8 / c.rise_time;
  c.zeta = std::abs(l) / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  if (params.seed_rounding) {
    c.wn = Round4(c.wn);
    c.zeta = Round4(c.zeta);
  }
  const double wn2 = c.wn * c.wn;
  c.second_design_tf =
      TransferFunction(Eigen::VectorXd::Constant(1, wn2),
                       Eigen::Vector3d(1.0, 2.0 * c.zeta * c.wn, wn2));
  c.second_design_canonical =
      WithRateOutput(ControllableCanonical(c.second_design_tf));
  // coordinates (phi, phidot) = C x
  c.second_design_output = Similarity(c.second_design_canonical,
                                      c.second_design_canonical.c.inverse());
  c.second_design_output.c = Eigen::MatrixXd::Identity(2, 2);
  // translational models and their discretisations
  c.six_state = SixStateModel(c.first_avg, c.first_avg, params.gravity);
  c.six_state_d = DiscretizeZoh(c.six_state, params.dt);
  c.eight_state = EightStateModel(c.wn, c.zeta, params.gravity);
  c.eight_state_d = DiscretizeZoh(c.eight_state, params.dt);
  // lqr
  const Eigen::MatrixXd q = params.q_diag.asDiagonal();
  const Eigen::MatrixXd r = params.r_diag.asDiagonal();
  c.lqr_continuous = Lqr(c.six_state.a, c.six_state.b, q, r);
  c.lqr_discrete = Dlqr(c.six_state_d.a, c.six_state_d.b, q, r);
  c.k_seed_convention = -c.lqr_continuous.k;
  return c;
}

const char* AttitudeModelName(int index) {
  static const char* kNames[kAttitudeModelCount] = {
      "full 4th order", "1st order truncated", "1st order averaged",
      "2nd order from stepinfo", "2nd order balanced truncation"};
  if (index < 0 || index >= kAttitudeModelCount) {
    throw pg::Error("AttitudeModelName: index out of range");
  }
  return kNames[index];
}

namespace {

// the five angle / set-point models compared in the seed's figures
std::vector<StateSpace> Models(const AttitudeChain& c) {
  StateSpace avg;
  avg.a = Eigen::MatrixXd::Constant(1, 1, -c.first_avg);
  avg.b = Eigen::MatrixXd::Constant(1, 1, c.first_avg);
  avg.c = Eigen::MatrixXd::Ones(1, 1);
  avg.d = Eigen::MatrixXd::Zero(1, 1);
  StateSpace second = c.second_design_output;
  second.c = second.c.topRows(1).eval();
  second.d = second.d.topRows(1).eval();
  StateSpace bal = c.second_balanced;
  bal.c = bal.c.topRows(1).eval();
  bal.d = bal.d.topRows(1).eval();
  return {c.outer_ss, c.first_balanced, avg, second, bal};
}

}  // namespace

AttitudeModelSeries AttitudeBode(const AttitudeChain& chain,
                                 const std::vector<double>& w) {
  AttitudeModelSeries out;
  for (const StateSpace& m : Models(chain)) out.bode.push_back(Bode(m, w));
  return out;
}

AttitudeModelSeries AttitudeStep(const AttitudeChain& chain, double t_final,
                                 double dt) {
  AttitudeModelSeries out;
  for (const StateSpace& m : Models(chain)) {
    const StepData sd = StepResponse(m, t_final, dt);
    out.t = sd.t;
    out.y.emplace_back(sd.y.col(0).data(), sd.y.col(0).data() + sd.y.rows());
  }
  return out;
}

double MaxDelayDifference(const BodeData& full, const BodeData& reduced) {
  if (full.w != reduced.w || full.w.empty()) {
    throw pg::Error("MaxDelayDifference: Bode data on different grids");
  }
  // largest phase gap and the frequency where it occurs
  double gap = -1.0, w_star = 0.0;
  for (size_t i = 0; i < full.w.size(); ++i) {
    const double d = std::abs(full.phase_deg[i] - reduced.phase_deg[i]);
    if (d > gap) {
      gap = d;
      w_star = full.w[i];
    }
  }
  return gap * kDegToRad / w_star;
}

Eigen::MatrixXd SimulateStateFeedback(const StateSpace& sys_d,
                                      const Eigen::MatrixXd& k,
                                      const Eigen::VectorXd& x0, int steps) {
  if (!sys_d.is_discrete()) {
    throw pg::Error("SimulateStateFeedback: needs a discrete system");
  }
  if (k.rows() != sys_d.inputs() || k.cols() != sys_d.states() ||
      x0.size() != sys_d.states() || steps < 0) {
    throw pg::Error("SimulateStateFeedback: dimension mismatch");
  }
  const Eigen::MatrixXd acl = sys_d.a - sys_d.b * k;
  Eigen::MatrixXd x(steps + 1, sys_d.states());
  Eigen::VectorXd xk = x0;
  for (int i = 0; i <= steps; ++i) {
    x.row(i) = xk.transpose();
    xk = acl * xk;
  }
  return x;
}

}  // namespace pg::linsys
