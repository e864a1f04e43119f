// MJCF generator for one or many Crazyflie 2.1 drones (MuJoCo 2.2.2 has no
// <replicate>, so swarms are written out programmatically).
//
// Each drone i is a body "cf<i>" with a free joint "cf<i>_root", the
// identified full inertia tensor, visual geoms that do not collide, one
// collision box, an IMU site "cf<i>_imu" at the centre of mass and rotor
// sites "cf<i>_m1".."cf<i>_m4". Actuators "cf<i>_m1".."m4" take the motor
// thrust in newtons (ctrl) through a first-order lag (dyntype filter) and
// produce the yaw reaction torque through the gear's 6th entry. Sensors per
// drone: "cf<i>_gyro" [rad/s, body], "cf<i>_acc" [m/s^2 specific force,
// body], "cf<i>_quat" (world attitude, w x y z), "cf<i>_pos" [m, world]:
// what the firmware reads (true velocities are in qvel).
#ifndef CONTROLLERS_CRAZYFLIE_CRAZYFLIE_MJCF_H_
#define CONTROLLERS_CRAZYFLIE_CRAZYFLIE_MJCF_H_

#include <array>
#include <string>
#include <vector>

#include "controllers/crazyflie/params.h"

namespace pg::cf {

// height of the body origin above the floor when the drone rests on it [m]
inline constexpr double kRestHeight = 0.015;

struct DroneSpec {
  std::array<double, 3> pos{0.0, 0.0, kRestHeight};    // body origin [m, world]
  double yaw_deg = 0.0;                                // initial heading
  std::array<double, 4> led_rgba{0.1, 0.6, 1.0, 1.0};  // LED ring colour
};

struct SwarmConfig {
  // the drones; if empty, `n` drones are placed on the x axis `spacing` apart
  std::vector<DroneSpec> drones;
  int n = 1;
  double spacing = 0.5;     // [m]
  double mass = kMass;      // [kg] per drone (decks add mass; inertia is kept)
  double timestep = 0.001;  // physics step [s]
  std::string integrator = "Euler";  // "Euler", "RK4" or "implicit"
  double motor_tau = kMotorTau;      // [s]; 0 gives instantaneous thrust
  bool floor = true;
  // false leaves out the render-only geoms (board, arms, motors, rotor discs,
  // LEDs): massless and never in contact, so the dynamics are the same bit
  // for bit, and each step is about 40 % cheaper (runs without video)
  bool visuals = true;
  // false writes no motor actuators: the rotors are then a cf::Rotors force
  // model (same lag and forces, O(1) per drone instead of a site
  // transmission each; see rotors.h) and motor_tau is not used here
  bool rotor_actuators = true;
  // true: contacts only from an explicit <contact> list (each drone with the
  // floor and with every other drone, parameters as MuJoCo's mixing of the
  // geoms' would give) and no broadphase, which in 2.2.2 costs a 3x3
  // eigen-decomposition every step; extra_worldbody_xml objects then do not
  // collide
  bool explicit_contacts = false;
  // false writes no accelerometer sensors cf<i>_acc; a cf::Accelerometers
  // plant state gives the same readings from qacc (accelerometers.h)
  bool accelerometers = true;
  // raw XML injected into <worldbody> (objects, targets) and cameras
  std::string extra_worldbody_xml;
  std::vector<std::string> cameras;
  // raw stateless actuators (placed before the drones' filter actuators, as
  // MuJoCo 2.2.2 requires)
  std::string extra_actuator_xml;
  std::string model_name = "crazyflie_swarm";
  // contact and constraint capacity (<size nconmax njmax>); 0: sized from
  // the drone count
  int nconmax = 0;
  int njmax = 0;
  // the rest of the plant's physical parameters (defaults: params.h, which
  // give the model above byte for byte)
  // Ixx Iyy Izz Ixy Ixz Iyz about the centre of mass, body frame [kg m^2]
  std::array<double, 6> inertia{kIxx, kIyy, kIzz, kIxy, kIxz, kIyz};
  double thrust_to_torque = kThrustToTorque;  // yaw torque per newton [m]
  // true: the PWM-to-thrust map is in the model. Each motor k of drone i is
  // then two filter actuators on its site, "cf<i>_m<k>_pwm2" (ctrl PWM^2,
  // gain a) and "cf<i>_m<k>_pwm" (ctrl PWM, gain b, bias c), whose forces
  // add to a lag(PWM^2) + b lag(PWM) + c = lag(a PWM^2 + b PWM + c): the
  // thrust-command motors' dynamics with `thrust_map` inside (the filter is
  // linear). "cf<i>_m<k>" stay as stateless actuators of gain 0, so a
  // firmware bound to them runs; cf::PwmMotorDriver (pwm_motors.h) copies
  // its PWM to the model. Needs rotor_actuators.
  bool pwm_motors = false;
  std::array<double, 3> thrust_map{kThrustA, kThrustB, kThrustC};  // a, b, c
};

// The drones of `cfg` after applying the `n`/`spacing` default.
std::vector<DroneSpec> ResolveDrones(const SwarmConfig& cfg);

// The complete MJCF document.
std::string CrazyflieMjcf(const SwarmConfig& cfg);

// Element names of drone `i` (motor k in 1..4).
std::string DroneName(int i);
std::string MotorName(int i, int k);
std::string SensorName(int i, const std::string& what);  // e.g. "gyro"

// A distinct LED colour for drone i (golden-ratio hue walk).
std::array<double, 4> LedColour(int i);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_CRAZYFLIE_MJCF_H_
