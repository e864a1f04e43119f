#include "controllers/crazyflie/cflib.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pg::cf::cflib {
namespace {

// struct.pack('<f'): a Python float goes out as a float
double F(double v) { return static_cast<float>(v); }

// cflib vector_to_mm_16bit with struct.pack('<h'), then the firmware's
// value / 1000.0f (fullStateDecoder)
double Mm16(double v, const char* what) {
  const double mm = std::trunc(v * 1000.0);  // Python int(): towards zero
  if (!(mm >= -32768.0 && mm <= 32767.0))
    throw std::out_of_range(
        std::string("send_full_state_setpoint: ") + what +
        " out of the int16 millimetre range: " + std::to_string(v));
  return static_cast<float>(mm) / 1000.0f;
}

void CheckGroupMask(int g) {
  if (g < 0 || g > 255)
    throw std::invalid_argument("group_mask must be 0..255, got " +
                                std::to_string(g));
}

Packet Move(Packet::Kind kind, int group_mask) {
  CheckGroupMask(group_mask);
  Packet p;
  p.kind = kind;
  p.group_mask = group_mask;
  return p;
}

}  // namespace

void Commander::send_setpoint(double roll, double pitch, double yawrate,
                              int thrust) {
  if (thrust > 0xFFFF || thrust < 0)
    throw std::invalid_argument("Thrust must be between 0 and 0xFFFF");
  if (x_mode_) {
    const double r = 0.707 * (roll - pitch), q = 0.707 * (roll + pitch);
    roll = r;
    pitch = q;
  }
  // commander.py packs (roll, -pitch, yawrate, thrust); the RPYT decoder
  // (default angle mode, yaw rate mode, x-mode) takes roll and pitch as
  // they are and negates the legacy yaw rate
  Packet p;
  p.rpyt = true;
  p.sp.roll = p.sp.pitch = Mode::kAbs;
  p.sp.yaw = Mode::kVelocity;
  p.sp.roll_deg = F(roll);
  p.sp.pitch_deg = F(-pitch);
  p.sp.yaw_rate = -F(yawrate);
  p.sp.thrust = thrust;
  link_->Send(p);
}

void Commander::send_notify_setpoint_stop(
    std::int64_t remain_valid_milliseconds) {
  if (remain_valid_milliseconds < 0 ||
      remain_valid_milliseconds > std::numeric_limits<std::uint32_t>::max())
    throw std::out_of_range("remain_valid_milliseconds must fit a uint32");
  Packet p;
  p.kind = Packet::Kind::kNotifyStop;
  link_->Send(p);
}

void Commander::send_stop_setpoint() {
  Packet p;
  p.kind = Packet::Kind::kStop;
  link_->Send(p);
}

void Commander::send_velocity_world_setpoint(double vx, double vy, double vz,
                                             double yawrate) {
  Packet p;  // TYPE_VELOCITY_WORLD, velocityDecoder
  p.sp.x = p.sp.y = p.sp.z = Mode::kVelocity;
  p.sp.velocity = {F(vx), F(vy), F(vz)};
  p.sp.yaw = Mode::kVelocity;
  p.sp.yaw_rate = F(yawrate);
  link_->Send(p);
}

void Commander::send_zdistance_setpoint(double roll, double pitch,
                                        double yawrate, double zdistance) {
  Packet p;  // TYPE_ZDISTANCE, zDistanceDecoder
  p.sp.z = Mode::kAbs;
  p.sp.position[2] = F(zdistance);
  p.sp.yaw = Mode::kVelocity;
  p.sp.yaw_rate = F(yawrate);
  p.sp.roll = p.sp.pitch = Mode::kAbs;
  p.sp.roll_deg = F(roll);
  p.sp.pitch_deg = F(pitch);
  link_->Send(p);
}

