#include "controllers/crazyflie/cascade.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/crazyflie/params.h"

namespace pg::cf {
namespace {

constexpr double kInt16Max = 32767.0;

double SatInt16(double v) { return std::clamp(v, -kInt16Max - 1.0, kInt16Max); }

}  // namespace

CascadeGains DefaultGains() { return CascadeGains{}; }

double WrapDeg(double a) {
  double r = std::fmod(a + 180.0, 360.0);
  if (r <= 0.0) r += 360.0;
  return r - 180.0;
}

AttitudeController::AttitudeController(const CascadeGains& g, double rate_hz) {
  const double dt = 1.0 / rate_hz;
  roll_ = Pid(g.roll, dt);
  pitch_ = Pid(g.pitch, dt);
  yaw_ = Pid(g.yaw, dt);
  roll_rate_ = Pid(g.roll_rate, dt);
  pitch_rate_ = Pid(g.pitch_rate, dt);
  yaw_rate_ = Pid(g.yaw_rate, dt);
}

std::array<double, 3> AttitudeController::CorrectAttitude(
    const std::array<double, 3>& actual, const std::array<double, 3>& desired) {
  roll_.set_desired(desired[0]);
  const double p = roll_.Update(actual[0]);
  pitch_.set_desired(desired[1]);
  const double q = pitch_.Update(actual[1]);
  // yaw error wrapped to +-180 deg before the PID sees it
  yaw_.set_desired(desired[2]);
  yaw_.set_error(WrapDeg(desired[2] - actual[2]));
  const double r = yaw_.Update(actual[2], false);
  return {p, q, r};
}

std::array<double, 3> AttitudeController::CorrectRate(
    const std::array<double, 3>& actual, const std::array<double, 3>& desired) {
  roll_rate_.set_desired(desired[0]);
  pitch_rate_.set_desired(desired[1]);
  yaw_rate_.set_desired(desired[2]);
  return {SatInt16(roll_rate_.Update(actual[0])),
          SatInt16(pitch_rate_.Update(actual[1])),
          SatInt16(yaw_rate_.Update(actual[2]))};
}

void AttitudeController::Reset() {
  roll_.Reset();
  pitch_.Reset();
  yaw_.Reset();
  roll_rate_.Reset();
  pitch_rate_.Reset();
  yaw_rate_.Reset();
}

PositionController::PositionController(const CascadeGains& g, double rate_hz)
    : g_(g) {
  const double dt = 1.0 / rate_hz;
  x_ = Pid(g.x, dt);
  y_ = Pid(g.y, dt);
  z_ = Pid(g.z, dt);
  vx_ = Pid(g.vx, dt);
  vy_ = Pid(g.vy, dt);
  vz_ = Pid(g.vz, dt);
  x_.set_output_limit(g.xy_vel_max * g.vel_max_overhead);
  y_.set_output_limit(g.xy_vel_max * g.vel_max_overhead);
  z_.set_output_limit(std::max(g.z_vel_max, 0.5) * g.vel_max_overhead);
  vx_.set_output_limit(g.rp_limit_deg * g.rp_limit_overhead);
  vy_.set_output_limit(g.rp_limit_deg * g.rp_limit_overhead);
  vz_.set_output_limit(kPwmMax / 2.0 / g.thrust_scale);
}

std::array<double, 3> PositionController::Update(Setpoint sp, const State& st) {
  const double yaw = st.yaw_deg * std::numbers::pi / 180.0;
  const double c = std::cos(yaw), s = std::sin(yaw);
  // position loop in the yaw-aligned body frame
  const double sp_bx = sp.position[0] * c + sp.position[1] * s;
  const double sp_by = -sp.position[0] * s + sp.position[1] * c;
  const double st_bx = st.position[0] * c + st.position[1] * s;
  const double st_by = -st.position[0] * s + st.position[1] * c;
  const double gvx = sp.velocity[0], gvy = sp.velocity[1];
  if (sp.x == Mode::kAbs) {
    x_.set_desired(sp_bx);
    sp.velocity[0] = x_.Update(st_bx);
  } else if (!sp.velocity_body) {
    sp.velocity[0] = gvx * c + gvy * s;
  }
  if (sp.y == Mode::kAbs) {
    y_.set_desired(sp_by);
    sp.velocity[1] = y_.Update(st_by);
  } else if (!sp.velocity_body) {
    sp.velocity[1] = -gvx * s + gvy * c;
  }
  if (sp.z == Mode::kAbs) {
    z_.set_desired(sp.position[2]);
    sp.velocity[2] = z_.Update(st.position[2]);
  }

  // velocity loop: body-frame velocities to tilt, vertical to thrust
  const double st_bvx = st.velocity[0] * c + st.velocity[1] * s;
  const double st_bvy = -st.velocity[0] * s + st.velocity[1] * c;
  vx_.set_desired(sp.velocity[0]);
  vy_.set_desired(sp.velocity[1]);
  vz_.set_desired(sp.velocity[2]);
  double pitch = -vx_.Update(st_bvx);
  double roll = -vy_.Update(st_bvy);
  roll = std::clamp(roll, -g_.rp_limit_deg, g_.rp_limit_deg);
  pitch = std::clamp(pitch, -g_.rp_limit_deg, g_.rp_limit_deg);
  double thrust = vz_.Update(st.velocity[2]) * g_.thrust_scale + g_.thrust_base;
  thrust = std::clamp(std::max(thrust, g_.thrust_min), 0.0, kPwmMax);
  return {roll, pitch, thrust};
}

void PositionController::Reset() {
  x_.Reset();
  y_.Reset();
  z_.Reset();
  vx_.Reset();
  vy_.Reset();
  vz_.Reset();
}

PidCascade::PidCascade(const CascadeGains& g)
    : g_(g), att_(g, kAttitudeRateHz), pos_(g, kPositionRateHz) {}

Control PidCascade::Tick(const Setpoint& sp, const State& st,
                         const std::array<double, 3>& gyro_dps) {
  const bool att_tick = tick_ % (kMainRateHz / kAttitudeRateHz) == 0;
  const bool pos_tick = tick_ % (kMainRateHz / kPositionRateHz) == 0;
  ++tick_;

  // yaw set-point: integrate a rate command or take the absolute one
  if (att_tick) {
    if (sp.yaw == Mode::kVelocity) {
      att_des_[2] = WrapDeg(att_des_[2] + sp.yaw_rate / kAttitudeRateHz);
    } else {
      att_des_[2] = sp.yaw_deg;
    }
  }
  if (pos_tick) {
    const std::array<double, 3> out = pos_.Update(sp, st);
    att_des_[0] = out[0];
    att_des_[1] = out[1];
    thrust_ = out[2];
  }
  if (att_tick) {
    // manual overrides of the position loop's output
    if (sp.z == Mode::kDisable) thrust_ = sp.thrust;
    if (sp.x == Mode::kDisable || sp.y == Mode::kDisable) {
      att_des_[0] = sp.roll_deg;
      att_des_[1] = sp.pitch_deg;
    }
    rate_des_ =
        att_.CorrectAttitude({st.roll_deg, st.pitch_deg, st.yaw_deg}, att_des_);
    if (sp.roll == Mode::kVelocity) {
      rate_des_[0] = sp.roll_rate;
      att_.ResetRollAttitude();
    }
    if (sp.pitch == Mode::kVelocity) {
      rate_des_[1] = sp.pitch_rate;
      att_.ResetPitchAttitude();
    }
    // the firmware's pitch rate is minus the right-handed gyro y
    const std::array<double, 3> out =
        att_.CorrectRate({gyro_dps[0], -gyro_dps[1], gyro_dps[2]}, rate_des_);
    control_.roll = out[0];
    control_.pitch = out[1];
    control_.yaw = -out[2];
  }
  control_.thrust = thrust_;

  // zero thrust: motors off and all integrators cleared
  if (control_.thrust <= 0.0) {
    control_ = Control{};
    att_.Reset();
    pos_.Reset();
    att_des_[2] = st.yaw_deg;
  }
  return control_;
}

void PidCascade::Reset() {
  att_.Reset();
  pos_.Reset();
  tick_ = 0;
  att_des_ = {};
  rate_des_ = {};
  thrust_ = 0;
  control_ = Control{};
}

}  // namespace pg::cf
