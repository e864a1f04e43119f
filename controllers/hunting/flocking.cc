#include "controllers/hunting/flocking.h"

#include <cmath>
#include <numbers>

#include "src/sim/error.h"

namespace pg::hunt {

double SigmaNorm(double z_norm, double eps) {
  return (std::sqrt(1.0 + eps * z_norm * z_norm) - 1.0) / eps;
}

double SigmaNorm(const Eigen::Vector3d& z, double eps) {
  return SigmaNorm(z.norm(), eps);
}

Eigen::Vector3d SigmaGrad(const Eigen::Vector3d& z, double eps) {
  return z / std::sqrt(1.0 + eps * z.squaredNorm());
}

double Bump(double z, double h) {
  if (z < 0.0) return 0.0;
  if (z < h) return 1.0;
  if (z <= 1.0)
    return 0.5 * (1.0 + std::cos(std::numbers::pi * (z - h) / (1.0 - h)));
  return 0.0;
}

double Sigma1(double z) { return z / std::sqrt(1.0 + z * z); }

double PhiSigmoid(double z, double a, double b) {
  const double c = std::abs(a - b) / std::sqrt(4.0 * a * b);
  return 0.5 * ((a + b) * Sigma1(z + c) + (a - b));
}

double PhiAlpha(double z, double d_alpha, double r_alpha, double h, double a,
                double b) {
  return Bump(z / r_alpha, h) * PhiSigmoid(z - d_alpha, a, b);
}

double PhiBeta(double z, double d_beta, double h) {
  return Bump(z / d_beta, h) * (Sigma1(z - d_beta) - 1.0);
}

std::vector<Eigen::Vector3d> FlockingCorrection(
    const std::vector<Eigen::Vector3d>& q,
    const std::vector<Eigen::Vector3d>& p, const FlockingParams& params) {
  if (q.size() != p.size())
    throw pg::Error("FlockingCorrection: q and p sizes differ");
  if (!(params.d > 0 && params.eps > 0 && params.h > 0 && params.h < 1 &&
        params.z_scale > 0)) {
    throw pg::Error(
        "FlockingCorrection: need d > 0, eps > 0, 0 < h < 1, z_scale > 0");
  }
  const double d_beta = SigmaNorm(params.d, params.eps);
  // scaled coordinates: z divided by z_scale
  const Eigen::Vector3d s(1.0, 1.0, 1.0 / params.z_scale);
  std::vector<Eigen::Vector3d> u(q.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < q.size(); ++i) {
    for (size_t j = 0; j < q.size(); ++j) {
      if (i == j) continue;
      const Eigen::Vector3d dq = (q[j] - q[i]).cwiseProduct(s);
      const double z = SigmaNorm(dq, params.eps);
      if (z >= d_beta) continue;  // outside the neighbourhood: both terms 0
      const Eigen::Vector3d n = SigmaGrad(dq, params.eps).cwiseProduct(s);
      u[i] += params.c1 * PhiBeta(z, d_beta, params.h) * n;
      u[i] += params.c2 * Bump(z / d_beta, params.h) * (p[j] - p[i]);
    }
    if (params.max_accel > 0.0 && u[i].norm() > params.max_accel) {
      u[i] *= params.max_accel / u[i].norm();
    }
  }
  return u;
}

}  // namespace pg::hunt