void Commander::send_hover_setpoint(double vx, double vy, double yawrate,
                                    double zdistance) {
  Packet p;  // TYPE_HOVER, hoverDecoder
  p.sp.z = Mode::kAbs;
  p.sp.position[2] = F(zdistance);
  p.sp.yaw = Mode::kVelocity;
  p.sp.yaw_rate = F(yawrate);
  p.sp.x = p.sp.y = Mode::kVelocity;
  p.sp.velocity = {F(vx), F(vy), 0.0};
  p.sp.velocity_body = true;
  link_->Send(p);
}

void Commander::send_full_state_setpoint(
    const std::array<double, 3>& pos, const std::array<double, 3>& vel,
    const std::array<double, 3>& acc, const std::array<double, 4>& orientation,
    double rollrate, double pitchrate, double yawrate) {
  Packet p;  // TYPE_FULL_STATE, fullStateDecoder
  p.sp.x = p.sp.y = p.sp.z = Mode::kAbs;
  for (int k = 0; k < 3; ++k) {
    p.sp.position[k] = Mm16(pos[k], "pos");
    p.sp.velocity[k] = Mm16(vel[k], "vel");
    p.sp.acceleration[k] = Mm16(acc[k], "acc");
  }
  p.sp.acceleration_set = true;
  // rates: cflib packs deg/s x 1000, the firmware reads milliradians/s
  const double mrad2deg = 180.0 / (std::numbers::pi * 1000.0);
  p.sp.roll_rate = Mm16(rollrate, "rollrate") * 1000.0 * mrad2deg;
  p.sp.pitch_rate = Mm16(pitchrate, "pitchrate") * 1000.0 * mrad2deg;
  p.sp.yaw_rate = Mm16(yawrate, "yawrate") * 1000.0 * mrad2deg;
  // the quaternion mode as its yaw (controller_pid.c quat2rpy)
  const std::array<double, 4> q =
      DecompressQuaternion(CompressQuaternion(orientation));
  p.sp.yaw = Mode::kAbs;
  p.sp.yaw_deg = std::atan2(2.0 * (q[3] * q[2] + q[0] * q[1]),
                            1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2])) *
                 180.0 / std::numbers::pi;
  link_->Send(p);
}

void Commander::send_position_setpoint(double x, double y, double z,
                                       double yaw) {
  Packet p;  // TYPE_POSITION, positionDecoder
  p.sp.x = p.sp.y = p.sp.z = Mode::kAbs;
  p.sp.position = {F(x), F(y), F(z)};
  p.sp.yaw = Mode::kAbs;
  p.sp.yaw_deg = F(yaw);
  link_->Send(p);
}

void HighLevelCommander::set_group_mask(int group_mask) {
  link_->Send(Move(Packet::Kind::kGroupMask, group_mask));
}

void HighLevelCommander::takeoff(double absolute_height_m, double duration_s,
                                 int group_mask, std::optional<double> yaw) {
  Packet p = Move(Packet::Kind::kTakeoff, group_mask);  // COMMAND_TAKEOFF_2
  p.a[2] = F(absolute_height_m);
  p.a[3] = F(yaw.value_or(0.0));
  p.use_current_yaw = !yaw.has_value();
  p.duration = F(duration_s);
  link_->Send(p);
}

void HighLevelCommander::land(double absolute_height_m, double duration_s,
                              int group_mask, std::optional<double> yaw) {
  Packet p = Move(Packet::Kind::kLand, group_mask);  // COMMAND_LAND_2
  p.a[2] = F(absolute_height_m);
  p.a[3] = F(yaw.value_or(0.0));
  p.use_current_yaw = !yaw.has_value();
  p.duration = F(duration_s);
  link_->Send(p);
}

void HighLevelCommander::stop(int group_mask) {
  link_->Send(Move(Packet::Kind::kHlStop, group_mask));
}

void HighLevelCommander::go_to(double x, double y, double z, double yaw,
                               double duration_s, bool relative, bool linear,
                               int group_mask) {
  Packet p = Move(Packet::Kind::kGoTo, group_mask);  // COMMAND_GO_TO_2
  p.a[0] = F(x);
  p.a[1] = F(y);
  p.a[2] = F(z);
  p.a[3] = F(yaw);
  p.duration = F(duration_s);
  p.relative = relative;
  p.linear = linear;
  link_->Send(p);
}

