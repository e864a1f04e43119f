#include "controllers/crazyflie/onboard_commander.h"

#include <algorithm>

namespace pg::cf {

double SmoothStep7(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double t4 = t * t * t * t;
  return t4 * (35.0 - 84.0 * t + 70.0 * t * t - 20.0 * t * t * t);
}

double SmoothStep7Dot(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  const double t3 = tau * tau * tau;
  return t3 *
         (140.0 - 420.0 * tau + 420.0 * tau * tau - 140.0 * tau * tau * tau);
}

void OnboardCommander::Reset() {
  low_ = Setpoint{};
  last_rx_ = -1e9;
  hl_active_ = hl_landing_ = false;
}

void OnboardCommander::StartMove(const State& st, double t, const double to[4],
                                 double duration) {
  // start from the planner's current target if a move is running
  if (hl_active_) {
    const Setpoint cur = Planned(t);
    hl_from_[0] = cur.position[0];
    hl_from_[1] = cur.position[1];
    hl_from_[2] = cur.position[2];
    hl_from_[3] = cur.yaw_deg;
  } else {
    hl_from_[0] = st.position[0];
    hl_from_[1] = st.position[1];
    hl_from_[2] = st.position[2];
    hl_from_[3] = st.yaw_deg;
  }
  hl_to_[0] = to[0];
  hl_to_[1] = to[1];
  hl_to_[2] = to[2];
  // shortest way round in yaw
  hl_to_[3] = hl_from_[3] + WrapDeg(to[3] - hl_from_[3]);
  hl_t0_ = t;
  hl_dur_ = std::max(duration, 1e-3);
  hl_active_ = true;
}

Setpoint OnboardCommander::Planned(double t) const {
  const double tau = (t - hl_t0_) / hl_dur_;
  const double s = SmoothStep7(tau);
  const double ds = SmoothStep7Dot(tau) / hl_dur_;
  Setpoint sp;
  sp.x = sp.y = sp.z = sp.yaw = Mode::kAbs;
  for (int k = 0; k < 3; ++k) {
    sp.position[k] = hl_from_[k] + s * (hl_to_[k] - hl_from_[k]);
    sp.velocity[k] = ds * (hl_to_[k] - hl_from_[k]);
  }
  sp.yaw_deg = WrapDeg(hl_from_[3] + s * (hl_to_[3] - hl_from_[3]));
  return sp;
}

void OnboardCommander::Receive(const Packet& p, const State& st, double t) {
  using Kind = Packet::Kind;
  last_rx_ = t;
  switch (p.kind) {
    case Kind::kLow:
      // a streamed set-point takes priority over the planner
      hl_active_ = hl_landing_ = false;
      low_ = p.sp;
      break;
    case Kind::kStop:
    case Kind::kHlStop:
      hl_active_ = hl_landing_ = false;
      low_ = Setpoint{};
      break;
    case Kind::kTakeoff: {
      const double to[4] = {st.position[0], st.position[1], p.a[2], st.yaw_deg};
      StartMove(st, t, to, p.duration);
      hl_landing_ = false;
      break;
    }
    case Kind::kLand: {
      const double to[4] = {hl_active_ ? hl_to_[0] : st.position[0],
                            hl_active_ ? hl_to_[1] : st.position[1], p.a[2],
                            hl_active_ ? hl_to_[3] : st.yaw_deg};
      StartMove(st, t, to, p.duration);
      hl_landing_ = true;
      break;
    }
    case Kind::kGoTo: {
      double g[4] = {p.a[0], p.a[1], p.a[2], p.a[3]};
      if (p.relative) {
        const Setpoint cur = hl_active_ ? Planned(t) : Setpoint{};
        const double base[4] = {hl_active_ ? cur.position[0] : st.position[0],
                                hl_active_ ? cur.position[1] : st.position[1],
                                hl_active_ ? cur.position[2] : st.position[2],
                                hl_active_ ? cur.yaw_deg : st.yaw_deg};
        for (int k = 0; k < 4; ++k) g[k] += base[k];
      }
      StartMove(st, t, g, p.duration);
      hl_landing_ = false;
      break;
    }
    case Kind::kNotifyStop:  // firmware_commander.h only
    case Kind::kGroupMask:
    case Kind::kDefineTrajectory:
    case Kind::kStartTrajectory:
      break;
  }
}

Setpoint OnboardCommander::Update(double t) {
  // planner output; a finished landing turns the motors off
  if (hl_active_) {
    if (hl_landing_ && t - hl_t0_ >= hl_dur_) {
      hl_active_ = hl_landing_ = false;
      low_ = Setpoint{};
      last_rx_ = t;
      return Setpoint{};
    }
    return Planned(t);
  }
  // watchdog on streamed set-points
  const double age = t - last_rx_;
  if (age > wd_.shutdown_s) return Setpoint{};
  return age > wd_.stabilize_s ? LevelledOut(low_) : low_;
}

Setpoint LevelledOut(Setpoint sp) {
  sp.x = sp.y = Mode::kDisable;
  sp.roll = sp.pitch = Mode::kAbs;
  sp.yaw = Mode::kVelocity;
  sp.roll_deg = sp.pitch_deg = 0.0;
  sp.yaw_rate = 0.0;
  return sp;
}

}  // namespace pg::cf
