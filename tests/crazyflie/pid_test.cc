// The PID block and its derivative filter against their closed forms.
#include "controllers/crazyflie/pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace pg::cf {
namespace {

// |H(e^{jw})| of the filter's biquad at frequency f [Hz], sampled at fs.
double Gain(const Lpf2& f, double hz, double fs) {
  const std::complex<double> z =
      std::polar(1.0, 2.0 * std::numbers::pi * hz / fs);
  const std::complex<double> zi = 1.0 / z;
  const std::complex<double> num = f.b0() * (1.0 + 2.0 * zi + zi * zi);
  const std::complex<double> den = 1.0 + f.a1() * zi + f.a2() * zi * zi;
  return std::abs(num / den);
}

TEST(Lpf2, UnitDcGainAndMinus3dBAtCutoff) {
  Lpf2 f(500.0, 20.0);
  ASSERT_FALSE(f.passthrough());
  EXPECT_NEAR(Gain(f, 0.0, 500.0), 1.0, 1e-12);
  // Butterworth: |H| = 1/sqrt(2) exactly at the (pre-warped) cutoff
  EXPECT_NEAR(Gain(f, 20.0, 500.0), 1.0 / std::sqrt(2.0), 1e-9);
  // second order: -40 dB/decade, so at 10 fc well below 0.05 (bilinear adds a
  // zero at fs/2)
  EXPECT_LT(Gain(f, 200.0, 500.0), 0.02);
  // the time-domain filter settles on a step at 1.0
  double y = 0;
  for (int i = 0; i < 500; ++i) y = f.Apply(1.0);
  EXPECT_NEAR(y, 1.0, 1e-9);
}

TEST(Lpf2, SineAtCutoffIsAttenuatedBy3dB) {
  const double fs = 100.0, fc = 20.0;
  Lpf2 f(fs, fc);
  double peak = 0;
  for (int i = 0; i < 2000; ++i) {
    const double y =
        f.Apply(std::sin(2.0 * std::numbers::pi * fc * i / fs + 0.3));
    if (i > 1000) peak = std::max(peak, std::abs(y));
  }
  // sampled peak of a 20 Hz sine at 100 Hz is within cos(pi/5) of the true
  // amplitude
  EXPECT_LE(peak, 1.0 / std::sqrt(2.0) + 1e-6);
  EXPECT_GE(peak, std::cos(std::numbers::pi / 5.0) / std::sqrt(2.0) - 1e-6);
}

TEST(Lpf2, CutoffAtOrAboveNyquistPassesThrough) {
  Lpf2 f(100.0, 50.0);
  EXPECT_TRUE(f.passthrough());
  EXPECT_EQ(f.Apply(3.25), 3.25);
}

TEST(Pid, ProportionalIntegralDerivativeTerms) {
  // rate-loop gains, 500 Hz
  PidGains g{250.0, 500.0, 2.5, 33.3};
  const double dt = 0.002;
  Pid pid(g, dt);
  pid.set_desired(10.0);
  // first step: e = 10, integral = e dt, derivative kick (e - 0)/dt
  double out = pid.Update(0.0);
  EXPECT_DOUBLE_EQ(pid.out_p(), 2500.0);
  EXPECT_DOUBLE_EQ(pid.out_i(), 500.0 * 10.0 * dt);
  EXPECT_DOUBLE_EQ(pid.out_d(), 2.5 * 10.0 / dt);
  EXPECT_DOUBLE_EQ(out, 2500.0 + 10.0 + 12500.0);
  // second step with the measurement at 4: e = 6
  out = pid.Update(4.0);
  EXPECT_DOUBLE_EQ(pid.out_p(), 1500.0);
  EXPECT_DOUBLE_EQ(pid.out_i(), 500.0 * 16.0 * dt);
  EXPECT_DOUBLE_EQ(pid.out_d(), 2.5 * (6.0 - 10.0) / dt);
}

TEST(Pid, DerivativeOnMeasurementHasNoKick) {
  PidGains g{0.0, 0.0, 1.0, 100.0};
  g.derivative = DerivativeOn::kMeasurement;
  Pid pid(g, 0.01);
  pid.set_desired(5.0);
  EXPECT_DOUBLE_EQ(pid.Update(1.0), 0.0);
  pid.set_desired(50.0);  // set-point step: no effect on D
  EXPECT_DOUBLE_EQ(pid.Update(1.5), -0.5 / 0.01);
}

TEST(Pid, IntegralIsClampedAtItsLimit) {
  // attitude-loop gains: ki 3, ilim 20 deg s
  PidGains g{6.0, 3.0, 0.0, 20.0};
  Pid pid(g, 0.002);
  pid.set_desired(30.0);
  for (int i = 0; i < 1000; ++i) pid.Update(0.0);  // 2 s at 30 deg -> 60 > 20
  EXPECT_DOUBLE_EQ(pid.integral(), 20.0);
  EXPECT_DOUBLE_EQ(pid.out_i(), 60.0);
  pid.set_desired(-30.0);
  for (int i = 0; i < 1000; ++i) pid.Update(0.0);
  EXPECT_DOUBLE_EQ(pid.integral(), -20.0);
  pid.Reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
}

TEST(Pid, OutputLimit) {
  PidGains g{10.0, 0.0, 0.0, 1.0, 22.0};
  Pid pid(g, 0.01);
  pid.set_desired(100.0);
  EXPECT_DOUBLE_EQ(pid.Update(0.0), 22.0);
  pid.set_desired(-100.0);
  EXPECT_DOUBLE_EQ(pid.Update(0.0), -22.0);
}

TEST(Pid, FilteredDerivativeConvergesToTheRamp) {
  // derivative of a ramp of slope 3 through the 20 Hz filter at 100 Hz
  PidGains g{0.0, 0.0, 1.0, 1.0, 0.0, true, 20.0};
  Pid pid(g, 0.01);
  double out = 0;
  for (int i = 0; i < 200; ++i) {
    pid.set_desired(3.0 * 0.01 * i);
    out = pid.Update(0.0);
  }
  EXPECT_NEAR(out, 3.0, 1e-9);  // unit DC gain
}

}  // namespace
}  // namespace pg::cf
