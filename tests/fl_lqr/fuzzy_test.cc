#include "controllers/fl_lqr/fuzzy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controllers/fl_lqr/comparison.h"

namespace pg::fl_lqr {
namespace {

TEST(FuzzyTest, TableTwoIsTheMacvicarWhelanTable) {
  // the seed calls its rule base the standard Macvicar-Whelan one:
  // output term = clamp(9 - i_e - i_de, NB, PB); our transcription of the
  // OCR'd table must be exactly that
  for (int de = 0; de < 7; ++de) {
    for (int e = 0; e < 7; ++e) {
      EXPECT_EQ(SeedRuleTable()[de][e], std::clamp(9 - e - de, 0, 6))
          << de << " " << e;
    }
  }
}

TEST(FuzzyTest, TermsPartitionTheUniverse) {
  for (double x = -1.0; x <= 1.0; x += 0.01) {
    double sum = 0.0;
    for (int k = 0; k < 7; ++k) sum += Membership(k, x);
    EXPECT_NEAR(sum, 1.0, 1e-12) << x;
  }
}

TEST(FuzzyTest, SurfaceIsOddZeroAtZeroAndDecreasing) {
  EXPECT_NEAR(MamdaniInfer(SeedRuleTable(), 0, 0), 0.0, 1e-15);
  double last = 1.0;
  for (double e = -1.0; e <= 1.0; e += 0.05) {
    for (double de : {-0.7, -0.2, 0.0, 0.3}) {
      EXPECT_NEAR(MamdaniInfer(SeedRuleTable(), -e, -de),
                  -MamdaniInfer(SeedRuleTable(), e, de), 1e-12);
    }
    const double u = MamdaniInfer(SeedRuleTable(), e, 0);
    EXPECT_LE(u, last + 1e-12) << e;
    last = u;
  }
}

TEST(FuzzyTest, OneFullyFiringRuleGivesItsTermsCentroid) {
  // e = PB, de = ZE fires only "NB" at strength 1: the NB triangle cut at
  // -1 is a right triangle on [-1, -2/3], centroid -1 + (1/3)/3 = -8/9.
  // The 401-point sum is a trapezoid-like rule with ~h^2 error (h = 0.005).
  EXPECT_NEAR(MamdaniInfer(SeedRuleTable(), 1.0, 0.0), -8.0 / 9, 2e-3);
  EXPECT_NEAR(MamdaniInfer(SeedRuleTable(), 5.0, 0.0), -8.0 / 9, 2e-3);
}

TEST(FuzzyTest, DrivesTheSeedModelToZero) {
  const SeedQuadParams plant;
  FuzzyController law(plant, {}, 1e-3);
  ClosedLoopOptions o;
  o.duration = 10.0;
  const Trajectory tr = SimulateClosedLoop(plant, law, SeedInitialState(), o);
  ASSERT_TRUE(tr.finite);
  const TrackingMetrics m = ComputeTrackingMetrics(tr);
  EXPECT_LT(m.convergence_time_s, 10.0);
  // near zero the centroid surface is flatter than its slope at large
  // errors, so the tail is slow: measured 1.9e-3 at 10 s
  EXPECT_LT(Outputs(tr.x.back()).cwiseAbs().maxCoeff(), 5e-3);
}

}  // namespace
}  // namespace pg::fl_lqr
