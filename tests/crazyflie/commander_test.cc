// Radio rate, latency, loss and the firmware watchdog of the commander.
#include "controllers/crazyflie/commander.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pg::cf {
namespace {

// Runs the firmware side at 1 kHz from t0 to t1; calls `host` each tick.
template <typename F>
void RunTicks(Commander& c, double t0, double t1, F host,
              Setpoint* last = nullptr) {
  for (long k = std::lround(t0 * 1000); k < std::lround(t1 * 1000); ++k) {
    const double t = k * 0.001;
    host(t);
    const Setpoint sp = c.Update(t, State{});
    if (last) *last = sp;
  }
}

TEST(Commander, PacketsGoOutAtTheRadioRate) {
  Commander c;
  RunTicks(c, 0.0, 1.0, [&](double) { c.send_position_setpoint(1, 2, 3, 0); });
  // one packet per 10 ms slot, however often the host calls
  EXPECT_EQ(c.sent(), 100);
  EXPECT_EQ(c.delivered(), 100);
}

TEST(Commander, LatencyDelaysTheFirstSetpoint) {
  RadioConfig r;
  r.latency_s = 0.025;
  Commander c(r);
  double first = -1;
  c.send_position_setpoint(1, 2, 3, 45);
  for (int k = 0; k < 100 && first < 0; ++k) {
    const Setpoint sp = c.Update(k * 0.001, State{});
    if (sp.z == Mode::kAbs) {
      first = k * 0.001;
      EXPECT_DOUBLE_EQ(sp.position[2], 3.0);
      EXPECT_DOUBLE_EQ(sp.yaw_deg, 45.0);
    }
  }
  // sent in the slot at t = 0, arrives 25 ms later (first tick at or after)
  EXPECT_NEAR(first, 0.025, 1e-9);
}

TEST(Commander, LossRateMatchesAndIsDeterministic) {
  RadioConfig r;
  r.loss = 0.3;
  r.seed = 7;
  Commander a(r), b(r);
  RunTicks(a, 0.0, 100.0,
           [&](double) { a.send_velocity_world_setpoint(0, 0, 0, 0); });
  RunTicks(b, 0.0, 100.0,
           [&](double) { b.send_velocity_world_setpoint(0, 0, 0, 0); });
  ASSERT_EQ(a.sent(), 10000);
  // binomial: sigma = sqrt(0.3 * 0.7 / 10000) = 0.0046; 4 sigma
  EXPECT_NEAR(static_cast<double>(a.lost()) / a.sent(), 0.3, 0.0184);
  EXPECT_EQ(a.lost(), b.lost());  // same seed, same stream
  RadioConfig r2 = r;
  r2.seed = 8;
  Commander c(r2);
  RunTicks(c, 0.0, 100.0,
           [&](double) { c.send_velocity_world_setpoint(0, 0, 0, 0); });
  EXPECT_NE(c.lost(), a.lost());
}

TEST(Commander, WatchdogLevelsThenStops) {
  Commander c;
  Setpoint sp;
  RunTicks(
      c, 0.0, 1.0, [&](double) { c.send_zdistance_setpoint(5, -3, 10, 0.4); },
      &sp);
  c.stop_streaming();
  // last packet: slot at 0.99 s. 0.49 s later still the command
  RunTicks(
      c, 1.0, 1.48, [](double) {}, &sp);
  EXPECT_DOUBLE_EQ(sp.roll_deg, 5.0);
  EXPECT_DOUBLE_EQ(sp.yaw_rate, 10.0);
  // after 0.5 s: levelled, yaw rate 0, height kept
  RunTicks(
      c, 1.48, 1.5, [](double) {}, &sp);
  EXPECT_EQ(sp.roll, Mode::kAbs);
  EXPECT_DOUBLE_EQ(sp.roll_deg, 0.0);
  EXPECT_DOUBLE_EQ(sp.pitch_deg, 0.0);
  EXPECT_DOUBLE_EQ(sp.yaw_rate, 0.0);
  EXPECT_EQ(sp.z, Mode::kAbs);
  EXPECT_DOUBLE_EQ(sp.position[2], 0.4);
  // after 2 s: null set-point, motors off
  RunTicks(
      c, 1.5, 2.98, [](double) {}, &sp);
  EXPECT_EQ(sp.z, Mode::kAbs);
  RunTicks(
      c, 2.98, 3.0, [](double) {}, &sp);
  EXPECT_EQ(sp.z, Mode::kDisable);
  EXPECT_DOUBLE_EQ(sp.thrust, 0.0);
}

TEST(Commander, NothingReceivedMeansMotorsOff) {
  RadioConfig r;
  r.loss = 1.0;
  Commander c(r);
  Setpoint sp;
  RunTicks(
      c, 0.0, 0.5, [&](double) { c.send_setpoint(0, 0, 0, 40000); }, &sp);
  EXPECT_DOUBLE_EQ(sp.thrust, 0.0);
  EXPECT_EQ(c.delivered(), 0);
}

TEST(HighLevel, GoToFollowsASmoothProfile) {
  Commander c;
  Setpoint sp;
  c.go_to(1.0, 0.0, 0.5, 90.0, 2.0);
  // starts at the first slot (t = 0) from the state estimate (origin)
  RunTicks(
      c, 0.0, 1.001, [](double) {}, &sp);
  EXPECT_NEAR(sp.position[0], 0.5, 1e-9);  // s(1/2) = 1/2 by symmetry
  EXPECT_NEAR(sp.yaw_deg, 45.0, 1e-9);
  EXPECT_NEAR(sp.velocity[0], SmoothStep7Dot(0.5) / 2.0, 1e-9);
  RunTicks(
      c, 1.001, 2.5, [](double) {}, &sp);
  EXPECT_DOUBLE_EQ(sp.position[0], 1.0);
  EXPECT_DOUBLE_EQ(sp.velocity[0], 0.0);
  EXPECT_TRUE(c.high_level_active());
  // a streamed set-point takes over
  RunTicks(
      c, 2.5, 2.52,
      [&](double) { c.send_velocity_world_setpoint(0.1, 0, 0, 0); }, &sp);
  EXPECT_FALSE(c.high_level_active());
  EXPECT_EQ(sp.x, Mode::kVelocity);
}

TEST(HighLevel, LandingEndsWithMotorsOff) {
  Commander c;
  Setpoint sp;
  c.takeoff(0.5, 1.0);
  RunTicks(
      c, 0.0, 1.5, [](double) {}, &sp);
  EXPECT_NEAR(sp.position[2], 0.5, 1e-12);
  c.land(0.0, 1.0);
  RunTicks(
      c, 1.5, 2.0, [](double) {}, &sp);
  EXPECT_GT(sp.position[2], 0.0);
  EXPECT_LT(sp.position[2], 0.5);
  RunTicks(
      c, 2.0, 2.6, [](double) {}, &sp);
  EXPECT_EQ(sp.z, Mode::kDisable);
  EXPECT_DOUBLE_EQ(sp.thrust, 0.0);
}

TEST(SmoothStep7, BoundaryConditions) {
  EXPECT_DOUBLE_EQ(SmoothStep7(0.0), 0.0);
  EXPECT_DOUBLE_EQ(SmoothStep7(1.0), 1.0);
  EXPECT_DOUBLE_EQ(SmoothStep7(0.5), 0.5);
  // derivative by central differences
  const double h = 1e-6;
  EXPECT_NEAR(SmoothStep7Dot(0.3),
              (SmoothStep7(0.3 + h) - SmoothStep7(0.3 - h)) / (2 * h), 1e-6);
  EXPECT_NEAR(SmoothStep7Dot(0.5), 35.0 / 16.0, 1e-12);
}

}  // namespace
}  // namespace pg::cf
