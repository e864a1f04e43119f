// Moore-Penrose allocation, eqs. (12)-(17): the shares reproduce the frame
// wrench exactly and have the least weighted norm (checked against an
// independent minimum-norm solve and against null-space perturbations),
// for N = 3..8 and random attachments; eq. (16) equals eq. (15) on
// symmetric layouts only.
#include "controllers/payload/allocation.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg::payload {
namespace {

std::vector<Attachment> Layout(const std::string& layout, int n, int seed) {
  FrameParams f;
  f.layout = layout;
  f.quads = n;
  f.layout_seed = seed;
  return MakeCoupledBody(QuadParams{}, f, 2.5).attachments;
}

Eigen::VectorXd Weights(int n, const AllocationWeights& w) {
  Eigen::VectorXd v(4 * n);
  for (int i = 0; i < n; ++i)
    v.segment<4>(4 * i) << w.force, w.moment, w.moment, w.moment;
  return v;
}

// min sum Lambda u^2 s.t. A u = w, solved as a minimum-norm problem in
// v = sqrt(Lambda) u by a complete orthogonal decomposition (no normal
// equations, no inverse of A W^-1 A^T)
Eigen::VectorXd LeastNorm(const Eigen::MatrixXd& a, const Eigen::VectorXd& lam,
                          const Eigen::Vector4d& w) {
  const Eigen::VectorXd s = lam.cwiseSqrt();
  const Eigen::MatrixXd as = a * s.cwiseInverse().asDiagonal();
  const Eigen::VectorXd v = as.completeOrthogonalDecomposition().solve(w);
  return s.cwiseInverse().asDiagonal() * v;
}

TEST(Allocation, ExactAndLeastWeightedNormForRandomLayouts) {
  const AllocationWeights ratios[] = {{1.0, 1.0 / 400}, {1.0, 400.0}};
  Rng rng(7);
  int cases = 0;
  for (const AllocationWeights& wt : ratios) {
    for (int n = 3; n <= 8; ++n) {
      for (int seed = 1; seed <= 25; ++seed) {
        const auto att = Layout("random", n, seed);
        const Eigen::MatrixXd a = AllocationMatrix(att);
        const Eigen::MatrixXd g = WeightedPseudoInverse(att, wt);
        const Eigen::Vector4d w(rng.Uniform(50, 150), rng.Uniform(-20, 20),
                                rng.Uniform(-20, 20), rng.Uniform(-2, 2));
        const Eigen::VectorXd u = g * w;
        // exact: the residual is rounding only (|w| ~ 100, 1e-12 relative)
        EXPECT_LT((a * u - w).norm(), 1e-10 * w.norm());
        const Eigen::VectorXd lam = Weights(n, wt);
        const Eigen::VectorXd ref = LeastNorm(a, lam, w);
        EXPECT_LT((u - ref).norm(), 1e-8 * ref.norm()) << n << " " << seed;
        // optimal: any null-space step raises J (strictly convex)
        const auto j = [&](const Eigen::VectorXd& x) {
          return x.dot(lam.asDiagonal() * x);
        };
        const Eigen::MatrixXd null = a.fullPivLu().kernel();
        for (int k = 0; k < 5; ++k) {
          Eigen::VectorXd c(null.cols());
          for (int i = 0; i < c.size(); ++i) c[i] = rng.Uniform(-1, 1);
          const Eigen::VectorXd du = null * c;
          EXPECT_LT((a * du).norm(), 1e-9);
          EXPECT_GT(j(u + du), j(u));
        }
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 2 * 6 * 25);
}

TEST(Allocation, ClosedFormEq16MatchesEq15OnSymmetricLayouts) {
  const AllocationWeights wt;  // the seed's 1/400
  for (const auto& att : {Layout("square", 4, 1), Layout("ring", 3, 1),
                          Layout("ring", 6, 1), Layout("ring", 8, 1)}) {
    const Eigen::MatrixXd g = WeightedPseudoInverse(att, wt);
    EXPECT_LT((SeedClosedForm(att, wt) - g).norm(), 1e-12 * g.norm());
  }
  // an asymmetric layout: eq. (16) no longer reproduces the wrench
  const auto att = Layout("random", 5, 3);
  const Eigen::Vector4d w(100, 10, -5, 1);
  const Eigen::VectorXd u = SeedClosedForm(att, wt) * w;
  EXPECT_GT((AllocationMatrix(att) * u - w).norm(), 1e-3);
}

TEST(Allocation, SquareLayoutSharesByHand) {
  // Table 3's square: each quadrotor lifts a quarter and, with moments
  // 400x cheaper, takes Mx / (4 + 6.25 / 400) of the roll moment itself
  const auto att = Layout("square", 4, 1);
  const Allocator alloc(att, AllocationWeights{});
  const Eigen::Vector4d w(100, 8, 0, 0);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4d u = alloc.Share(i) * w;
    EXPECT_NEAR(u[0], 25 + 8 * att[i].y / 400 / (4 + 6.25 / 400), 1e-12);
    EXPECT_NEAR(u[1], 8 / (4 + 6.25 / 400), 1e-12);
  }
}

TEST(Allocation, AnyFrameWithAQuadrotorIsFullRankAnEmptyOneIsRefused) {
  std::vector<Attachment> line = {{-1, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}};
  // only the quadrotors' own moments roll about the line: still rank 4
  EXPECT_NO_THROW(WeightedPseudoInverse(line, AllocationWeights{}));
  std::vector<Attachment> one = {{0, 0, 0, 0}};
  EXPECT_NO_THROW(WeightedPseudoInverse(one, AllocationWeights{}));
  EXPECT_THROW(WeightedPseudoInverse({}, AllocationWeights{}), Error);
}

}  // namespace
}  // namespace pg::payload
