#include "controllers/payload/allocation.h"

#include <cmath>

#include "src/sim/error.h"

namespace pg::payload {

Eigen::MatrixXd AllocationMatrix(const std::vector<Attachment>& a) {
  const int n = static_cast<int>(a.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 4 * n);
  for (int i = 0; i < n; ++i) {
    const double c = std::cos(a[i].yaw), s = std::sin(a[i].yaw);
    // thrust along the frame z at (x, y) gives (y F, -x F, 0)
    m.block<4, 4>(0, 4 * i) << 1, 0, 0, 0,  //
        a[i].y, c, -s, 0,                   //
        -a[i].x, s, c, 0,                   //
        0, 0, 0, 1;
  }
  return m;
}

namespace {
Eigen::VectorXd InverseWeights(int n, const AllocationWeights& w) {
  Eigen::VectorXd v(4 * n);
  for (int i = 0; i < n; ++i) {
    v.segment<4>(4 * i) << 1 / w.force, 1 / w.moment, 1 / w.moment,
        1 / w.moment;
  }
  return v;
}
}  // namespace

Eigen::MatrixXd WeightedPseudoInverse(const std::vector<Attachment>& a,
                                      const AllocationWeights& w) {
  const Eigen::MatrixXd am = AllocationMatrix(a);
  const Eigen::VectorXd winv = InverseWeights(static_cast<int>(a.size()), w);
  const Eigen::MatrixXd wat = winv.asDiagonal() * am.transpose();
  const Eigen::Matrix4d gram = am * wat;
  Eigen::FullPivLU<Eigen::Matrix4d> lu(gram);
  if (!lu.isInvertible()) {
    throw Error("payload allocation: A W^-1 A^T is singular (attachments " +
                std::to_string(a.size()) + ")");
  }
  return wat * lu.inverse();
}

Eigen::MatrixXd SeedClosedForm(const std::vector<Attachment>& a,
                               const AllocationWeights& w) {
  const int n = static_cast<int>(a.size());
  const double r = w.moment / w.force;
  double sx2 = 0, sy2 = 0;
  for (const Attachment& q : a) {
    sx2 += q.x * q.x;
    sy2 += q.y * q.y;
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(4 * n, 4);
  for (int i = 0; i < n; ++i) {
    const double c = std::cos(a[i].yaw), s = std::sin(a[i].yaw);
    g(4 * i, 0) = 1.0 / n;      // U_F
    g(4 * i + 3, 3) = 1.0 / n;  // U_Mz
    // U_Mx and U_My: the rows of eq. (6), scaled as in eq. (16)
    const double dx = r * sy2 + n, dy = r * sx2 + n;
    g(4 * i, 1) = r * a[i].y / dx;
    g(4 * i + 1, 1) = c / dx;
    g(4 * i + 2, 1) = -s / dx;
    g(4 * i, 2) = -r * a[i].x / dy;
    g(4 * i + 1, 2) = s / dy;
    g(4 * i + 2, 2) = c / dy;
  }
  return g;
}

Allocator::Allocator(const std::vector<Attachment>& a,
                     const AllocationWeights& w)
    : g_(WeightedPseudoInverse(a, w)) {}

}  // namespace pg::payload