void HighLevelCommander::start_trajectory(int trajectory_id, double time_scale,
                                          bool relative_position,
                                          bool relative_yaw, bool reversed,
                                          int group_mask) {
  if (reversed)
    throw std::invalid_argument(
        "start_trajectory: reversed trajectories are not modelled");
  if (trajectory_id < 0 || trajectory_id > 255)
    throw std::invalid_argument("trajectory_id must be 0..255");
  Packet p = Move(Packet::Kind::kStartTrajectory, group_mask);
  p.traj_id = trajectory_id;  // COMMAND_START_TRAJECTORY_2
  p.time_scale = F(time_scale);
  p.relative = relative_position;
  p.relative_yaw = relative_yaw;
  link_->Send(p);
}

void HighLevelCommander::define_trajectory(int trajectory_id, int offset,
                                           int n_pieces, int type) {
  if (type != TRAJECTORY_TYPE_POLY4D)
    throw std::invalid_argument(
        "define_trajectory: compressed trajectories are not modelled");
  if (trajectory_id < 0 || trajectory_id > 255 || offset < 0 || n_pieces < 0 ||
      n_pieces > 255)
    throw std::invalid_argument(
        "define_trajectory: id and n_pieces 0..255, offset >= 0");
  Packet p;
  p.kind = Packet::Kind::kDefineTrajectory;
  p.traj_id = trajectory_id;
  p.traj_offset = offset;
  p.traj_pieces = n_pieces;
  link_->Send(p);
}

bool TrajectoryMemory::write_data_sync(int start_addr) {
  std::vector<float> words;
  for (const Poly4D& piece : trajectory) {
    for (const Poly4D::Poly* poly : {&piece.x, &piece.y, &piece.z, &piece.yaw})
      for (double v : poly->values) words.push_back(static_cast<float>(v));
    words.push_back(static_cast<float>(piece.duration));
  }
  return link_->firmware_commander().WriteTrajectoryMemory(start_addr, words);
}

Crazyflie::Crazyflie(cf::Commander& link)
    : commander(link), high_level_commander(link), trajectory_memory(link) {
  link.UseFirmwareCommander();
}

std::uint32_t CompressQuaternion(const std::array<double, 4>& quat) {
  const double n = std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] +
                             quat[2] * quat[2] + quat[3] * quat[3]);
  if (!(n > 0.0) || !std::isfinite(n))
    throw std::invalid_argument("orientation quaternion must be non-zero");
  double q[4];
  for (int i = 0; i < 4; ++i) q[i] = quat[i] / n;
  int largest = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(q[i]) > std::abs(q[largest])) largest = i;
  const bool negate = q[largest] < 0;
  std::uint32_t comp = largest;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    const std::uint32_t negbit = (q[i] < 0) != negate ? 1u : 0u;
    // |q| / M_SQRT1_2 in 9 bits, rounded
    const auto mag = static_cast<std::uint32_t>(
        511.0 * (std::abs(q[i]) * std::numbers::sqrt2) + 0.5);
    comp = (comp << 10) | (negbit << 9) | mag;
  }
  return comp;
}

std::array<double, 4> DecompressQuaternion(std::uint32_t comp) {
  constexpr std::uint32_t kMask = (1u << 9) - 1;
  const int largest = static_cast<int>(comp >> 30);
  std::array<float, 4> q{};
  float sum = 0.0f;
  for (int i = 3; i >= 0; --i) {
    if (i == largest) continue;
    const std::uint32_t mag = comp & kMask;
    const std::uint32_t negbit = (comp >> 9) & 1u;
    comp >>= 10;
    q[i] = static_cast<float>(std::numbers::sqrt2 / 2.0) *
           static_cast<float>(mag) / static_cast<float>(kMask);
    if (negbit) q[i] = -q[i];
    sum += q[i] * q[i];
  }
  q[largest] = std::sqrt(1.0f - sum);
  return {q[0], q[1], q[2], q[3]};
}

}  // namespace pg::cf::cflib
