// Moore-Penrose wrench allocation of seed 001, eqs. (6) and (12)-(17): the
// desired frame wrench [F_B, Mx_B, My_B, Mz_B] (frame axes, about the
// coupled centre of mass; N, N m) is shared among N rigidly attached
// quadrotors as [F, Mx, My, Mz] per quadrotor in its own body axes, the
// shares of least weighted norm J = sum(Lambda_F F^2 + Lambda_M |M|^2)
// (eq. (14)) that reproduce the wrench exactly.
#ifndef PG_CONTROLLERS_PAYLOAD_ALLOCATION_H_
#define PG_CONTROLLERS_PAYLOAD_ALLOCATION_H_

#include <Eigen/Dense>
#include <vector>

#include "controllers/payload/payload_params.h"

namespace pg::payload {

// Lambda_F and Lambda_M (= Lambda_Mx = Lambda_My = Lambda_Mz); the seed
// sets Lambda_My / Lambda_F = 1/400.
struct AllocationWeights {
  double force = 1.0;
  double moment = 1.0 / 400.0;
};

// Eq. (6)/(12): the 4 x 4N matrix A with wrench = A u, u stacking
// [F, Mx, My, Mz] of each quadrotor (eq. (13)).
Eigen::MatrixXd AllocationMatrix(const std::vector<Attachment>& a);

// Eq. (15): G = W^-1 A^T (A W^-1 A^T)^-1 with W = Gamma^2 = diag(Lambda),
// 4N x 4. Each quadrotor's own [F, Mx, My, Mz] spans the wrench, so A has
// rank 4 for any N >= 1; throws pg::Error for none.
Eigen::MatrixXd WeightedPseudoInverse(const std::vector<Attachment>& a,
                                      const AllocationWeights& w);

// Eq. (16), the seed's closed form: equals eq. (15) when A W^-1 A^T is
// diagonal (sum x_i = sum y_i = sum x_i y_i = 0, e.g. the square and the
// ring); otherwise it does not reproduce the wrench (tests show both).
Eigen::MatrixXd SeedClosedForm(const std::vector<Attachment>& a,
                               const AllocationWeights& w);

// One quadrotor's block of G (its basic control vectors, eq. (17)).
class Allocator {
 public:
  Allocator(const std::vector<Attachment>& a, const AllocationWeights& w);
  int quads() const { return static_cast<int>(g_.rows() / 4); }
  // 4 x 4: [F, Mx, My, Mz] of quadrotor i = Share(i) * wrench
  Eigen::Matrix4d Share(int i) const { return g_.block<4, 4>(4 * i, 0); }
  const Eigen::MatrixXd& matrix() const { return g_; }

 private:
  Eigen::MatrixXd g_;
};

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_ALLOCATION_H_
