// Loops of the PID cascade against hand-computed outputs, loop scheduling.
#include "controllers/crazyflie/cascade.h"

#include <gtest/gtest.h>

namespace pg::cf {
namespace {

TEST(Cascade, WrapDeg) {
  EXPECT_DOUBLE_EQ(WrapDeg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(WrapDeg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(WrapDeg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapDeg(540.0), 180.0);
}

TEST(AttitudeLoop, FirstStepOutputs) {
  AttitudeController att(DefaultGains(), 500.0);
  // roll error 5 deg: 6*5 + 3*5*0.002
  const auto r = att.CorrectAttitude({0, 0, 0}, {5, 0, 0});
  EXPECT_DOUBLE_EQ(r[0], 30.0 + 0.03);
  // yaw error wraps: desired 170, actual -170 -> error -20
  const auto y = att.CorrectAttitude({0, 0, -170}, {0, 0, 170});
  EXPECT_NEAR(y[2], 6.0 * -20.0 + 1.0 * -20.0 * 0.002 + 0.35 * -20.0 / 0.002,
              1e-9);
}

TEST(RateLoop, FirstStepAndInt16Saturation) {
  AttitudeController att(DefaultGains(), 500.0);
  const auto o = att.CorrectRate({0, 0, 0}, {10, 0, 4});
  EXPECT_DOUBLE_EQ(o[0], 250.0 * 10 + 500.0 * 10 * 0.002 + 2.5 * 10 / 0.002);
  EXPECT_DOUBLE_EQ(o[2], 120.0 * 4 + 16.7 * 4 * 0.002);
  AttitudeController att2(DefaultGains(), 500.0);
  const auto s = att2.CorrectRate({0, 0, 0}, {1000, -1000, 0});
  EXPECT_DOUBLE_EQ(s[0], 32767.0);
  EXPECT_DOUBLE_EQ(s[1], -32768.0);
}

TEST(VelocityLoop, HoverThrustIsTheBaseAndErrorsScale) {
  PositionController pos(DefaultGains(), 100.0);
  Setpoint sp;
  sp.x = sp.y = sp.z = Mode::kVelocity;
  State st;
  auto out = pos.Update(sp, st);
  EXPECT_DOUBLE_EQ(out[2], 36000.0);
  // vz error 0.1 m/s: (25*0.1 + 15*0.1*0.01) * 1000 + 36000
  PositionController pos2(DefaultGains(), 100.0);
  sp.velocity = {0.1, 0.0, 0.1};
  out = pos2.Update(sp, st);
  EXPECT_NEAR(out[2], 36000.0 + 2515.0, 1e-9);
  // vx error 0.1: pitch = -(25*0.1 + 1*0.1*0.01) -> nose down (legacy negative)
  EXPECT_NEAR(out[1], -2.501, 1e-12);
}

TEST(VelocityLoop, TiltAndThrustLimits) {
  PositionController pos(DefaultGains(), 100.0);
  Setpoint sp;
  sp.x = sp.y = sp.z = Mode::kVelocity;
  sp.velocity = {5.0, -5.0, -5.0};
  const auto out = pos.Update(sp, State{});
  EXPECT_DOUBLE_EQ(out[1], -20.0);
  EXPECT_DOUBLE_EQ(out[0], 20.0);     // -vy error -> roll right
  EXPECT_DOUBLE_EQ(out[2], 20000.0);  // floored at thrust_min
}

TEST(PositionLoop, VelocityCommandIsLimited) {
  PositionController pos(DefaultGains(), 100.0);
  Setpoint sp;
  sp.x = sp.y = sp.z = Mode::kAbs;
  sp.position = {0.2, 0.0, 10.0};
  const auto out = pos.Update(sp, State{});
  // x: velocity 2*0.2 = 0.4 -> pitch -(25*0.4 + 0.4*0.01) = -10.004
  EXPECT_NEAR(out[1], -10.004, 1e-9);
  // z: 2*10 capped at 1.1 m/s -> (25*1.1 + 15*1.1*0.01)*1000 + 36000
  EXPECT_NEAR(out[2], 36000.0 + 27665.0, 1e-6);
}

TEST(PidCascade, LoopsRunAtTheirRates) {
  PidCascade c;
  Setpoint sp;
  sp.roll = sp.pitch = Mode::kAbs;
  sp.yaw = Mode::kVelocity;
  sp.thrust = 30000;
  State st;
  // the roll rate loop's integral grows only on attitude ticks (every 2nd)
  sp.roll_deg = 1.0;
  c.Tick(sp, st, {0, 0, 0});
  const double r0 = c.rate_desired()[0];
  EXPECT_NEAR(r0, 6.0 + 3.0 * 0.002, 1e-12);
  const Control c1 = c.Tick(sp, st, {0, 0, 0});  // tick 1: held
  EXPECT_DOUBLE_EQ(c.rate_desired()[0], r0);
  EXPECT_DOUBLE_EQ(c1.thrust, 30000.0);
  c.Tick(sp, st, {0, 0, 0});  // tick 2: updated, integral doubled
  EXPECT_NEAR(c.rate_desired()[0], 6.0 + 3.0 * 0.004, 1e-12);
  EXPECT_EQ(c.tick(), 3);
}

TEST(PidCascade, PitchUsesMinusGyroYAndYawIsNegated) {
  PidCascade c;
  Setpoint sp;
  sp.roll = sp.pitch = Mode::kVelocity;
  sp.yaw = Mode::kVelocity;
  sp.thrust = 30000;
  sp.yaw_rate = 0;
  // right-handed gyro y = +1 deg/s is a legacy pitch rate of -1: the rate
  // loop pushes pitch up (positive output)
  Control out = c.Tick(sp, State{}, {0, 1.0, 0});
  EXPECT_GT(out.pitch, 0.0);
  PidCascade c2;
  // yaw spinning CCW at 10 deg/s while 0 is wanted: PID output negative,
  // negated to a positive mixer yaw (more thrust on the CCW M1/M3 rotors
  // gives a clockwise reaction torque)
  out = c2.Tick(sp, State{}, {0, 0, 10.0});
  EXPECT_GT(out.yaw, 0.0);
}

TEST(PidCascade, ZeroThrustStopsAndResets) {
  PidCascade c;
  Setpoint sp;
  sp.roll = sp.pitch = Mode::kAbs;
  sp.roll_deg = 10;
  sp.thrust = 0;
  const Control out = c.Tick(sp, State{}, {0, 0, 0});
  EXPECT_EQ(out.thrust, 0.0);
  EXPECT_EQ(out.roll, 0.0);
}

}  // namespace
}  // namespace pg::cf
