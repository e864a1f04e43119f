// Bitcraze's cflib host API, exactly: the method names, argument order,
// defaults, units and signs of crazyflie-lib-python 0.1.32
// (cflib/crazyflie/commander.py and high_level_commander.py, firmware
// protocol version > 8), and what the firmware (commit 2a18fc29,
// crtp_commander_rpyt.c, crtp_commander_generic.c) decodes from each
// packet. A cflib script ported call for call flies the same way here.
//
//   cf::Commander& link = swarm.firmware(0).commander();
//   cflib::Crazyflie cf(link);          // switches the drone's commander
//   cf.high_level_commander.takeoff(1.0, 2.0);     // then step 3 s ...
//   cf.commander.send_position_setpoint(0.5, 0.0, 1.0, 0.0);
//
// Signs and units (world frame x, y horizontal, z up; body x forward):
//  - send_setpoint(roll, pitch, yawrate, thrust): degrees, deg/s, thrust
//    0..65535 (60000 at most arrives, under 1000 is 0). Positive pitch
//    tilts the nose down and accelerates +x; cflib negates pitch on the
//    wire and the firmware negates the legacy yaw rate, so positive yawrate
//    turns clockwise seen from above. The first call must have thrust 0
//    (the firmware's thrust lock).
//  - send_zdistance_setpoint(roll, pitch, yawrate, zdistance): no
//    negation: positive pitch is the firmware's (nose up, -x); yawrate
//    positive counter-clockwise.
//  - send_velocity_world_setpoint, send_hover_setpoint (vx, vy in the body
//    frame), send_position_setpoint (yaw in degrees): yaw and yaw rate
//    positive counter-clockwise.
//  - send_full_state_setpoint: positions, velocities, accelerations packed
//    as int16 millimetres (cflib truncates towards zero; out of range
//    throws like Python's struct), the orientation quaternion [qx, qy, qz,
//    qw] compressed to 32 bits (smallest three, 9 bits each) and flown as
//    its yaw; the rates are packed as deg/s x 1000 and read by the firmware
//    as milliradians/s (so they arrive x 180/pi; no controller here reads
//    them).
//  - HighLevelCommander: yaw in radians; takeoff and land default to yaw
//    0.0 (None = keep the current yaw: std::nullopt); group mask 0 = all.
//    Trajectories as cflib's autonomous_sequence_high_level.py uploads
//    them: Poly4D pieces into cf.trajectory_memory (cflib's
//    cf.mem.get_mems(MemoryElement.TYPE_TRAJ)[0]), write_data_sync(),
//    define_trajectory(id, offset, n_pieces), start_trajectory(id, ...).
//    The upload is instant here (the memory protocol is not modelled);
//    reversed and compressed trajectories throw std::invalid_argument.
// Errors as cflib's: send_setpoint with thrust outside 0..0xFFFF throws
// std::invalid_argument.
#ifndef CONTROLLERS_CRAZYFLIE_CFLIB_H_
#define CONTROLLERS_CRAZYFLIE_CFLIB_H_

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "controllers/crazyflie/commander.h"

namespace pg::cf::cflib {

// cflib.crazyflie.commander.Commander
class Commander {
 public:
  explicit Commander(cf::Commander& link) : link_(&link) {}

  void set_client_xmode(bool enabled) { x_mode_ = enabled; }
  void send_setpoint(double roll, double pitch, double yawrate, int thrust);
  // the firmware ignores the argument (an artefact of the old commander)
  void send_notify_setpoint_stop(std::int64_t remain_valid_milliseconds = 0);
  void send_stop_setpoint();
  void send_velocity_world_setpoint(double vx, double vy, double vz,
                                    double yawrate);
  void send_zdistance_setpoint(double roll, double pitch, double yawrate,
                               double zdistance);
  void send_hover_setpoint(double vx, double vy, double yawrate,
                           double zdistance);
  void send_full_state_setpoint(const std::array<double, 3>& pos,
                                const std::array<double, 3>& vel,
                                const std::array<double, 3>& acc,
                                const std::array<double, 4>& orientation,
                                double rollrate, double pitchrate,
                                double yawrate);
  void send_position_setpoint(double x, double y, double z, double yaw);

 private:
  cf::Commander* link_;
  bool x_mode_ = false;
};

// cflib.crazyflie.high_level_commander.HighLevelCommander
class HighLevelCommander {
 public:
  static constexpr int ALL_GROUPS = 0;
  static constexpr int TRAJECTORY_TYPE_POLY4D = 0;
  static constexpr int TRAJECTORY_TYPE_POLY4D_COMPRESSED = 1;
  explicit HighLevelCommander(cf::Commander& link) : link_(&link) {}

  void set_group_mask(int group_mask = ALL_GROUPS);
  void takeoff(double absolute_height_m, double duration_s,
               int group_mask = ALL_GROUPS, std::optional<double> yaw = 0.0);
  void land(double absolute_height_m, double duration_s,
            int group_mask = ALL_GROUPS, std::optional<double> yaw = 0.0);
  void stop(int group_mask = ALL_GROUPS);
  void go_to(double x, double y, double z, double yaw, double duration_s,
             bool relative = false, bool linear = false,
             int group_mask = ALL_GROUPS);
  void start_trajectory(int trajectory_id, double time_scale = 1.0,
                        bool relative_position = false,
                        bool relative_yaw = false, bool reversed = false,
                        int group_mask = ALL_GROUPS);
  // offset in bytes of the trajectory memory (132 bytes a piece)
  void define_trajectory(int trajectory_id, int offset, int n_pieces,
                         int type = TRAJECTORY_TYPE_POLY4D);

 private:
  cf::Commander* link_;
};

// cflib.crazyflie.mem.Poly4D: per axis (x, y, z [m], yaw [rad]) eight
// coefficients of t^0..t^7, t in seconds from the piece's start.
struct Poly4D {
  struct Poly {
    std::array<double, 8> values{};
  };
  double duration = 0;  // [s]
  Poly x, y, z, yaw;
};

// cflib.crazyflie.mem.TrajectoryMemory
class TrajectoryMemory {
 public:
  explicit TrajectoryMemory(cf::Commander& link) : link_(&link) {}
  std::vector<Poly4D> trajectory;
  // Poly4D.pack (float32: x, y, z, yaw coefficients, then the duration)
  // into the drone's 4096-byte memory from byte start_addr; false if it
  // does not fit.
  bool write_data_sync(int start_addr = 0);

 private:
  cf::Commander* link_;
};

// The flying parts of cflib's Crazyflie object (cf.commander,
// cf.high_level_commander) on one simulated drone's commander link; the
// constructor switches that drone to the firmware's commander
// (cf::Commander::UseFirmwareCommander).
struct Crazyflie {
  explicit Crazyflie(cf::Commander& link);
  Commander commander;
  HighLevelCommander high_level_commander;
  TrajectoryMemory trajectory_memory;
};

// cflib.utils.encoding.compress_quaternion of [qx, qy, qz, qw], and the
// firmware's quatdecompress (quatcompress.h) back to [qx, qy, qz, qw].
std::uint32_t CompressQuaternion(const std::array<double, 4>& q);
std::array<double, 4> DecompressQuaternion(std::uint32_t comp);

}  // namespace pg::cf::cflib

#endif  // CONTROLLERS_CRAZYFLIE_CFLIB_H_
