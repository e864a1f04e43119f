// The LMI layer, the PCA mapping and the polytopic LMI design of seed 004's
// LPV controller.
#include "controllers/arm/lpv_synthesis.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "controllers/arm/lpv_checks.h"
#include "src/lmi/lmi.h"
#include "tests/arm/arm_test_util.h"

namespace pg::arm {
namespace {

TEST(Lmi, LargestEigenvalueIsTheSmallestUpperBound) {
  // min t s.t. t I - M >= 0 has the closed form t = lambda_max(M)
  Eigen::Matrix3d m;
  m << 2, 1, 0, 1, 3, 1, 0, 1, -1;
  lmi::LmiProblem pb;
  const int t = pb.AddScalar();
  pb.SetObjective(t, 1.0);
  lmi::LmiBlock& b = pb.AddBlock(3, lmi::Sign::kPositive);
  b.AddScalar(0, 0, t, Eigen::Matrix3d::Identity());
  b.AddConstant(0, 0, -m);
  const lmi::SolveResult r = pb.Solve();
  EXPECT_TRUE(r.solver_optimal) << r.status;
  const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m)
                          .eigenvalues()
                          .maxCoeff();
  // SDPA's relative accuracy 1e-7 plus the margin 1e-7
  EXPECT_NEAR(r.x[t], lmax, 1e-5);
  EXPECT_TRUE(r.verified);
}

TEST(Lmi, LyapunovSolutionIsCheckedByItsEigenvalues) {
  // X > 0, A X + X A^T < 0 for a stable A; an unstable A has none
  Eigen::Matrix2d a;
  a << 0, 1, -4, -0.5;
  for (double shift : {0.0, 1.0}) {
    lmi::LmiProblem pb;
    const lmi::MatrixVar x = pb.AddSymmetric(2);
    const int t = pb.AddScalar();  // trace bound keeps X bounded
    pb.SetObjective(t, 1.0);
    const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
    pb.AddBlock(2, lmi::Sign::kPositive).AddSym(0, 0, 0.5 * i2, x, i2);
    pb.AddBlock(2, lmi::Sign::kNegative).AddSym(0, 0, a + shift * i2, x, i2);
    lmi::LmiBlock& tr = pb.AddBlock(2, lmi::Sign::kPositive);
    tr.AddScalar(0, 0, t, i2);
    tr.AddSym(0, 0, -0.5 * i2, x, i2);
    tr.AddConstant(0, 0, -i2);
    const lmi::SolveResult r = pb.Solve();
    if (shift == 0.0) {
      EXPECT_TRUE(r.verified) << r.status;
      const Eigen::Matrix2d xv = lmi::ValueOf(x, r.x);
      const Eigen::Matrix2d lyap = (a * xv + xv * a.transpose()).eval();
      EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(lyap)
                    .eigenvalues()
                    .maxCoeff(),
                0.0);
    } else {
      // eigenvalues of A + I: 0.75 +- 1.98i, unstable: no X exists
      EXPECT_FALSE(r.verified) << r.status;
    }
  }
}

LpvArmConstants Constants() {
  auto model = test::ArmScene();
  return IdentifyLpvConstants(model.get(), Eigen::Vector3d::Zero());
}

TEST(LpvPca, ReconstructionErrorFallsWithComponents) {
  const LpvArmConstants b = Constants();
  const Eigen::MatrixXd data = ThetaData(b, SchedulingBounds::Seed(), 5);
  double last = 1e300;
  for (int k : {1, 3, 4, 8, 16}) {
    const PcaMapping p = BuildPca(data, k);
    // normalised reconstruction error squared = the dropped sigma_i^2
    double err2 = 0;
    for (int c = 0; c < data.cols(); ++c) {
      const Theta th = data.col(c);
      err2 += (p.ThetaHat(p.Phi(th)) - th).cwiseQuotient(p.scale).squaredNorm();
    }
    const double dropped = p.singular_values.squaredNorm() -
                           p.singular_values.head(k).squaredNorm();
    EXPECT_NEAR(err2, dropped, 1e-8 * p.singular_values.squaredNorm());
    EXPECT_LT(err2, last);
    last = err2;
    EXPECT_NEAR(p.variance_kept(),
                1 - dropped / p.singular_values.squaredNorm(), 1e-12);
  }
  EXPECT_LT(last, 1e-12 * data.size());  // all 16: exact
}

TEST(LpvSynthesis, BoxDesignHoldsItsLmisAndStabilisesTheFullModel) {
  // one component on phi's box (cheap; the default, three components on
  // the data's hull, is checked in lpv_controller_test)
  const LpvArmConstants b = Constants();
  LpvDesignOptions o;
  o.components = 1;
  o.polytope = LpvDesignOptions::Polytope::kBox;
  const LpvDesign d = SynthesizePolytopic(b, o);
  EXPECT_EQ(d.vertices, 2);
  EXPECT_TRUE(d.solve.verified) << d.solve.status;
  for (double e : d.solve.worst_eigenvalue) EXPECT_LT(e, 0.0);
  EXPECT_GT(d.gamma, 0.0);
  EXPECT_LT(d.gamma, 100.0);
  // frozen parameters: the closed loop of the full (not PCA-reduced) model
  // on a grid of the seed's scheduling box is stable and inside the disc
  const SchedulingBounds s = SchedulingBounds::Seed();
  double worst_re = -1e300, worst_abs = 0;
  for (int c = 0; c < 243; ++c) {
    Vector5 rho;
    int k = c;
    for (int i = 0; i < 5; ++i, k /= 3)
      rho[i] = s.lo[i] + 0.5 * (k % 3) * (s.hi[i] - s.lo[i]);
    const Eigen::VectorXcd ev =
        Eigen::EigenSolver<AugMatrix>(d.ClosedLoop(AffineParameters(b, rho)))
            .eigenvalues();
    for (const auto& l : ev) {
      worst_re = std::max(worst_re, l.real());
      worst_abs = std::max(worst_abs, std::abs(l));
    }
  }
  EXPECT_LT(worst_re, 0.0);
  EXPECT_LT(worst_abs, d.options.pole_radius * 1.5);
  // the bounded real lemma holds at the vertices: the frozen L2 gain of
  // the reduced model there (sampled, so a lower bound of the H-infinity
  // norm) is below gamma
  const auto w = LogFrequencies(0.01, 1e4, 60);
  for (int v = 0; v < 2; ++v) {
    Eigen::VectorXd phi(1);
    phi[0] = v ? d.pca.phi_max[0] : d.pca.phi_min[0];
    for (double s : SigmaMax(d, d.pca.ThetaHat(phi), w)) {
      EXPECT_LT(s, d.gamma);
    }
  }
}

}  // namespace
}  // namespace pg::arm
