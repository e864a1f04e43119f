// Reactive collision avoidance from Olfati-Saber, "Flocking for multi-agent
// dynamic systems: algorithms and theory" (IEEE TAC 2006), as seed 000
// writes it:
//   u_i = c1 sum_j phi_beta(||q_j - q_i||_sigma) n_ij
//       + c2 sum_j b_ij (p_j - p_i),
//   b_ij = rho_h(||q_j - q_i||_sigma / d_beta), n_ij = sigma_eps(q_j - q_i),
// a purely repulsive term (phi_beta <= 0: away from agent j) and a velocity
// consensus term (same direction as agent j), both zero beyond d'. q are
// positions [m], p velocities [m/s], u an acceleration correction [m/s^2]
// (world frame). phi_alpha, the paper's attractive/repulsive pair action,
// is provided as well.
#ifndef CONTROLLERS_HUNTING_FLOCKING_H_
#define CONTROLLERS_HUNTING_FLOCKING_H_

#include <Eigen/Dense>
#include <vector>

namespace pg::hunt {

// sigma-norm ||z||_sigma = (sqrt(1 + eps ||z||^2) - 1) / eps (smooth at 0).
double SigmaNorm(const Eigen::Vector3d& z, double eps);
double SigmaNorm(double z_norm, double eps);
// its gradient sigma_eps(z) = z / sqrt(1 + eps ||z||^2)
Eigen::Vector3d SigmaGrad(const Eigen::Vector3d& z, double eps);
// bump rho_h(z): 1 on [0, h), (1 + cos(pi (z - h) / (1 - h))) / 2 on [h, 1],
// 0 otherwise; 0 < h < 1.
double Bump(double z, double h);
// sigma_1(z) = z / sqrt(1 + z^2)
double Sigma1(double z);
// uneven sigmoid phi(z) = ((a + b) sigma_1(z + c) + (a - b)) / 2,
// c = |a - b| / sqrt(4 a b), so phi(0) = 0; 0 < a <= b.
double PhiSigmoid(double z, double a, double b);
// phi_alpha(z) = rho_h(z / r_alpha) phi(z - d_alpha) (sigma-norm units)
double PhiAlpha(double z, double d_alpha, double r_alpha, double h, double a,
                double b);
// phi_beta(z) = rho_h(z / d_beta) (sigma_1(z - d_beta) - 1): < 0 below
// d_beta, 0 from d_beta on
double PhiBeta(double z, double d_beta, double h);

struct FlockingParams {
  double d = 0.4;    // d': physical avoidance distance [m]
  double eps = 0.1;  // sigma-norm parameter [1/m]
  double h = 0.9;    // bump plateau of phi_beta and b_ij (paper: h_beta 0.9)
  // repulsion gain [1/s^2]: n_ij is ~ the offset in metres at these ranges
  // (|n_ij| < |q_j - q_i|) and -2 < phi_beta < 0, so c1 acts like a spring
  // stiffness; 10 gives ~3 m/s^2 at 0.3 m
  double c1 = 10.0;
  double c2 = 1.0;  // velocity consensus gain [1/s]
  // vertical distances are divided by this before the norm (1: the seed's
  // sphere; > 1 an ellipsoid that reaches further up and down, for
  // downwash); the correction is mapped back to world axes
  double z_scale = 1.0;
  double max_accel = 3.0;  // |u_i| clamp [m/s^2], 0 for none
};

// Correction u_i for every agent (same order as q). Throws pg::Error for
// size mismatch or bad parameters.
std::vector<Eigen::Vector3d> FlockingCorrection(
    const std::vector<Eigen::Vector3d>& q,
    const std::vector<Eigen::Vector3d>& p, const FlockingParams& params = {});

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_FLOCKING_H_
