#include "src/linsys/discretize.h"

#include <cmath>

#include "src/sim/error.h"

namespace pg::linsys {

Eigen::MatrixXd MatrixExp(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw pg::Error("MatrixExp: matrix not square");
  const Eigen::Index n = m.rows();
  if (!m.allFinite()) throw pg::Error("MatrixExp: non-finite entry");
  // scale so that the 1-norm is at most 1/2
  const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5)
    squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::MatrixXd x = m / std::ldexp(1.0, squarings);
  // diagonal pade: c_k = c_{k-1} (q - k + 1) / (k (2q - k + 1))
  constexpr int kQ = 8;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd num = eye, den = eye, power = eye;
  double c = 1.0;
  for (int k = 1; k <= kQ; ++k) {
    c *= static_cast<double>(kQ - k + 1) / (k * (2 * kQ - k + 1));
    power = power * x;
    num += c * power;
    den += ((k % 2 == 0) ? c : -c) * power;
  }
  Eigen::MatrixXd e = den.partialPivLu().solve(num);
  // undo the scaling
  for (int i = 0; i < squarings; ++i) e = e * e;
  return e;
}

StateSpace DiscretizeZoh(const StateSpace& sys, double dt) {
  sys.Validate();
  if (sys.is_discrete()) throw pg::Error("DiscretizeZoh: system is discrete");
  if (!(dt > 0.0)) {
    throw pg::Error("DiscretizeZoh: dt must be > 0, got " + std::to_string(dt));
  }
  const int n = sys.states(), m = sys.inputs();
  // augmented matrix [A B; 0 0] dt
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = sys.a * dt;
  aug.topRightCorner(n, m) = sys.b * dt;
  const Eigen::MatrixXd e = MatrixExp(aug);
  StateSpace out;
  out.a = e.topLeftCorner(n, n);
  out.b = e.topRightCorner(n, m);
  out.c = sys.c;
  out.d = sys.d;
  out.ts = dt;
  return out;
}

}  // namespace pg::linsys
