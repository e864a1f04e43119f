// Host-to-drone commands with the names of Bitcraze's cflib Commander and
// HighLevelCommander (the host API). Each call queues a packet on the
// drone's radio link (radio_link.h); the firmware's commander
// (onboard_commander.h: watchdog, priorities, high-level planner) turns
// what arrives into the set-point. This class holds the three and joins
// them once per firmware tick (Update).
//
// Units as in cflib: metres, degrees, degrees per second, thrust in PWM
// counts (0..65535). Attitude signs are the firmware's internal ones: roll
// positive = right side down, pitch positive = nose up (legacy sign), yaw and
// yaw rate positive = counter-clockwise seen from above. cflib's own signs,
// packets and the firmware's set-point priorities: cflib.h, which switches
// this commander to the firmware's (UseFirmwareCommander).
#ifndef CONTROLLERS_CRAZYFLIE_COMMANDER_H_
#define CONTROLLERS_CRAZYFLIE_COMMANDER_H_

#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/firmware_commander.h"
#include "controllers/crazyflie/onboard_commander.h"
#include "controllers/crazyflie/radio_link.h"

namespace pg::cf {

class Commander {
 public:
  explicit Commander(const RadioConfig& radio = {},
                     const WatchdogConfig& wd = {})
      : link_(radio), onboard_(wd), exact_(wd) {}

  // From now on the drone runs the firmware's commander
  // (firmware_commander.h: priorities, high-level commander at 100 Hz,
  // watchdog, thrust lock) and the host sends like cflib: every packet
  // once, in order, one per radio slot, none resent. Before Start().
  void UseFirmwareCommander();
  bool uses_firmware_commander() const { return use_exact_; }
  // queues one packet as it is (cflib.h encodes them)
  void Send(const Packet& p) { link_.Queue(p); }
  const FirmwareCommander& firmware_commander() const { return exact_; }
  FirmwareCommander& firmware_commander() { return exact_; }

  // low-level set-points (cflib Commander)
  void send_position_setpoint(double x, double y, double z, double yaw_deg);
  void send_velocity_world_setpoint(double vx, double vy, double vz,
                                    double yawrate_dps);
  void send_setpoint(double roll_deg, double pitch_deg, double yawrate_dps,
                     double thrust_pwm);
  void send_zdistance_setpoint(double roll_deg, double pitch_deg,
                               double yawrate_dps, double z);
  void send_stop_setpoint();
  // cflib send_full_state_setpoint(pos, vel, acc, orientation, rates): x,
  // y, z absolute at `pos` [m] with `vel` [m/s] and the acceleration `acc`
  // [m/s^2, world] that the acceleration controllers (ndi_controller.h)
  // track; the orientation as its yaw [deg] (roll and pitch of cflib's
  // quaternion, and the body rates, are not read by any entry here)
  void send_full_state_setpoint(const std::array<double, 3>& pos,
                                const std::array<double, 3>& vel,
                                const std::array<double, 3>& acc,
                                double yaw_deg);
  // the host stops sending (models a lost link or a crashed script)
  void stop_streaming() { link_.StopStreaming(); }

  // high-level commander (onboard planner; cflib HighLevelCommander)
  void takeoff(double height, double duration_s);
  void land(double height, double duration_s);
  void go_to(double x, double y, double z, double yaw_deg, double duration_s,
             bool relative = false);
  void stop();

  // Firmware side, once per 1 kHz tick at time t [s]: sends due packets,
  // delivers arrived ones, applies the watchdog and returns the set-point
  // for the controller. `st` is the estimate (start of planned moves).
  Setpoint Update(double t, const State& st);

  void Reset();

  // statistics (for tests and logs)
  long sent() const { return link_.sent(); }
  long lost() const { return link_.lost(); }
  long delivered() const { return link_.delivered(); }
  double last_receive_time() const { return onboard_.last_receive_time(); }
  bool high_level_active() const { return onboard_.high_level_active(); }

 private:
  void Move(Packet::Kind kind, double x, double y, double z, double yaw,
            double duration, bool relative = false);

  RadioLink link_;
  OnboardCommander onboard_;
  FirmwareCommander exact_;
  bool use_exact_ = false;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_COMMANDER_H_
