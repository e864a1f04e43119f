// pg::Controller adapter that runs the Crazyflie firmware model for one
// drone of a model written by CrazyflieMjcf(): reads its IMU sensors and a
// modelled positioning system, runs commander, estimator and PID cascade at
// the firmware rates, and writes motor thrust [N] to its four actuators
// through the PWM-to-thrust map.
#ifndef CONTROLLERS_CRAZYFLIE_FIRMWARE_H_
#define CONTROLLERS_CRAZYFLIE_FIRMWARE_H_

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include "controllers/crazyflie/accelerometers.h"
#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/commander.h"
#include "controllers/crazyflie/estimator.h"
#include "controllers/crazyflie/mixer.h"
#include "controllers/crazyflie/rotors.h"
#include "src/sim/controller.h"

namespace pg::cf {

struct FirmwareConfig {
  int drone = 0;  // index i of the drone "cf<i>"
  // Compute() period [s]; set it to the physics step. The physics step must
  // divide it and it must divide the 1 ms firmware tick (checked at Bind).
  double period_s = 0.001;
  CascadeGains gains = DefaultGains();
  PositioningConfig positioning;
  RadioConfig radio;
  WatchdogConfig watchdog;
  double idle_pwm = 0.0;  // firmware idleThrust
  // null: motor thrust goes to the actuators cf<i>_m1..m4; otherwise to this
  // rotor model (a model written with rotor_actuators = false)
  std::shared_ptr<Rotors> rotors;
  // null: the IMU's specific force is the sensor cf<i>_acc; otherwise this
  // (a model written with accelerometers = false)
  std::shared_ptr<const Accelerometers> accelerometers;
};

class CrazyflieFirmware : public Controller {
 public:
  explicit CrazyflieFirmware(const FirmwareConfig& cfg = {});

  std::string name() const override;
  double period() const override { return cfg_.period_s; }
  // Finds cf<i>_m1..m4 (unless rotors), cf<i>_gyro/_acc (unless
  // accelerometers)/_quat/_pos and cf<i>_root; throws
  // pg::Error naming what is missing or a step that does not divide.
  void Bind(const mjModel* m) override;
  // Clears the cascade, radio and estimator; the estimate starts at the
  // drone's true position and velocity in d.
  void Reset(const mjModel* m, const mjData* d) override;
  void Compute(const mjModel* m, mjData* d) override;

  // host-side commands for this drone
  Commander& commander() { return commander_; }
  const Commander& commander() const { return commander_; }
  const State& estimate() const { return state_; }
  const Setpoint& setpoint() const { return setpoint_; }
  const Control& control() const { return control_; }
  const std::array<double, 4>& motor_pwm() const { return pwm_; }
  const PidCascade& cascade() const { return cascade_; }
  long ticks() const { return ticks_; }

 private:
  void Tick(const mjModel* m, mjData* d);

  FirmwareConfig cfg_;
  PidCascade cascade_;
  Commander commander_;
  PositioningSystem positioning_;
  PositionEstimator estimator_;
  bool bound_ = false, initialised_ = false;
  int calls_per_tick_ = 1;
  long calls_ = 0, ticks_ = 0;
  std::array<int, 4> act_{};
  int gyro_adr_ = 0, acc_adr_ = 0, quat_adr_ = 0, pos_adr_ = 0;
  int qpos_adr_ = 0, qvel_adr_ = 0;
  State state_;
  Setpoint setpoint_;
  Control control_;
  std::array<double, 4> pwm_{};
};

// Roll, pitch, yaw [deg] (Z-Y-X Euler, right-handed) of a unit quaternion
// (w, x, y, z).
std::array<double, 3> QuatToEulerDeg(const double q[4]);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_FIRMWARE_H_
