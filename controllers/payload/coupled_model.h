// Seed 001's rigid-body model, eq. (1), with the coupled system's mass and
// inertia: the state X = [phi, phi', theta, theta', psi, psi', x, x', y, y',
// z, z'] (ZYX Euler angles [rad] and their rates [rad/s]; position [m] and
// velocity [m/s] of the centre of mass, world frame, z up) driven by
// U = [U1, U2, U3, U4] (total thrust [N] along the frame z, moments [N m]
// about the frame axes). Also the rotor map of eq. (2) for one quadrotor.
#ifndef PG_CONTROLLERS_PAYLOAD_COUPLED_MODEL_H_
#define PG_CONTROLLERS_PAYLOAD_COUPLED_MODEL_H_

#include <Eigen/Dense>
#include <array>

#include "controllers/payload/payload_params.h"

namespace pg::payload {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec4 = Eigen::Vector4d;

enum StateIndex : int {
  kPhi = 0,
  kDPhi,
  kTheta,
  kDTheta,
  kPsi,
  kDPsi,
  kX,
  kDX,
  kY,
  kDY,
  kZ,
  kDZ
};

struct CoupledModel {
  double mass_kg = 1;
  std::array<double, 3> inertia_kg_m2{1, 1, 1};
  double rotor_inertia_kg_m2 = 0;  // jr (times the number of rotor sets)
  double gravity_m_s2 = 9.81;

  static CoupledModel From(const CoupledBody& b, int quads);

  // dX/dt of eq. (1) (with its y row read as cos(phi) sin(theta) sin(psi)
  // - sin(phi) cos(psi), and the gyroscopic sign of a rotor set whose
  // rotors 1 and 3 spin about +z); `omega_res` = -W1 + W2 - W3 + W4
  // [rad/s]; `dist` the disturbance accelerations of eq. (1)
  // [wx, wy, wz, wphi, wtheta, wpsi] (m/s^2, rad/s^2).
  Vec12 Derivative(const Vec12& x, const Vec4& u, double omega_res,
                   const Eigen::Matrix<double, 6, 1>& dist =
                       Eigen::Matrix<double, 6, 1>::Zero()) const;
  // d Derivative / dX (the EKBF's F of eq. (11)).
  Mat12 Jacobian(const Vec12& x, const Vec4& u, double omega_res) const;
  // Jacobian(x, u, omega_res) * p, using its sparsity (about 1/4 the work).
  Mat12 JacobianTimes(const Vec12& x, const Vec4& u, double omega_res,
                      const Mat12& p) const;
};

// Eq. (2) for one quadrotor: [F, Mx, My, Mz] from rotor speeds [rad/s].
Vec4 WrenchFromRotorSpeeds(const QuadParams& q, const std::array<double, 4>& w);
// Eq. (2) inverted. Where a rotor would leave its speed range, roll and
// pitch come first (scaled down together if they cannot fit at all), the
// collective thrust moves until they fit, and the yaw moment gets what
// room is left.
std::array<double, 4> RotorSpeedsForWrench(const QuadParams& q,
                                           const Vec4& wrench);
// -W1 + W2 - W3 + W4
inline double ResidualSpeed(const std::array<double, 4>& w) {
  return -w[0] + w[1] - w[2] + w[3];
}

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_COUPLED_MODEL_H_
