// The firmware's default PID cascade (controller_pid.c with
// position_controller_pid.c and attitude_pid_controller.c, crazyflie-firmware
// snapshot 2026-08 as summarised in the project's reference notes; gains from
// seed 000 and platform_defaults_cf2.h). Pure C++, independent of MuJoCo.
//
// Units and frames follow the firmware: positions [m] and velocities [m/s]
// in the world frame (x, y horizontal, z up); attitude in degrees with the
// firmware's *legacy* pitch sign (positive pitch = nose up, i.e. minus the
// right-handed rotation about body y); body rates in deg/s; thrust and
// controller outputs in PWM counts.
#ifndef CONTROLLERS_CRAZYFLIE_CASCADE_H_
#define CONTROLLERS_CRAZYFLIE_CASCADE_H_

#include <array>

#include "controllers/crazyflie/mixer.h"
#include "controllers/crazyflie/pid.h"

namespace pg::cf {

// firmware stab_mode_t
enum class Mode { kDisable, kAbs, kVelocity };

// firmware setpoint_t (the fields the PID controller reads)
struct Setpoint {
  Mode x = Mode::kDisable, y = Mode::kDisable, z = Mode::kDisable;
  Mode roll = Mode::kDisable, pitch = Mode::kDisable, yaw = Mode::kDisable;
  std::array<double, 3> position{};  // [m] world
  std::array<double, 3> velocity{};  // [m/s] world (body if velocity_body)
  bool velocity_body = false;
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;     // attitude [deg]
  double roll_rate = 0, pitch_rate = 0, yaw_rate = 0;  // [deg/s]
  double thrust = 0;  // [PWM] used when z is kDisable
};

// estimated state (firmware state_t)
struct State {
  std::array<double, 3> position{};                 // [m] world
  std::array<double, 3> velocity{};                 // [m/s] world
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;  // legacy pitch sign
};

struct CascadeGains {
  // rate loop (deg/s -> PWM), 500 Hz
  PidGains roll_rate{250.0, 500.0, 2.5, 33.3};
  PidGains pitch_rate{250.0, 500.0, 2.5, 33.3};
  PidGains yaw_rate{120.0, 16.7, 0.0, 166.7};
  // attitude loop (deg -> deg/s), 500 Hz
  PidGains roll{6.0, 3.0, 0.0, 20.0};
  PidGains pitch{6.0, 3.0, 0.0, 20.0};
  PidGains yaw{6.0, 1.0, 0.35, 360.0};
  // velocity loop (m/s -> deg, m/s -> thrust/scale), 100 Hz
  PidGains vx{25.0, 1.0, 0.0, 5000.0, 0.0, true, 20.0};
  PidGains vy{25.0, 1.0, 0.0, 5000.0, 0.0, true, 20.0};
  PidGains vz{25.0, 15.0, 0.0, 5000.0, 0.0, true, 20.0};
  // position loop (m -> m/s), 100 Hz
  PidGains x{2.0, 0.0, 0.0, 5000.0, 0.0, true, 20.0};
  PidGains y{2.0, 0.0, 0.0, 5000.0, 0.0, true, 20.0};
  PidGains z{2.0, 0.5, 0.0, 5000.0, 0.0, true, 20.0};

  double thrust_base = 36000.0;  // [PWM] hover guess of the firmware
  double thrust_scale = 1000.0;  // [PWM per vz-PID unit]
  double thrust_min = 20000.0;   // [PWM] floor while flying
  double rp_limit_deg = 20.0;    // roll/pitch command limit
  double rp_limit_overhead = 1.10;
  double xy_vel_max = 1.0;  // [m/s] position-loop output limit ...
  double z_vel_max = 1.0;
  double vel_max_overhead = 1.10;  // ... times this
};

// Default gains with every derivative filter and derivative mode set.
CascadeGains DefaultGains();

// Wraps an angle to (-180, 180] degrees (firmware capAngle).
double WrapDeg(double a);

// Attitude (outer) and rate (inner) loops, both run at `rate_hz`.
class AttitudeController {
 public:
  AttitudeController(const CascadeGains& g, double rate_hz);
  // Attitude PIDs: desired and actual attitude [deg] -> desired rates [deg/s].
  std::array<double, 3> CorrectAttitude(const std::array<double, 3>& actual,
                                        const std::array<double, 3>& desired);
  // Rate PIDs: actual and desired rates [deg/s] -> roll, pitch, yaw outputs
  // [PWM], each saturated to the int16 range as in the firmware.
  std::array<double, 3> CorrectRate(const std::array<double, 3>& actual,
                                    const std::array<double, 3>& desired);
  void ResetRollAttitude() { roll_.Reset(); }
  void ResetPitchAttitude() { pitch_.Reset(); }
  void Reset();
  const Pid& roll_rate_pid() const { return roll_rate_; }
  const Pid& roll_pid() const { return roll_; }

 private:
  Pid roll_, pitch_, yaw_, roll_rate_, pitch_rate_, yaw_rate_;
};

// Position (outer) and velocity (inner) loops, run at `rate_hz`.
class PositionController {
 public:
  PositionController(const CascadeGains& g, double rate_hz);
  // Updates `sp` velocity from the position loop (axes in kAbs), then runs
  // the velocity loop; returns {roll_deg, pitch_deg, thrust_pwm}.
  std::array<double, 3> Update(Setpoint sp, const State& st);
  void Reset();
  const Pid& vz_pid() const { return vz_; }

 private:
  CascadeGains g_;
  Pid x_, y_, z_, vx_, vy_, vz_;
};

// The whole controller_pid: call Tick() at the 1 kHz main rate; the attitude
// and rate loops run every 2nd tick, position and velocity every 10th
// (first call runs all). Returns the controller output of this tick (held
// between loop updates, as in the firmware).
class PidCascade {
 public:
  explicit PidCascade(const CascadeGains& g = DefaultGains());
  // gyro_dps: body rates [deg/s] right-handed (x forward, y left, z up); the
  // cascade feeds -gyro.y to the pitch rate loop as the firmware does.
  Control Tick(const Setpoint& sp, const State& st,
               const std::array<double, 3>& gyro_dps);
  void Reset();

  const std::array<double, 3>& attitude_desired() const { return att_des_; }
  const std::array<double, 3>& rate_desired() const { return rate_des_; }
  double thrust() const { return thrust_; }
  long tick() const { return tick_; }

 private:
  CascadeGains g_;
  AttitudeController att_;
  PositionController pos_;
  long tick_ = 0;
  std::array<double, 3> att_des_{};
  std::array<double, 3> rate_des_{};
  double thrust_ = 0;
  Control control_;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_CASCADE_H_
