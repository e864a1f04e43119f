#include "controllers/crazyflie/commander.h"

#include <algorithm>

namespace pg::cf {

void Commander::Reset() {
  link_.Reset();
  onboard_.Reset();
  exact_.Reset();
}

void Commander::UseFirmwareCommander() {
  use_exact_ = true;
  link_.SetFifo(true, false);
}

void Commander::send_position_setpoint(double x, double y, double z,
                                       double yaw) {
  Packet p;
  p.sp.x = p.sp.y = p.sp.z = Mode::kAbs;
  p.sp.yaw = Mode::kAbs;
  p.sp.position = {x, y, z};
  p.sp.yaw_deg = yaw;
  link_.Queue(p);
}

void Commander::send_velocity_world_setpoint(double vx, double vy, double vz,
                                             double yawrate) {
  Packet p;
  p.sp.x = p.sp.y = p.sp.z = Mode::kVelocity;
  p.sp.yaw = Mode::kVelocity;
  p.sp.velocity = {vx, vy, vz};
  p.sp.yaw_rate = yawrate;
  link_.Queue(p);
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
  link_.Queue(p);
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
  link_.Queue(p);
}

void Commander::send_full_state_setpoint(const std::array<double, 3>& pos,
                                         const std::array<double, 3>& vel,
                                         const std::array<double, 3>& acc,
                                         double yaw_deg) {
  Packet p;
  p.sp.x = p.sp.y = p.sp.z = Mode::kAbs;
  p.sp.yaw = Mode::kAbs;
  p.sp.position = pos;
  p.sp.velocity = vel;
  p.sp.acceleration = acc;
  p.sp.acceleration_set = true;
  p.sp.yaw_deg = yaw_deg;
  link_.Queue(p);
}

void Commander::send_stop_setpoint() {
  Packet p;
  p.kind = Packet::Kind::kStop;
  link_.Queue(p);
}

void Commander::Move(Packet::Kind kind, double x, double y, double z,
                     double yaw, double duration, bool relative) {
  Packet p;
  p.kind = kind;
  p.a[0] = x;
  p.a[1] = y;
  p.a[2] = z;
  p.a[3] = yaw;
  p.duration = duration;
  p.relative = relative;
  link_.Queue(p);
}

void Commander::takeoff(double height, double duration_s) {
  Move(Packet::Kind::kTakeoff, 0, 0, height, 0, duration_s);
}

void Commander::land(double height, double duration_s) {
  Move(Packet::Kind::kLand, 0, 0, height, 0, duration_s);
}

void Commander::go_to(double x, double y, double z, double yaw,
                      double duration_s, bool relative) {
  Move(Packet::Kind::kGoTo, x, y, z, yaw, duration_s, relative);
}

void Commander::stop() {
  Packet p;
  p.kind = Packet::Kind::kHlStop;
  link_.Queue(p);
}

Setpoint Commander::Update(double t, const State& st) {
  link_.Transmit(t);
  Packet p;
  if (use_exact_) {
    exact_.Boot(st);
    while (link_.Receive(t, p)) exact_.Receive(p, t);
    return exact_.Update(t, st);
  }
  while (link_.Receive(t, p)) onboard_.Receive(p, st, t);
  return onboard_.Update(t);
}

}  // namespace pg::cf
