// Seed 004's LPV-PD controller in MuJoCo: a step within the design's
// bandwidth, and the seed's motion against the manufacturer's PD.
#include "controllers/arm/lpv_controller.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "controllers/arm/lpv_checks.h"
#include "controllers/arm/lpv_eval.h"
#include "src/sim/simulation.h"
#include "tests/arm/arm_test_util.h"

namespace pg::arm {
namespace {

// one component on phi's box: cheap, for the step test
std::shared_ptr<const LpvDesign> SmallDesign(const mjModel* m) {
  LpvDesignOptions o;
  o.components = 1;
  o.polytope = LpvDesignOptions::Polytope::kBox;
  return DesignForModel(m, o);
}

TEST(LpvController, HoldsAPoseAndTracksAStep) {
  auto model = test::ArmScene();
  auto design = SmallDesign(model.get());
  const ArmModel arm = ArmModel::Bind(model.get(), "test");
  for (const ArmVector start :
       {test::Deg(-90, -20, 90, 0, 0, 0), test::Deg(-60, 30, -50, 0, 0, 0)}) {
    const ArmVector goal = start + test::Deg(2, -2, 2, 0, 0, 0);
    // a smooth step over 0.1 s: within the design's bandwidth
    auto ref =
        std::make_shared<SigmoidReference>(start, goal, 0.0, 0.1, arm.qd_max);
    auto c = std::make_shared<LpvController>(ref, design);
    Simulation sim(model);
    arm.SetState(sim.data(), start, ArmVector::Zero());
    sim.AddController(c);
    sim.Start();
    double e_100ms = 0, e_end = 0;
    while (sim.time() < 0.6 - 1e-9) {
      sim.Step();
      const double e =
          (goal - arm.Position(sim.data())).head<3>().cwiseAbs().maxCoeff();
      if (std::abs(sim.time() - 0.2) < 1e-9) e_100ms = e;
      e_end = e;
    }
    std::printf("step 2 deg: max error %.3f deg at 0.2 s, %.4f deg at 0.6 s\n",
                e_100ms / test::kDeg, e_end / test::kDeg);
    // within 10 % of the step 0.1 s after the reference arrives and 5 %
    // at 0.6 s: the remainder is the joints' dry friction (1.5-3 N m)
    // worked off by W_S's slow state (pole 0.09 rad/s, docs/LPV.md)
    EXPECT_LT(e_100ms, 0.10 * 2 * test::kDeg);
    EXPECT_LT(e_end, 0.05 * 2 * test::kDeg);
    EXPECT_EQ(c->saturated_ticks(), 0);
  }
}

// the default design (three components, LMIs on the data's hull): its LMI
// checks and the seed's comparison in one case, to synthesise it once
TEST(LpvController, DefaultDesignHoldsItsLmisAndBeatsThePdByTheSeedsRatio) {
  auto model = test::ArmScene();
  // the default design on a 3^5 data grid instead of 5^5 (test time)
  LpvDesignOptions o;
  o.grid_per_axis = 3;
  auto design = DesignForModel(model.get(), o);
  ASSERT_EQ(design->pca.components(), 3);
  EXPECT_TRUE(design->solve.verified) << design->solve.status;
  // the LMIs hold at every point of the data grid (so on its hull)
  EXPECT_EQ(design->data_points, 243);
  EXPECT_LT(design->data_worst_eigenvalue, 0.0);
  EXPECT_LT(design->gamma, 20.0);
  // frozen L2 gain of the reduced model at data points below gamma
  const auto w = LogFrequencies(0.01, 1e4, 40);
  for (const auto& rho : SchedulingGrid(SchedulingBounds::Seed(), 3)) {
    const Theta th = AffineParameters(design->constants, rho);
    for (double s :
         SigmaMax(*design, design->pca.ThetaHat(design->ClampedPhi(th)), w))
      ASSERT_LT(s, design->gamma);
  }
  const MotionRecord pd = RunSeedMotion(
      model, [](auto r) { return std::make_shared<ManufacturerPd>(r); });
  const MotionRecord lpv = RunSeedMotion(model, [&](auto r) {
    return std::make_shared<LpvController>(r, design);
  });
  std::printf("%s",
              FormatRmseTable({{"PD", pd.rmse}, {"LPV", lpv.rmse}}).c_str());
  // the seed: LPV 1.416 / PD 2.112 = 0.670
  EXPECT_LT(lpv.rmse.Combined(3), 0.67 * pd.rmse.Combined(3));
  EXPECT_EQ(lpv.saturated_ticks, 0);
  // frozen closed loops of the full model along the recorded motion
  ASSERT_GT(lpv.rho.size(), 100u);
  for (const Vector5& rho : lpv.rho) {
    EXPECT_LT(ClosedLoopPoles(*design, AffineParameters(design->constants, rho))
                  .max_real,
              0.0);
  }
}

}  // namespace
}  // namespace pg::arm
