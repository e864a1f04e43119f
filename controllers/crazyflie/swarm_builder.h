// One way to build a Crazyflie scene: a SwarmSpec (the drones' initial poses
// and colours, the plant kind, each drone's firmware and flight controller,
// radio, positioning, aerodynamic switches, extra bodies) builds the MJCF
// model, the Simulation, the plant's motor bank and IMU (plant_io.h), one
// firmware per drone and the aerodynamic models. The drone count N is
// derived once, from the spec's drones, and every part is sized from it.
//
// Plants (same dynamics to rounding, tests/crazyflie/lean_plant_test.cc):
//   kFull: filter actuators cf<i>_m1..m4, accelerometer sensors, broadphase
//   kLean: cf::Rotors (force model and plant state) for the actuators,
//          cf::Accelerometers for the sensors, explicit contact pairs; 2.5x
//          (1 drone) to 4.7x (64 drones) cheaper steps (docs/PERFORMANCE.md)
// Visual geoms (SwarmConfig::visuals) only matter for rendering.
//
// Engines (SwarmSpec::engine):
//   kSingle:      one MuJoCo world, one mjData stepped on one core (the
//                 reference)
//   kPartitioned: the lean plant split over several worlds stepped in
//                 parallel, downwash and contacts across them as in one
//                 world (partitioned_swarm.h; docs/PERFORMANCE.md)
#ifndef CONTROLLERS_CRAZYFLIE_SWARM_BUILDER_H_
#define CONTROLLERS_CRAZYFLIE_SWARM_BUILDER_H_

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/partitioned_swarm.h"
#include "controllers/crazyflie/plant_io.h"
#include "src/sim/simulation.h"

namespace pg::cf {

enum class PlantKind { kFull, kLean };
enum class SwarmEngine { kSingle, kPartitioned };

// Aerodynamic models (aero.h), attached in this order after the rotors:
// AeroSwitches (param_blocks.h, the aero.* block) says which.

struct SwarmSpec {
  // the model: drones (poses, yaw, LED colours; if empty, `n` on a line),
  // mass, physics step, integrator, motor lag, floor, visual geoms, extra
  // bodies and cameras. The plant switches (rotor_actuators,
  // accelerometers, explicit_contacts) are set from `plant`.
  SwarmConfig model;
  PlantKind plant = PlantKind::kLean;
  // one firmware per drone from this template (its drone index and the
  // random streams "positioning/<i>", "radio/<i>" of `seed` are set per
  // drone, motors and imu from the plant); false: none (open-loop tests)
  bool with_firmware = true;
  FirmwareConfig firmware;
  std::uint64_t seed = 1;
  // false: every firmware keeps the template's positioning and radio seeds
  // (a one-drone experiment that draws them itself)
  bool stream_seeds = true;
  AeroSwitches aero;
  // kPartitioned needs the lean plant and Euler or implicit
  SwarmEngine engine = SwarmEngine::kSingle;
  PartitionSettings partitioning;  // of kPartitioned
  SimulationOptions options;
  std::string name = "crazyflie_swarm";  // for error messages
};

// Sets the lean switches on `sc`; `visuals` keeps the render-only geoms.
void MakeLean(SwarmConfig& sc, bool visuals);

// The common scene: firmware drones at `drones` (poses, colours) on the
// lean plant, each `mass_kg`, stepped at `timestep_s` (also the firmware's
// period, which it must divide into the 1 ms tick); `visuals` keeps the
// render-only geoms. Positioning, radio, aero and seed keep their defaults.
SwarmSpec LeanFirmwareSwarm(const std::string& name,
                            std::vector<DroneSpec> drones, double mass_kg,
                            double timestep_s, bool visuals);

// LED colour i of n around a colour wheel (RGBA, 0..1), so that drones can
// be told apart in a video.
std::array<double, 4> WheelColour(int i, int n);

class Swarm {
 public:
  // Builds everything but does not start: controllers added to sim() before
  // Start() run before the firmware (a host script commanding it).
  explicit Swarm(const SwarmSpec& spec);
  Swarm(const Swarm&) = delete;
  Swarm& operator=(const Swarm&) = delete;

  // Adds the firmware (after the controllers already added) and starts the
  // simulation (binds everything; throws pg::Error naming what is missing).
  void Start();
  // `c` runs after the firmware (e.g. a motor driver reading its PWM);
  // before Start().
  void AddAfterFirmware(std::shared_ptr<Controller> c);

  int n() const { return n_; }
  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  const mjModel* model() const { return sim_->model(); }
  // firmware of drone i (empty without firmware)
  CrazyflieFirmware& firmware(int i) { return *firmware_[i]; }
  const CrazyflieFirmware& firmware(int i) const { return *firmware_[i]; }
  std::vector<CrazyflieFirmware*> firmwares() const;
  MotorBank& motors() { return *motors_; }
  const Imu& imu() const { return *imu_; }

  // true state of drone i: body origin [m, world], its velocity [m/s,
  // world], roll and pitch [deg] (QuatToEulerDeg)
  std::array<double, 3> Position(int i) const;
  std::array<double, 3> Velocity(int i) const;
  std::array<double, 2> RollPitch(int i) const;
  // drone-drone contacts in the current step
  int DroneContacts() const;
  // the partitioned engine (null with kSingle)
  const PartitionedEngine* engine() const { return engine_.get(); }

 private:
  void AttachPlant(const SwarmSpec& spec);
  void AttachAero(const AeroSwitches& aero);
  void BuildPartitioned(const SwarmSpec& spec, SwarmConfig sc);
  void MakeFirmware(const SwarmSpec& spec);

  int n_;
  PlantKind plant_;
  std::unique_ptr<Simulation> sim_;
  std::shared_ptr<MotorBank> motors_;
  std::shared_ptr<Imu> imu_;
  std::vector<std::shared_ptr<CrazyflieFirmware>> firmware_;
  std::vector<std::shared_ptr<Controller>> after_firmware_;
  std::shared_ptr<PartitionedEngine> engine_;
  std::vector<int> qpos_, qvel_;
  bool started_ = false;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_SWARM_BUILDER_H_
