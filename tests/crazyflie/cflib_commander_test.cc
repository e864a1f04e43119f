// The firmware's commander (firmware_commander.h: priorities, high-level
// commander, watchdog, thrust lock) and cflib's packets (cflib.h), without
// a simulation: what each call becomes on the drone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "controllers/crazyflie/cflib.h"
#include "controllers/crazyflie/firmware_commander.h"
#include "controllers/crazyflie/onboard_commander.h"

namespace pg::cf {
namespace {

// Runs the commander's 1 kHz ticks from tick `from` to `to` (inclusive),
// returning the last set-point.
Setpoint Ticks(Commander& c, long from, long to, const State& st = {}) {
  Setpoint sp;
  for (long k = from; k <= to; ++k) sp = c.Update(k * 0.001, st);
  return sp;
}

TEST(PlanNoJerk, RestToRestIsTheSeventhOrderSmoothStep) {
  // from rest to rest the only 7th-order polynomial with zero velocity,
  // acceleration and jerk at both ends is 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7
  const double p0[4] = {0, 0, 0, 0}, p1[4] = {1, -2, 3, 0.5}, z[4] = {};
  const Plan7 plan = PlanNoJerk(1.0, 2.0, p0, z, z, p1, z, z);
  for (double t : {1.0, 1.3, 2.0, 2.7, 3.0}) {
    double pos[4], vel[4], acc[4];
    plan.Eval(t, pos, vel, acc);
    const double s = (t - 1.0) / 2.0;
    for (int a = 0; a < 4; ++a) {
      EXPECT_NEAR(pos[a], p1[a] * SmoothStep7(s), 1e-12);
      EXPECT_NEAR(vel[a], p1[a] * SmoothStep7Dot(s) / 2.0, 1e-12);
    }
  }
}

TEST(PlanNoJerk, MeetsAMovingStartAndRestsAtTheEnd) {
  const double p0[4] = {0.2, 0, 1, 0}, v0[4] = {0.8, -0.3, 0, 0.1},
               a0[4] = {1.5, 0, -0.4, 0}, p1[4] = {1, 1, 1, 0}, z[4] = {};
  const Plan7 plan = PlanNoJerk(0.0, 1.5, p0, v0, a0, p1, z, z);
  double pos[4], vel[4], acc[4];
  plan.Eval(0.0, pos, vel, acc);
  for (int a = 0; a < 4; ++a) {
    EXPECT_NEAR(pos[a], p0[a], 1e-12);
    EXPECT_NEAR(vel[a], v0[a], 1e-12);
    EXPECT_NEAR(acc[a], a0[a], 1e-12);
  }
  plan.Eval(1.5 - 1e-9, pos, vel, acc);
  for (int a = 0; a < 4; ++a) {
    EXPECT_NEAR(pos[a], p1[a], 1e-9);
    EXPECT_NEAR(vel[a], 0.0, 1e-7);
    EXPECT_NEAR(acc[a], 0.0, 1e-6);
  }
  plan.Eval(9.0, pos, vel, acc);  // after the end: held, at rest
  EXPECT_DOUBLE_EQ(pos[0], plan.c[0][0] + plan.c[0][1] + plan.c[0][2] +
                               plan.c[0][4] + plan.c[0][5] + plan.c[0][6] +
                               plan.c[0][7]);
  EXPECT_EQ(vel[0], 0.0);
}

TEST(CflibCommander, SetpointSignsAreTheWireAndDecoderSigns) {
  Commander link;
  cflib::Crazyflie cf(link);
  // thrust lock: the first RPYT packet with thrust > 0 gives 0 thrust
  cf.commander.send_setpoint(1.0, 5.0, 30.0, 40000);
  Setpoint sp = Ticks(link, 0, 0);
  EXPECT_EQ(sp.thrust, 0.0);
  EXPECT_EQ(sp.roll_deg, 1.0);
  EXPECT_EQ(sp.pitch_deg, -5.0);           // legacy: nose down, accelerates +x
  EXPECT_EQ(sp.yaw_rate, -30.0);           // legacy yaw rate: clockwise
  cf.commander.send_setpoint(0, 0, 0, 0);  // unlocks
  cf.commander.send_setpoint(0, 0, 0, 40000);
  EXPECT_EQ(Ticks(link, 1, 20).thrust, 40000.0);
  cf.commander.send_setpoint(0, 0, 0, 65535);  // MAX_THRUST 60000
  EXPECT_EQ(Ticks(link, 21, 30).thrust, 60000.0);
  cf.commander.send_setpoint(0, 0, 0, 999);  // under MIN_THRUST 1000
  EXPECT_EQ(Ticks(link, 31, 40).thrust, 0.0);
  EXPECT_THROW(cf.commander.send_setpoint(0, 0, 0, 65536),
               std::invalid_argument);
  // zdistance keeps the firmware's signs, hover flies body velocities
  cf.commander.send_zdistance_setpoint(1.0, 5.0, 30.0, 0.4);
  sp = Ticks(link, 41, 50);
  EXPECT_EQ(sp.pitch_deg, 5.0);
  EXPECT_EQ(sp.yaw_rate, 30.0);
  cf.commander.send_hover_setpoint(0.3, -0.2, 10.0, 0.5);
  sp = Ticks(link, 51, 60);
  EXPECT_TRUE(sp.velocity_body);
  EXPECT_EQ(sp.x, Mode::kVelocity);
  EXPECT_EQ(sp.z, Mode::kAbs);
  EXPECT_FLOAT_EQ(sp.velocity[1], -0.2);
  EXPECT_EQ(sp.yaw_rate, 10.0);
}

TEST(CflibCommander, FullStatePacksMillimetresAndACompressedQuaternion) {
  Commander link;
  cflib::Crazyflie cf(link);
  const double yaw = 30.0 * std::numbers::pi / 180.0;
  cf.commander.send_full_state_setpoint(
      {0.12345, -1.0009, 1.5}, {0.5, 0, -0.0019}, {0, 0.25, 0},
      {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)}, 0, 0, 0);
  const Setpoint sp = Ticks(link, 0, 0);
  // int(v * 1000) truncates towards zero, then / 1000.0f
  EXPECT_FLOAT_EQ(sp.position[0], 0.123f);
  EXPECT_FLOAT_EQ(sp.position[1], -1.000f);
  EXPECT_FLOAT_EQ(sp.velocity[2], -0.001f);
  EXPECT_TRUE(sp.acceleration_set);
  // 9 bits over 0..1/sqrt(2): a component within 0.5 / 511 / sqrt(2), so
  // the yaw within 2 * 0.0007 rad = 0.08 deg
  EXPECT_NEAR(sp.yaw_deg, 30.0, 0.08);
  EXPECT_THROW(cf.commander.send_full_state_setpoint({40.0, 0, 0}, {}, {},
                                                     {0, 0, 0, 1}, 0, 0, 0),
               std::out_of_range);
}

TEST(CflibCommander, QuaternionCompressionRoundTrips) {
  for (double yaw : {-170.0, -45.0, 0.0, 10.0, 100.0}) {
    for (double roll : {0.0, 20.0}) {
      const double h = yaw * std::numbers::pi / 360.0,
                   r = roll * std::numbers::pi / 360.0;
      // q = q_yaw * q_roll, [x, y, z, w]
      const std::array<double, 4> q = {
          std::cos(h) * std::sin(r), std::sin(h) * std::sin(r),
          std::sin(h) * std::cos(r), std::cos(h) * std::cos(r)};
      const auto back =
          cflib::DecompressQuaternion(cflib::CompressQuaternion(q));
      double dot = 0;
      for (int i = 0; i < 4; ++i) dot += q[i] * back[i];
      // three components each within 0.5 / 511 / sqrt(2) = 6.9e-4
      EXPECT_GT(std::abs(dot), 1.0 - 3 * 6.9e-4 * 6.9e-4 - 1e-6);
    }
  }
}

TEST(FirmwareCommander, IdleHighLevelCommanderSendsTheNullSetpoint) {
  FirmwareCommander c;
  EXPECT_EQ(c.priority(), kPriorityDisable);
  State st;
  st.position = {0.3, 0.2, 0.015};
  for (long k = 0; k < 10; ++k) c.Update(k * 0.001, st);
  // step 10 (tick 9) is the first 100 Hz high-level tick
  EXPECT_EQ(c.priority(), kPriorityHighLevel);
  EXPECT_DOUBLE_EQ(c.last_setpoint_time(), 0.009);
  // take-off plans from the state the idle commander last saw
  Packet to;
  to.kind = Packet::Kind::kTakeoff;
  to.a[2] = 1.0;
  to.duration = 2.0;
  c.Receive(to, 0.0095);
  Setpoint sp;
  for (long k = 10; k <= 1009; ++k) sp = c.Update(k * 0.001, st);
  // tick 1009 is the high-level tick at t = 1.009 s, 1.0 s after take-off
  EXPECT_NEAR(sp.position[2],
              0.015 + (1.0 - 0.015) * SmoothStep7((1.009 - 0.0095) / 2.0),
              1e-12);
  EXPECT_DOUBLE_EQ(sp.position[0], 0.3);
}

TEST(FirmwareCommander, CrtpWinsAndNotifyStopHandsBackToTheHighLevel) {
  FirmwareCommander c;
  State st;
  st.position = {0.0, 0.0, 1.0};
  st.yaw_deg = 90.0;
  for (long k = 0; k < 20; ++k) c.Update(k * 0.001, st);
  Packet low;
  low.sp.x = low.sp.y = low.sp.z = Mode::kAbs;
  low.sp.position = {0.5, 0.0, 1.0};
  c.Receive(low, 0.020);
  EXPECT_EQ(c.priority(), kPriorityCrtp);
  // the idle planner's null set-point (priority 1) no longer gets through
  Setpoint sp;
  for (long k = 20; k <= 100; ++k) sp = c.Update(k * 0.001, st);
  EXPECT_EQ(sp.x, Mode::kAbs);
  EXPECT_DOUBLE_EQ(sp.position[0], 0.5);
  // a high-level go_to now plans, but loses to the CRTP priority
  Packet go;
  go.kind = Packet::Kind::kGoTo;
  go.a[0] = 1.0;
  go.a[2] = 1.0;
  go.duration = 1.0;
  c.Receive(go, 0.101);
  EXPECT_TRUE(c.planner_flying());
  for (long k = 101; k <= 150; ++k) sp = c.Update(k * 0.001, st);
  EXPECT_DOUBLE_EQ(sp.position[0], 0.5);
  // notify-setpoint-stop: the next 100 Hz tick is the planner's
  Packet notify;
  notify.kind = Packet::Kind::kNotifyStop;
  c.Receive(notify, 0.151);
  EXPECT_EQ(c.priority(), kPriorityHighLevel);
  for (long k = 151; k <= 159; ++k) sp = c.Update(k * 0.001, st);
  EXPECT_NEAR(sp.position[0], 0.0 + 1.0 * SmoothStep7(0.058), 1e-6);
  // a streamed set-point takes over again and stops the planner
  c.Receive(low, 0.160);
  EXPECT_TRUE(c.planner_idle());
}

TEST(FirmwareCommander, WatchdogLevelsAt500MsAndLocksAfter2s) {
  FirmwareCommander c;
  Packet low;
  low.sp.x = low.sp.y = low.sp.z = Mode::kAbs;
  low.sp.position = {0.5, 0.0, 1.0};
  c.Receive(low, 0.0);
  EXPECT_EQ(c.Update(0.500, {}).x, Mode::kAbs);  // 500 ticks: not yet
  const Setpoint level = c.Update(0.501, {});
  EXPECT_EQ(level.x, Mode::kDisable);
  EXPECT_EQ(level.roll, Mode::kAbs);
  EXPECT_EQ(level.roll_deg, 0.0);
  EXPECT_EQ(level.z, Mode::kAbs);  // height held
  EXPECT_EQ(c.Update(2.000, {}).z, Mode::kAbs);
  EXPECT_FALSE(c.locked());
  EXPECT_EQ(c.Update(2.001, {}).z, Mode::kDisable);
  EXPECT_TRUE(c.locked());
  // locked: a new set-point does not fly until a reset (reboot)
  c.Receive(low, 2.002);
  EXPECT_EQ(c.Update(2.002, {}).z, Mode::kDisable);
  c.Reset();
  c.Receive(low, 0.0);
  EXPECT_EQ(c.Update(0.0, {}).z, Mode::kAbs);
}

TEST(FirmwareCommander, GroupMasksSelectWhoFlies) {
  FirmwareCommander c;
  for (long k = 0; k < 10; ++k) c.Update(k * 0.001, {});
  Packet mask;
  mask.kind = Packet::Kind::kGroupMask;
  mask.group_mask = 0b0010;
  c.Receive(mask, 0.0095);
  Packet to;
  to.kind = Packet::Kind::kTakeoff;
  to.a[2] = 1.0;
  to.duration = 2.0;
  to.group_mask = 0b0001;  // another group
  c.Receive(to, 0.0095);
  EXPECT_TRUE(c.planner_idle());
  to.group_mask = 0b0110;
  c.Receive(to, 0.0095);
  EXPECT_TRUE(c.planner_flying());
}

}  // namespace
}  // namespace pg::cf

