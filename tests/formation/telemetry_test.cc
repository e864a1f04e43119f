#include "controllers/crazyflie/telemetry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/formation/containment.h"

namespace pg::cf {
namespace {

// Logged every 10 ms from a 1 ms loop, 35 ms late: the host sees the
// estimate of the last log at least 35 ms old.
TEST(Telemetry, PeriodAndLatency) {
  Telemetry tm({0.010, 0.035, 0.0, 0.0, 1});
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.001 * k;
    tm.Log(t, {t, 0, 0}, {1, 0, 0});
    const Report& r = tm.Latest(t);
    if (t < 0.035 - 1e-9) {
      EXPECT_LT(r.stamp_s, 0) << t;
      continue;
    }
    // newest log at or before t - latency, on the 10 ms grid
    const double want = 0.010 * std::floor((t - 0.035) / 0.010 + 1e-6);
    EXPECT_NEAR(r.stamp_s, want, 1e-9) << t;
    EXPECT_NEAR(r.position[0], want, 1e-9);
  }
  EXPECT_EQ(tm.sent(), 101);
}

// 20 % loss over 20000 reports: binomial sigma 0.28 %, so +-1.5 % is over
// 5 sigma; jitter never lets an older report replace a newer one.
TEST(Telemetry, LossRateAndOrder) {
  Telemetry tm({0.001, 0.005, 0.010, 0.2, 7});
  double newest = -1;
  for (int k = 0; k < 20000; ++k) {
    const double t = 0.001 * k;
    tm.Log(t, {t, 0, 0}, {0, 0, 0});
    const Report& r = tm.Latest(t);
    EXPECT_GE(r.stamp_s, newest);
    newest = r.stamp_s;
  }
  EXPECT_NEAR(static_cast<double>(tm.lost()) / tm.sent(), 0.2, 0.015);
}

TEST(Containment, DistanceOutsideTheHull) {
  const std::vector<formation::Point2> square = {
      {0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(formation::DistanceOutside({0.5, 0.5}, square), 0.0);
  EXPECT_NEAR(formation::DistanceOutside({1.3, 0.5}, square), 0.3, 1e-12);
  EXPECT_NEAR(formation::DistanceOutside({0.2, -0.05}, square), 0.05, 1e-12);
}

}  // namespace
}  // namespace pg::cf
