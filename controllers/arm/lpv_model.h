// Seed 004's quasi-LPV model of the arm's first three joints,
//   x' = A(theta) x + B(theta) u,  y = C x,  C = [I3 0],
// x = [q1, q2, q3~, qd1, qd2, qd3~] (rad, rad/s), q3~ = q2 + q3 the
// absolute forearm angle, u = joint torques [tau1, tau2, tau3] (N m).
// Scheduling rho = [q2, q3~, qd1, qd2, qd3~], the nine LFT parameters
// delta = [cos rho1, cos rho2, sin rho1, sin rho2, rho3, rho4, rho5,
// sinc rho1, sinc rho2] and the sixteen affine parameters theta_1..16 in
// the seed's places of A and B (docs/LPV.md):
//   A = [0 I3; 0 Ath], Ath rows [0 0 0 th1 0 0], [0 th2 th3 th4 th5 th6],
//   [0 th7 ... th11]; B = [0; diag-blocks th12 | [th13 th14; th15 th16]].
// The constants b_i are identified from MuJoCo's own mass matrix and bias
// (mj_fullM, qfrc_bias) of our MJCF arm with q4..q6 held at a pose.
#ifndef PG_CONTROLLERS_ARM_LPV_MODEL_H_
#define PG_CONTROLLERS_ARM_LPV_MODEL_H_

#include <Eigen/Core>

#include "controllers/arm/joint_controller.h"
#include "src/sim/model.h"

namespace pg::arm {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector9 = Eigen::Matrix<double, 9, 1>;
using Theta = Eigen::Matrix<double, 16, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix63 = Eigen::Matrix<double, 6, 3>;

// The arm's dynamic constants in coordinates p = [q1, q2, q3~]:
//   M11 = b5 + b6 cos^2 q2 + b7 cos^2 q3~ + b3 sin q2 sin q3~      (kg m^2)
//   M22 = m22, M33 = m33, M23 = m23 + a23 cos(q2 - q3~), M12 = M13 = 0
//   gravity bias g_p = [0, -g2 sin q2, -g3 sin q3~]                (N m)
//   joint damping d1..d3 (N m s/rad), in joint coordinates
struct LpvArmConstants {
  double b3 = 0, b5 = 0, b6 = 0, b7 = 0;
  double m22 = 0, m33 = 0, m23 = 0, a23 = 0;
  double g2 = 0, g3 = 0;
  double d1 = 0, d2 = 0, d3 = 0;
  // largest residual of the identification over its samples (kg m^2, N m)
  double mass_residual = 0, gravity_residual = 0;
};

// Identifies the constants from MuJoCo at `samples` random (q1, q2, q3)
// within the joint ranges, q4..q6 at `wrist` (rad), qd = 0. Throws
// pg::Error if the arm is missing.
LpvArmConstants IdentifyLpvConstants(const mjModel* m,
                                     const Eigen::Vector3d& wrist,
                                     int samples = 64);

// The seed's scheduling bounds (its table "Bounds on scheduling signals"):
// q2 in [-90, 90] deg, q3~ in [-190, 135] deg, rates 180 / 180 / 360 deg/s.
struct SchedulingBounds {
  Vector5 lo, hi;  // rad, rad/s
  static SchedulingBounds Seed();
};

Vector9 LftParameters(const Vector5& rho);
Theta AffineParameters(const LpvArmConstants& b, const Vector5& rho);
Matrix6 StateMatrix(const Theta& th);
Matrix63 InputMatrix(const Theta& th);
// x = [q1, q2, q3~, qd1, qd2, qd3~] from the arm's joint state
Vector6 LpvState(const JointState& s);
// x' of the LPV model at x and joint torques u (N m)
Vector6 LpvDerivative(const LpvArmConstants& b, const Vector6& x,
                      const Eigen::Vector3d& u);

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_MODEL_H_
