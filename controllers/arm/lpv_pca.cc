#include "controllers/arm/lpv_pca.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace pg::arm {

Eigen::VectorXd PcaMapping::Phi(const Theta& theta) const {
  const Theta n = (theta - mean).cwiseQuotient(scale);
  return us.transpose() * n;
}

Theta PcaMapping::ThetaHat(const Eigen::VectorXd& phi) const {
  return (us * phi).cwiseProduct(scale) + mean;
}

double PcaMapping::accuracy() const {
  return singular_values.head(components()).sum() / singular_values.sum();
}

double PcaMapping::variance_kept() const {
  return singular_values.head(components()).squaredNorm() /
         singular_values.squaredNorm();
}

Eigen::MatrixXd ThetaData(const LpvArmConstants& b,
                          const SchedulingBounds& bounds, int per_axis) {
  if (per_axis < 2) throw std::invalid_argument("ThetaData: per_axis < 2");
  int m = 1;
  for (int i = 0; i < 5; ++i) m *= per_axis;
  Eigen::MatrixXd data(16, m);
  for (int c = 0; c < m; ++c) {
    Vector5 rho;
    int k = c;
    for (int i = 0; i < 5; ++i, k /= per_axis) {
      const double f = static_cast<double>(k % per_axis) / (per_axis - 1);
      rho[i] = bounds.lo[i] + f * (bounds.hi[i] - bounds.lo[i]);
    }
    data.col(c) = AffineParameters(b, rho);
  }
  return data;
}

PcaMapping BuildPca(const Eigen::MatrixXd& data, int k) {
  if (data.rows() != 16 || data.cols() < 2 || k < 1 || k > 16) {
    throw std::invalid_argument("BuildPca: needs 16 x m data and 1 <= k <= 16");
  }
  PcaMapping p;
  p.mean = data.rowwise().mean();
  Eigen::MatrixXd n = data.colwise() - p.mean;
  for (int i = 0; i < 16; ++i) {
    const double sd = std::sqrt(n.row(i).squaredNorm() / (data.cols() - 1));
    // a constant row (no spread) stays unscaled
    p.scale[i] = sd > 1e-12 * (1 + std::abs(p.mean[i])) ? sd : 1.0;
    n.row(i) /= p.scale[i];
  }
  // left singular vectors and values of n from the 16 x 16 n n^T
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(n * n.transpose());
  p.singular_values = eig.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
  p.us = eig.eigenvectors().rowwise().reverse().leftCols(k);
  // a fixed sign per component (largest entry positive): bit-identical
  // mappings whatever the SVD's sign choice
  for (int j = 0; j < k; ++j) {
    Eigen::Index i;
    p.us.col(j).cwiseAbs().maxCoeff(&i);
    if (p.us(i, j) < 0) p.us.col(j) *= -1;
  }
  const Eigen::MatrixXd phi = p.us.transpose() * n;
  p.phi_min = phi.rowwise().minCoeff();
  p.phi_max = phi.rowwise().maxCoeff();
  return p;
}

}  // namespace pg::arm
