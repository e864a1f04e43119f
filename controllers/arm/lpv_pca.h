// Seed 004's parameter-set mapping by principal component analysis:
// data matrix Xi = [theta(rho^1) ... theta(rho^m)] over the scheduling set,
// row-wise normalisation N (zero mean, unit standard deviation), SVD
// Xi^n = [Us Un] Sigma V^T, reduced parameters phi = Us^T N(theta) (4) and
// theta_hat = N^-1(Us phi) (6). phi's box is its range over the data.
#ifndef PG_CONTROLLERS_ARM_LPV_PCA_H_
#define PG_CONTROLLERS_ARM_LPV_PCA_H_

#include <Eigen/Core>

#include "controllers/arm/lpv_model.h"

namespace pg::arm {

struct PcaMapping {
  Theta mean = Theta::Zero(), scale = Theta::Ones();
  Eigen::MatrixXd us;                // 16 x k
  Eigen::VectorXd singular_values;   // all 16, decreasing
  Eigen::VectorXd phi_min, phi_max;  // box of phi over the data

  int components() const { return static_cast<int>(us.cols()); }
  Eigen::VectorXd Phi(const Theta& theta) const;
  Theta ThetaHat(const Eigen::VectorXd& phi) const;
  // sum of the kept sigma_i over all (the seed's "accuracy"), and of the
  // kept sigma_i^2 over all (variance explained)
  double accuracy() const;
  double variance_kept() const;
};

// theta at a grid of `per_axis` points on each of the five scheduling
// axes (per_axis^5 columns)
Eigen::MatrixXd ThetaData(const LpvArmConstants& b,
                          const SchedulingBounds& bounds, int per_axis);
// throws std::invalid_argument unless 1 <= k <= 16 and data has columns
PcaMapping BuildPca(const Eigen::MatrixXd& data, int k);

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_PCA_H_
