#include "controllers/arm/lpv_checks.h"

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace pg::arm {

FrozenPoles ClosedLoopPoles(const LpvDesign& d, const Theta& theta) {
  const Eigen::VectorXcd ev =
      Eigen::EigenSolver<AugMatrix>(d.ClosedLoop(theta), false).eigenvalues();
  FrozenPoles p{-1e300, 0};
  for (const auto& l : ev) {
    p.max_real = std::max(p.max_real, l.real());
    p.max_abs = std::max(p.max_abs, std::abs(l));
  }
  return p;
}

double LyapunovRate(const LpvDesign& d, const Theta& theta) {
  const AugMatrix p = d.x.inverse();
  const AugMatrix a = d.ClosedLoop(theta);
  const AugMatrix q = p * a + a.transpose() * p;
  const double qmax =
      Eigen::SelfAdjointEigenSolver<AugMatrix>(q).eigenvalues().maxCoeff();
  const double pmax =
      Eigen::SelfAdjointEigenSolver<AugMatrix>(p).eigenvalues().maxCoeff();
  return qmax / pmax;
}

std::vector<double> SigmaMax(const LpvDesign& d, const Theta& theta,
                             const std::vector<double>& omega) {
  const AugmentedPlant p = Augment(theta, d.options);
  const auto k = d.Gain(d.ClampedPhi(theta));
  const Eigen::MatrixXcd a = d.ClosedLoop(theta).cast<std::complex<double>>();
  const Eigen::MatrixXcd b = p.b1.cast<std::complex<double>>();
  const Eigen::MatrixXcd c = (p.c1 + p.d12 * k).cast<std::complex<double>>();
  std::vector<double> s;
  for (double w : omega) {
    const Eigen::MatrixXcd jw =
        std::complex<double>(0, w) *
        Eigen::MatrixXcd::Identity(kAugStates, kAugStates);
    const Eigen::MatrixXcd t = c * (jw - a).partialPivLu().solve(b);
    s.push_back(Eigen::JacobiSVD<Eigen::MatrixXcd>(t).singularValues()[0]);
  }
  return s;
}

std::vector<double> LogFrequencies(double lo, double hi, int n) {
  std::vector<double> w;
  for (int i = 0; i < n; ++i)
    w.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return w;
}

std::vector<Vector5> SchedulingGrid(const SchedulingBounds& b, int per_axis) {
  int m = 1;
  for (int i = 0; i < 5; ++i) m *= per_axis;
  std::vector<Vector5> g;
  for (int c = 0; c < m; ++c) {
    Vector5 rho;
    int k = c;
    for (int i = 0; i < 5; ++i, k /= per_axis) {
      const double f = static_cast<double>(k % per_axis) / (per_axis - 1);
      rho[i] = b.lo[i] + f * (b.hi[i] - b.lo[i]);
    }
    g.push_back(rho);
  }
  return g;
}

}  // namespace pg::arm
