// The Crazyflie attitude-loop analysis chain of reference document 000
// ("MPC/LQR for cooperative hunting in 3D with Crazyflie 2.1"):
//   rate PID + plant 1/s -> inner closed loop; attitude PID + inner loop +
//   1/s -> outer closed loop (angle / angle set-point, 4th order); Hankel
//   singular values; first-order balanced truncation and its averaged form;
//   second-order balanced truncation of (angle, rate); second-order design
//   from rise time and overshoot; 6- and 8-state translational models,
//   their ZOH discretisations and the LQR gain.
// Units: angles in degrees, rates in deg/s, positions in m, time in s.
// The plant is the seed's abstraction "PWM -> angular acceleration" with unit
// gain: rate = (1/s) u_pid. Inertia and motor maps do not enter (the seed's
// inner loop 0.7143 s^2 + 71.43 s + 142.9 fixes the plant gain to 1).
#ifndef PG_LINSYS_ATTITUDE_CHAIN_H_
#define PG_LINSYS_ATTITUDE_CHAIN_H_

#include <Eigen/Dense>
#include <vector>

#include "src/linsys/riccati.h"
#include "src/linsys/state_space.h"
#include "src/linsys/step_metrics.h"
#include "src/linsys/transfer_function.h"

namespace pg::linsys {

// One PID of the Crazyflie cascade. The integral limit (deg s for the
// attitude loop, deg for the rate loop in the firmware's units) is recorded
// but does not enter the linear analysis: it only clips large errors.
struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double integral_limit = 0.0;
};

struct AttitudeChainParams {
  PidGains rate{250.0, 500.0, 2.5, 33.3};  // firmware roll/pitch rate PID
  PidGains attitude{6.0, 3.0, 0.0, 20.0};  // firmware roll/pitch angle PID
  double plant_gain = 1.0;  // rate = plant_gain / s * u (seed: 1)
  double gravity = 9.81;    // m/s^2 (the seed's 0.001665 needs 9.81)
  double dt = 0.01;         // s, ZOH sample time
  // LQR weights on x = (x, y, xdot, ydot, phi, theta), u = (u_phi, u_theta)
  Eigen::VectorXd q_diag =
      (Eigen::VectorXd(6) << 1, 1, 1, 1, 0.01, 0.01).finished();
  Eigen::VectorXd r_diag = Eigen::Vector2d(0.01, 0.01);
  // Reproduce the seed's hand-carried rounding in the second-order design:
  // rise time and overshoot rounded to the 4 decimals MATLAB printed, and
  // wn and zeta rounded to 4 decimals before the transfer function is formed.
  bool seed_rounding = false;
};

struct AttitudeChain {
  AttitudeChainParams params;
  // loops (monic denominators)
  TransferFunction rate_pid{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)};
  TransferFunction attitude_pid = rate_pid;
  TransferFunction inner_closed_loop = rate_pid;  // rate / rate set-point
  TransferFunction outer_closed_loop = rate_pid;  // angle / angle set-point
  std::vector<std::complex<double>> inner_poles, outer_poles;
  StateSpace outer_ss;  // controllable canonical form of the outer loop
  Eigen::VectorXd hsv;  // Hankel singular values of angle / set-point
  // first order: balanced truncation to 1 state
  StateSpace first_balanced;             // 1 state, the seed's "A, B, C"
  TransferFunction first_tf = rate_pid;  // b / (s + a)
  double first_a = 0.0;                  // phi' = -first_a phi + first_b u
  double first_b = 0.0;
  double first_avg = 0.0;     // (first_a + first_b) / 2
  StateSpace first_match_dc;  // residualised alternative (DC gain 1)
  // second order: balanced truncation of the 2-output (angle, rate) system
  Eigen::VectorXd hsv_angle_rate;
  StateSpace second_balanced;  // 2 states, outputs (angle, rate)
  TransferFunction second_angle_tf = rate_pid;
  TransferFunction second_rate_tf = rate_pid;
  // second order designed from the outer loop's step response
  StepMetrics outer_step;  // exact stepinfo of the outer loop
  double rise_time = 0.0, overshoot_pct = 0.0;  // values used below
  double wn = 0.0;                              // 1.8 / rise_time, rad/s
  double zeta = 0.0;  // |ln(Mp/100)| / sqrt(pi^2 + ln^2(Mp/100))
  TransferFunction second_design_tf = rate_pid;  // wn^2/(s^2+2 zeta wn s+wn^2)
  StateSpace second_design_canonical;  // companion form, outputs (angle, rate)
  StateSpace second_design_output;     // state (phi, phidot): C A C^-1, C B
  // translational models (state order as in the seed)
  StateSpace six_state;    // (x, y, xd, yd, phi, theta), first-order attitude
  StateSpace six_state_d;  // ZOH, dt
  StateSpace eight_state;  // (x, y, xd, yd, phi, theta, phid, thetad)
  StateSpace eight_state_d;
  // LQR on the 6-state model. The seed's printed gain is the continuous one
  // (u = K_lqr x with K_lqr = -lqr.k); lqr_discrete is dlqr on six_state_d.
  LqrResult lqr_continuous;
  LqrResult lqr_discrete;
  Eigen::MatrixXd k_seed_convention;  // -lqr_continuous.k
};

AttitudeChain ComputeAttitudeChain(const AttitudeChainParams& params = {});

// x'' = g theta, y'' = -g phi (small angles, g in m/s^2 times pi/180 since
// angles are in degrees) with phi' = -a phi + b u_phi (same for theta).
StateSpace SixStateModel(double a, double b, double gravity);
// As above with phi'' = -wn^2 phi - 2 zeta wn phi' + wn^2 u_phi.
StateSpace EightStateModel(double wn, double zeta, double gravity);

// Full outer loop vs reduced models, for plots. Each series is one model.
struct AttitudeModelSeries {
  std::vector<BodeData> bode;          // when filled by AttitudeBode
  std::vector<std::vector<double>> y;  // when filled by AttitudeStep
  std::vector<double> t;               // s
};
// Model order in both: 0 full outer loop, 1 first-order truncated,
// 2 first-order averaged, 3 second-order design, 4 second-order balanced
// (angle output).
constexpr int kAttitudeModelCount = 5;
const char* AttitudeModelName(int index);
AttitudeModelSeries AttitudeBode(const AttitudeChain& chain,
                                 const std::vector<double>& w);
AttitudeModelSeries AttitudeStep(const AttitudeChain& chain, double t_final,
                                 double dt);

// The seed's "max difference in time delay": max over w of the phase gap
// |phase_full - phase_reduced| (deg) is taken, and converted to a delay at
// the frequency w* where it occurs: gap * pi / 180 / w*. Seconds.
double MaxDelayDifference(const BodeData& full, const BodeData& reduced);

// Regulation from x0 under u = -K x on a discrete system (e.g. six_state_d
// with lqr_continuous.k, as the seed's closed-loop figures). Row k of the
// result is x[k], k = 0..steps.
Eigen::MatrixXd SimulateStateFeedback(const StateSpace& sys_d,
                                      const Eigen::MatrixXd& k,
                                      const Eigen::VectorXd& x0, int steps);

}  // namespace pg::linsys

#endif  // PG_LINSYS_ATTITUDE_CHAIN_H_
