// The point-to-point scenario of Section 5-1 (from [0.3, 0.5, 0.6] rad to
// [2, 2, 2] m, eq. (34) wind, 2.5 kg carried on a 1.8 kg design, EKBF on):
// the seed's Figs. 4-6 show the references tracked within the first 5 s,
// so the frame must be inside the settling band (0.1 m, 4.4 % of the
// 2.26 m step) by 5 s and stay there, for several seeds. The thrust loss
// keeps the frame within 0.15 rad of level; eq. (36) is tracked.
#include "experiments/payload/scenario.h"

#include <gtest/gtest.h>

namespace pg::payload {
namespace {

RunMetrics::Summary Fly(const PayloadSetup& s, std::uint64_t seed,
                        double duration) {
  PayloadSim p(s, seed);
  RunMetrics m(p, duration);
  const long steps = std::lround(duration / s.sim.timestep_s);
  for (long k = 0; k < steps; ++k) {
    p.sim().Step();
    m.Add(p);
  }
  return m.Finish(p);
}

TEST(PayloadScenario, PointToPointSettlesWithinTheSeedsFiveSeconds) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto r = Fly(PayloadSetup{}, seed, 10.0);
    EXPECT_LT(r.settling_time_s, 5.0) << seed;  // NaN (never) fails too
    EXPECT_LT(r.steady_error_m, 0.1) << seed;
    // the estimate is better than one measurement (sigma 0.01)
    EXPECT_LT(r.ekbf_rmse_pos_m, 0.01) << seed;
    EXPECT_LT(r.ekbf_rmse_angle_rad, 0.01) << seed;
  }
}

TEST(PayloadScenario, OtherFramesSettleAsWell) {
  // the same bound off the seed's square: rings of 3, 6, 8 and five
  // quadrotors at random points and yaws (allocation by eq. (15))
  const std::pair<const char*, int> frames[] = {
      {"ring", 3}, {"ring", 6}, {"ring", 8}, {"random", 5}};
  for (const auto& [layout, n] : frames) {
    PayloadSetup s;
    s.frame.layout = layout;
    s.frame.quads = n;
    const auto r = Fly(s, 2, 7.0);
    EXPECT_LT(r.settling_time_s, 5.0) << layout << " " << n;
    EXPECT_LT(r.steady_error_m, 0.1) << layout << " " << n;
  }
}

TEST(PayloadScenario, ThrustLossKeepsTheFrameNearLevel) {
  PayloadSetup s;
  s.scenario = "thrust_loss";
  const auto r = Fly(s, 1, 10.0);
  EXPECT_LT(r.attitude_peak_after_fault_rad, 0.15);
  EXPECT_LT(r.steady_error_m, 0.3);
}

TEST(PayloadScenario, TrajectoryOfEq36IsTracked) {
  PayloadSetup s;
  s.scenario = "trajectory";
  const auto r = Fly(s, 1, 10.0);
  EXPECT_LT(r.steady_error_m, 0.1);
}

}  // namespace
}  // namespace pg::payload
