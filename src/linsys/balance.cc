#include "src/linsys/balance.h"

#include <cmath>
#include <complex>

#include "src/sim/error.h"

namespace pg::linsys {
namespace {

using Complex = std::complex<double>;

void RequireStableContinuous(const StateSpace& sys, const char* who) {
  sys.Validate();
  if (sys.is_discrete()) {
    throw pg::Error(std::string(who) + ": continuous-time systems only");
  }
  if (!IsStable(sys)) {
    throw pg::Error(std::string(who) + ": system is not asymptotically stable");
  }
}

}  // namespace

Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a,
                              const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || q.rows() != n || q.cols() != n) {
    throw pg::Error("SolveLyapunov: A and Q must be square of equal size");
  }
  if (n == 0) return Eigen::MatrixXd::Zero(0, 0);
  // a = u t u^H, then t y + y t^H = -u^H q u
  Eigen::ComplexSchur<Eigen::MatrixXcd> schur(a.cast<Complex>());
  if (schur.info() != Eigen::Success) {
    throw pg::Error("SolveLyapunov: Schur decomposition failed");
  }
  const Eigen::MatrixXcd& t = schur.matrixT();
  const Eigen::MatrixXcd& u = schur.matrixU();
  const Eigen::MatrixXcd f = u.adjoint() * q.cast<Complex>() * u;
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(n, n);
  // column j couples only to columns k > j through t^H
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    Eigen::VectorXcd rhs = -f.col(j);
    for (Eigen::Index k = j + 1; k < n; ++k)
      rhs -= std::conj(t(j, k)) * y.col(k);
    Eigen::MatrixXcd m = t;
    m.diagonal().array() += std::conj(t(j, j));
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::abs(m(i, i)) < 1e-14 * (1.0 + t.cwiseAbs().maxCoeff())) {
        throw pg::Error(
            "SolveLyapunov: A has eigenvalues with lambda_i + conj(lambda_j) "
            "= 0; no unique solution");
      }
    }
    y.col(j) = m.triangularView<Eigen::Upper>().solve(rhs);
  }
  Eigen::MatrixXd x = (u * y * u.adjoint()).real();
  if ((q - q.transpose()).norm() <= 1e-14 * (1.0 + q.norm())) {
    x = (0.5 * (x + x.transpose())).eval();
  }
  return x;
}

Eigen::MatrixXd ControllabilityGramian(const StateSpace& sys) {
  RequireStableContinuous(sys, "ControllabilityGramian");
  return SolveLyapunov(sys.a, sys.b * sys.b.transpose());
}

Eigen::MatrixXd ObservabilityGramian(const StateSpace& sys) {
  RequireStableContinuous(sys, "ObservabilityGramian");
  return SolveLyapunov(sys.a.transpose(), sys.c.transpose() * sys.c);
}

BalancedRealization Balance(const StateSpace& sys) {
  const Eigen::MatrixXd wc = ControllabilityGramian(sys);
  const Eigen::MatrixXd wo = ObservabilityGramian(sys);
  // cholesky factors wc = lc lc^T, wo = lo lo^T
  Eigen::LLT<Eigen::MatrixXd> llt_c(wc), llt_o(wo);
  if (llt_c.info() != Eigen::Success || llt_o.info() != Eigen::Success) {
    throw pg::Error(
        "Balance: a gramian is not positive definite; the system is not "
        "minimal (remove uncontrollable/unobservable states first)");
  }
  const Eigen::MatrixXd lc = llt_c.matrixL();
  const Eigen::MatrixXd lo = llt_o.matrixL();
  // svd of lo^T lc = U S V^T gives T = lc V S^-1/2, T^-1 = S^-1/2 U^T lo^T
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      lo.transpose() * lc, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s.minCoeff() > 1e-12 * s.maxCoeff())) {
    throw pg::Error(
        "Balance: a Hankel singular value is numerically zero; the system is "
        "not minimal");
  }
  const Eigen::VectorXd s_isqrt = s.array().rsqrt();
  Eigen::MatrixXd t = lc * svd.matrixV() * s_isqrt.asDiagonal();
  Eigen::MatrixXd t_inv =
      s_isqrt.asDiagonal() * svd.matrixU().transpose() * lo.transpose();
  // sign convention: first column of the balanced B is non-negative
  const Eigen::VectorXd bz = t_inv * sys.b.col(0);
  for (Eigen::Index i = 0; i < bz.size(); ++i) {
    if (bz[i] < 0.0) {
      t.col(i) *= -1.0;
      t_inv.row(i) *= -1.0;
    }
  }
  BalancedRealization out;
  out.sys = sys;
  out.sys.a = t_inv * sys.a * t;
  out.sys.b = t_inv * sys.b;
  out.sys.c = sys.c * t;
  out.hsv = s;
  out.t = t;
  out.t_inv = t_inv;
  return out;
}

Eigen::VectorXd HankelSingularValues(const StateSpace& sys) {
  return Balance(sys).hsv;
}

StateSpace BalancedReduce(const StateSpace& sys, int r, Elimination method) {
  const int n = sys.states();
  if (r < 1 || r > n) {
    throw pg::Error("BalancedReduce: order " + std::to_string(r) +
                    " outside 1.." + std::to_string(n));
  }
  const StateSpace bal = Balance(sys).sys;
  if (r == n) return bal;
  const int e = n - r;
  const Eigen::MatrixXd a11 = bal.a.topLeftCorner(r, r);
  const Eigen::MatrixXd a12 = bal.a.topRightCorner(r, e);
  const Eigen::MatrixXd a21 = bal.a.bottomLeftCorner(e, r);
  const Eigen::MatrixXd a22 = bal.a.bottomRightCorner(e, e);
  const Eigen::MatrixXd b1 = bal.b.topRows(r), b2 = bal.b.bottomRows(e);
  const Eigen::MatrixXd c1 = bal.c.leftCols(r), c2 = bal.c.rightCols(e);
  StateSpace out = bal;
  if (method == Elimination::kTruncate) {
    out.a = a11;
    out.b = b1;
    out.c = c1;
    return out;
  }
  // residualise: x2' = 0 gives x2 = -A22^-1 (A21 x1 + B2 u)
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a22);
  if (!lu.isInvertible()) throw pg::Error("BalancedReduce: A22 is singular");
  out.a = a11 - a12 * lu.solve(a21);
  out.b = b1 - a12 * lu.solve(b2);
  out.c = c1 - c2 * lu.solve(a21);
  out.d = bal.d - c2 * lu.solve(b2);
  return out;
}

}  // namespace pg::linsys
