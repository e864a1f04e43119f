// The quadrotor model of seed 003 (eqs. 154-169) with its numeric
// coefficients, as an ODE independent of MuJoCo (the reference plant).
//
// State x (eq. after 153): x1 = phi, x2 = dphi, x3 = theta, x4 = dtheta,
// x5 = psi, x6 = dpsi (rad, rad/s; Euler rates taken equal to body rates,
// eq. 144), x7 = z, x8 = dz, x9 = x, x10 = dx, x11 = y, x12 = dy (m, m/s;
// the seed's vehicle frame, z down: gravity is +9.8 in dz). Inputs u1 = F
// (total thrust, N), u2..u4 = roll, pitch, yaw torques (N m). Zero-based
// indices below: x[0] is x1.
//   dx2  = c_roll x4 x6 + b_roll u2        (c = (Jy - Jz)/Jx, b = 1/Jx)
//   dx4  = c_pitch x2 x6 + b_pitch u3
//   dx6  = c_yaw x2 x4 + b_yaw u4
//   dx7  = x8 + theta1,  dx8 = g - k cos x1 cos x3 u1 + theta2   (k = 1/m)
//   dx10 = -k (cos x1 sin x3 cos x5 + sin x1 sin x5) u1
//   dx12 = -k (cos x1 sin x3 sin x5 - sin x1 cos x5) u1
// Disturbances (eq. 8): sum_j q_j theta_j(t), theta_1 = theta_2 =
// amplitude sin t; the seed's q_1 = e7, q_2 = e8 (they act on z only).
// Outputs (166-169): h1 = x9 + x10, h2 = x1 + x2, h3 = x3 + x4, h4 = x5 + x6.
#ifndef PG_CONTROLLERS_FL_LQR_SEED_QUAD_H_
#define PG_CONTROLLERS_FL_LQR_SEED_QUAD_H_

#include <Eigen/Dense>

namespace pg::fl_lqr {

using State = Eigen::Matrix<double, 12, 1>;
using Input = Eigen::Vector4d;
using Output = Eigen::Vector4d;

struct SeedQuadParams {
  double roll_coupling = -20.52;  // (Jy - Jz)/Jx
  double roll_gain = 100.0;       // 1/Jx, 1/(kg m^2)
  double pitch_coupling = 19.07;  // (Jz - Jx)/Jy
  double pitch_gain = 92.59;      // 1/Jy
  double yaw_coupling = -0.0037;  // (Jx - Jy)/Jz
  double yaw_gain = 4.629;        // 1/Jz
  double gravity = 9.8;           // m/s^2
  double thrust_gain = 0.556;     // 1/m, 1/kg
  // disturbance directions q_1*, q_2* (columns) and theta_j amplitude
  Eigen::Matrix<double, 12, 2> q = SeedDisturbanceDirections();
  double disturbance_amplitude = 1.0;

  static Eigen::Matrix<double, 12, 2> SeedDisturbanceDirections();
};

// The seed's initial state (eq. 170).
State SeedInitialState();

// dx/dt at time t (s) for input u.
State Derivative(const SeedQuadParams& p, double t, const State& x,
                 const Input& u);
// h(x), eqs. 166-169.
Output Outputs(const State& x);
// Delta_1 = cos x1 sin x3 cos x5 + sin x1 sin x5 (eq. 183).
double Delta1(const State& x);

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_SEED_QUAD_H_
