// Continuous-discrete extended Kalman-Bucy filter, seed 001 eqs. (7)-(11):
// between measurements the estimate and its covariance follow
//   dx'/dt = f(x', t)                       (10)
//   dP'/dt = F P' + P' F^T + Q              (11)
// (one explicit Euler step per call), and a measurement z_k = h(x_k) + v_k
// with covariance R_k updates them:
//   K = P' H^T (H P' H^T + R_k)^-1          (9; the seed's K is the bracket)
//   P = P' - K H P'                         (8)
//   x = x' + K (z_k - h(x')).
// The filter holds no model: the caller hands f, F, h and H at the
// estimate, so it never sees the true state.
#ifndef PG_CONTROLLERS_PAYLOAD_EKBF_H_
#define PG_CONTROLLERS_PAYLOAD_EKBF_H_

#include <Eigen/Dense>

namespace pg::payload {

template <int N, int M>
class Ekbf {
 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Cov = Eigen::Matrix<double, N, N>;
  using Meas = Eigen::Matrix<double, M, 1>;
  using MeasCov = Eigen::Matrix<double, M, M>;
  using MeasJac = Eigen::Matrix<double, M, N>;

  void Reset(const State& x0, const Cov& p0) {
    x_ = x0;
    p_ = p0;
  }
  // Eqs. (10)-(11) over `dt` [s]: `xdot` = f(x'), `f` = df/dx at x', `q`
  // the process-noise intensity (per second).
  void Predict(const State& xdot, const Cov& f, const Cov& q, double dt) {
    x_ += dt * xdot;
    const Cov fp = f * p_;
    p_ += dt * (fp + fp.transpose() + q);
  }
  // Eqs. (8)-(9) with z, h(x'), H and R_k.
  void Update(const Meas& z, const Meas& hx, const MeasJac& h,
              const MeasCov& r) {
    const Eigen::Matrix<double, N, M> pht = p_ * h.transpose();
    const MeasCov s = h * pht + r;
    const Eigen::Matrix<double, N, M> k =
        s.llt().solve(pht.transpose()).transpose();
    x_ += k * (z - hx);
    p_ -= k * pht.transpose();
    p_ = 0.5 * (p_ + p_.transpose()).eval();
  }
  // Eq. (11) with F P' handed in (a caller that knows F's sparsity).
  void PredictWithProduct(const State& xdot, const Cov& fp, const Cov& q,
                          double dt) {
    x_ += dt * xdot;
    p_ += dt * (fp + fp.transpose() + q);
  }
  // Update with h(x) = x, H = I (M == N) and a diagonal R (the seed's H =
  // I_12, R_k diagonal): the same result as Update, taken one component at
  // a time (exact for uncorrelated measurement noise).
  // Only the lower triangle is updated in the loop (half the work), the
  // upper one is mirrored at the end.
  void UpdateIdentityDiagonal(const State& z, const State& r_diag) {
    for (int i = 0; i < N; ++i) {
      State pc;  // column i of the symmetric P, from its lower triangle
      for (int j = 0; j < i; ++j) pc[j] = p_(i, j);
      pc.tail(N - i) = p_.col(i).tail(N - i);
      const double s = pc[i] + r_diag[i];
      x_ += pc * ((z[i] - x_[i]) / s);
      p_.template selfadjointView<Eigen::Lower>().rankUpdate(pc, -1.0 / s);
    }
    p_.template triangularView<Eigen::StrictlyUpper>() = p_.transpose();
  }

  const State& x() const { return x_; }
  const Cov& P() const { return p_; }

 private:
  State x_ = State::Zero();
  Cov p_ = Cov::Identity();
};

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_EKBF_H_
