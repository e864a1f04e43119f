#include "controllers/crazyflie/commander.h"

#include <algorithm>
#include <cmath>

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

Commander::Commander(const RadioConfig& radio, const WatchdogConfig& wd)
    : radio_(radio), wd_(wd), rng_(radio.seed) {}

void Commander::Reset() {
  rng_ = Rng(radio_.seed);
  now_ = next_slot_ = 0;
  have_pending_ = streaming_ = false;
  in_flight_.clear();
  low_ = Setpoint{};
  last_rx_ = -1e9;
  hl_active_ = hl_landing_ = false;
  sent_ = lost_ = delivered_ = 0;
}

void Commander::Queue(const Packet& p) {
  pending_ = p;
  have_pending_ = true;
  streaming_ = radio_.stream && p.kind == Kind::kLow;
}

void Commander::send_position_setpoint(double x, double y, double z,
                                       double yaw) {
  Packet p;
  p.sp.x = p.sp.y = p.sp.z = Mode::kAbs;
  p.sp.yaw = Mode::kAbs;
  p.sp.position = {x, y, z};
  p.sp.yaw_deg = yaw;
  Queue(p);
}

void Commander::send_velocity_world_setpoint(double vx, double vy, double vz,
                                             double yawrate) {
  Packet p;
  p.sp.x = p.sp.y = p.sp.z = Mode::kVelocity;
  p.sp.yaw = Mode::kVelocity;
  p.sp.velocity = {vx, vy, vz};
  p.sp.yaw_rate = yawrate;
  Queue(p);
}

void Commander::send_setpoint(double roll, double pitch, double yawrate,
                              double thrust) {
  Packet p;
  p.sp.roll = p.sp.pitch = Mode::kAbs;
  p.sp.yaw = Mode::kVelocity;
  p.sp.roll_deg = roll;
  p.sp.pitch_deg = pitch;
  p.sp.yaw_rate = yawrate;
  p.sp.thrust = std::clamp(thrust, 0.0, 65535.0);
  Queue(p);
}

void Commander::send_zdistance_setpoint(double roll, double pitch,
                                        double yawrate, double z) {
  Packet p;
  p.sp.z = Mode::kAbs;
  p.sp.roll = p.sp.pitch = Mode::kAbs;
  p.sp.yaw = Mode::kVelocity;
  p.sp.roll_deg = roll;
  p.sp.pitch_deg = pitch;
  p.sp.yaw_rate = yawrate;
  p.sp.position[2] = z;
  Queue(p);
}

void Commander::send_stop_setpoint() {
  Packet p;
  p.kind = Kind::kStop;
  Queue(p);
}

void Commander::takeoff(double height, double duration_s) {
  Packet p;
  p.kind = Kind::kTakeoff;
  p.a[2] = height;
  p.duration = duration_s;
  Queue(p);
}

void Commander::land(double height, double duration_s) {
  Packet p;
  p.kind = Kind::kLand;
  p.a[2] = height;
  p.duration = duration_s;
  Queue(p);
}

void Commander::go_to(double x, double y, double z, double yaw,
                      double duration_s, bool relative) {
  Packet p;
  p.kind = Kind::kGoTo;
  p.a[0] = x;
  p.a[1] = y;
  p.a[2] = z;
  p.a[3] = yaw;
  p.duration = duration_s;
  p.relative = relative;
  Queue(p);
}

void Commander::stop() {
  Packet p;
  p.kind = Kind::kHlStop;
  Queue(p);
}

void Commander::StartMove(const State& st, double t, double x, double y,
                          double z, double yaw, double duration) {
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
  hl_to_[0] = x;
  hl_to_[1] = y;
  hl_to_[2] = z;
  // shortest way round in yaw
  hl_to_[3] = hl_from_[3] + WrapDeg(yaw - hl_from_[3]);
  hl_t0_ = t;
  hl_dur_ = std::max(duration, 1e-3);
  hl_active_ = true;
}

Setpoint Commander::Planned(double t) {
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

void Commander::Receive(const Packet& p, const State& st, double t) {
  ++delivered_;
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
    case Kind::kTakeoff:
      StartMove(st, t, st.position[0], st.position[1], p.a[2], st.yaw_deg,
                p.duration);
      hl_landing_ = false;
      break;
    case Kind::kLand: {
      const double yaw = hl_active_ ? hl_to_[3] : st.yaw_deg;
      const double x = hl_active_ ? hl_to_[0] : st.position[0];
      const double y = hl_active_ ? hl_to_[1] : st.position[1];
      StartMove(st, t, x, y, p.a[2], yaw, p.duration);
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
      StartMove(st, t, g[0], g[1], g[2], g[3], p.duration);
      hl_landing_ = false;
      break;
    }
  }
}

Setpoint Commander::Update(double t, const State& st) {
  now_ = t;
  // host side: one packet per radio slot
  constexpr double kEps = 1e-9;
  while (next_slot_ <= t + kEps) {
    if (have_pending_ || streaming_) {
      ++sent_;
      const bool lost = radio_.loss > 0.0 && rng_.Uniform() < radio_.loss;
      const double jitter =
          radio_.jitter_s > 0.0 ? radio_.jitter_s * rng_.Uniform() : 0.0;
      if (lost) {
        ++lost_;
      } else {
        Packet p = pending_;
        p.arrival = next_slot_ + radio_.latency_s + jitter;
        // keep the queue ordered by arrival (equal arrivals in send order)
        auto at = std::upper_bound(
            in_flight_.begin(), in_flight_.end(), p.arrival,
            [](double a, const Packet& q) { return a < q.arrival; });
        in_flight_.insert(at, p);
      }
      have_pending_ = false;
    }
    next_slot_ += radio_.period_s;
  }
  // drone side: deliver in order of arrival
  while (!in_flight_.empty() && in_flight_.front().arrival <= t + kEps) {
    Receive(in_flight_.front(), st, t);
    in_flight_.pop_front();
  }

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
  Setpoint sp = low_;
  if (age > wd_.stabilize_s) {
    sp.x = sp.y = Mode::kDisable;
    sp.roll = sp.pitch = Mode::kAbs;
    sp.yaw = Mode::kVelocity;
    sp.roll_deg = sp.pitch_deg = 0.0;
    sp.yaw_rate = 0.0;
  }
  return sp;
}

}  // namespace pg::cf
