#include "controllers/crazyflie/pid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pg::cf {

Lpf2::Lpf2(double sample_hz, double cutoff_hz) {
  if (cutoff_hz <= 0.0 || cutoff_hz >= sample_hz / 2.0) return;
  // pre-warped analogue cutoff, Butterworth q = 1/sqrt(2)
  const double w = std::tan(std::numbers::pi * cutoff_hz / sample_hz);
  const double k = std::sqrt(2.0) * w;
  const double norm = 1.0 + k + w * w;
  b0_ = w * w / norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (w * w - 1.0) / norm;
  a2_ = (1.0 - k + w * w) / norm;
  passthrough_ = false;
}

double Lpf2::Apply(double x) {
  if (passthrough_) return x;
  const double d0 = x - a1_ * d1_ - a2_ * d2_;
  const double y = b0_ * d0 + b1_ * d1_ + b2_ * d2_;
  d2_ = d1_;
  d1_ = d0;
  return y;
}

Pid::Pid(const PidGains& gains, double dt)
    : gains_(gains),
      dt_(dt),
      filter_(gains.dfilter ? Lpf2(1.0 / dt, gains.dfilter_hz) : Lpf2()) {}

double Pid::Update(double measured, bool update_error) {
  if (update_error) error_ = desired_ - measured;
  out_p_ = gains_.kp * error_;

  // derivative of the error, or minus that of the measurement
  double deriv = 0.0;
  if (gains_.derivative == DerivativeOn::kError) {
    deriv = (error_ - prev_error_) / dt_;
  } else if (!first_) {
    deriv = -(measured - prev_measured_) / dt_;
  }
  if (gains_.dfilter) deriv = filter_.Apply(deriv);
  out_d_ = gains_.kd * deriv;

  // integral with anti-windup clamp
  integ_ += error_ * dt_;
  if (gains_.i_limit > 0.0)
    integ_ = std::clamp(integ_, -gains_.i_limit, gains_.i_limit);
  out_i_ = gains_.ki * integ_;

  double out = out_p_ + out_i_ + out_d_;
  if (gains_.output_limit > 0.0) {
    out = std::clamp(out, -gains_.output_limit, gains_.output_limit);
  }
  prev_error_ = error_;
  prev_measured_ = measured;
  first_ = false;
  return out;
}

void Pid::Reset() {
  error_ = prev_error_ = prev_measured_ = 0.0;
  integ_ = out_p_ = out_i_ = out_d_ = 0.0;
  first_ = true;
  filter_.Reset();
}

}  // namespace pg::cf