namespace pg::cf {
namespace {

// A circle of radius r and period T (x = r cos, y = r sin of 2 pi t / T,
// z = 0, yaw = 0) as pieces of 1 s: each the degree-7 Taylor polynomial at
// the piece's start (error < (2 pi / T)^8 r / 8! per piece: 3e-6 m here).
std::vector<cflib::Poly4D> Circle(double r, double period, int pieces) {
  const double w = 2.0 * std::numbers::pi / period;
  std::vector<cflib::Poly4D> out;
  for (int k = 0; k < pieces; ++k) {
    cflib::Poly4D p;
    p.duration = 1.0;
    double fact = 1.0, wn = 1.0;
    for (int n = 0; n < 8; ++n) {
      if (n > 0) fact *= n;
      const double phase = w * k + n * std::numbers::pi / 2;  // d^n/dt^n
      p.x.values[n] = r * wn * std::cos(phase) / fact;
      p.y.values[n] = r * wn * std::sin(phase) / fact;
      wn *= w;
    }
    out.push_back(p);
  }
  return out;
}

TEST(CflibTrajectory, UploadedPiecesFlyScaledAndShiftedLikeTheFirmware) {
  Commander link;
  cflib::Crazyflie cf(link);
  cf.trajectory_memory.trajectory = Circle(0.3, 8.0, 4);
  ASSERT_TRUE(cf.trajectory_memory.write_data_sync());
  cf.high_level_commander.define_trajectory(1, 0, 4);
  State st;
  st.position = {1.0, 2.0, 0.5};
  Ticks(link, 0, 99, st);  // the idle planner learns the position
  cf.high_level_commander.takeoff(0.5, 1.0);  // straight up: in place
  Ticks(link, 100, 1099, st);
  cf.high_level_commander.start_trajectory(1, 2.0, true);  // 2x slower
  // sent in the 10 ms slot at tick 1100, so t_begin = 1.100 s
  Setpoint sp;
  for (long k = 1100; k <= 1100 + 4000; ++k) {
    sp = link.Update(k * 0.001, st);
    if ((k - 1100) % 500 == 9) {  // a high-level tick, every 0.5 s
      const double t = (k - 1100) * 0.001;
      // relative: the circle's start (0.3, 0) moved to (1, 2); time / 2
      const double a = 2.0 * std::numbers::pi / 8.0 * (t / 2.0);
      EXPECT_NEAR(sp.position[0], 1.0 + 0.3 * std::cos(a) - 0.3, 1e-5) << t;
      EXPECT_NEAR(sp.position[1], 2.0 + 0.3 * std::sin(a), 1e-5) << t;
      EXPECT_NEAR(sp.velocity[1],
                  0.3 * 2.0 * std::numbers::pi / 16.0 * std::cos(a), 1e-5);
    }
  }
  // after the end (8 s at half speed): the end point, at rest
  sp = Ticks(link, 5101, 9109, st);
  EXPECT_NEAR(sp.position[0], 1.0 + 0.3 * std::cos(std::numbers::pi) - 0.3,
              1e-5);
  EXPECT_EQ(sp.velocity[0], 0.0);
  // what does not fit the 4096-byte memory is refused (31 pieces do)
  cf.trajectory_memory.trajectory = Circle(0.3, 8.0, 32);
  EXPECT_FALSE(cf.trajectory_memory.write_data_sync());
  cf.trajectory_memory.trajectory = Circle(0.3, 8.0, 31);
  EXPECT_TRUE(cf.trajectory_memory.write_data_sync());
  EXPECT_THROW(
      cf.high_level_commander.start_trajectory(1, 1.0, false, false, true),
      std::invalid_argument);
}

}  // namespace
}  // namespace pg::cf
