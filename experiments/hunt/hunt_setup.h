// Configuration of the cooperative-hunting experiment (seed 000): N hunter
// Crazyflies encircle a target Crazyflie on the vertices of a platonic
// solid, every drone on the lean plant with its firmware.
#ifndef PG_EXPERIMENTS_HUNT_HUNT_SETUP_H_
#define PG_EXPERIMENTS_HUNT_HUNT_SETUP_H_

#include <cstdint>
#include <string>

#include "controllers/crazyflie/engine_params.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/hunting/hunt_planner.h"
#include "src/io/param_binding.h"

namespace pg::hunt_exp {

enum class TargetMotion { kStatic, kCircle, kLine };
enum class ControlPath { kLqr, kFirmware };

// The planner's configuration (controllers/hunting/hunt_planner.h) and the
// scene around it.
struct HuntSetup : hunt::HuntPlannerConfig {
  TargetMotion motion = TargetMotion::kStatic;
  ControlPath path = ControlPath::kLqr;
  double tolerance = 0.1;  // vertex tolerance of "encircled" [m]
  double hold_s = 2.0;     // ... held this long [s]
  // target: hover point and motion (after take-off)
  double target_x = 0.0, target_y = 0.0, target_z = 1.2;  // [m]
  double target_speed = 0.1;   // [m/s] along the circle/line
  double target_radius = 0.5;  // circle radius / line half length [m]
  // hunters start at staggered heights on a ring around the target, or
  // (cluster) on a 0.5 m grid on one side of it, so that paths cross
  bool cluster_start = false;
  double start_radius = 1.6;  // [m] ring radius / cluster distance
  double takeoff_s = 2.0;     // take-off duration [s]
  double hunt_start_s = 3.0;  // hunting starts [s]
  // plant (only the mass is offered), physics step [s], downwash
  cf::PlantParams plant;
  double timestep = 0.001;
  cf::AeroSwitches aero;
  cf::EngineParams engine;  // swarm.engine, swarm.partitions, swarm.threads
  cf::PositioningConfig positioning;
  // render-only geoms in the model (off for runs without video: same
  // dynamics bit for bit, cheaper steps)
  bool visuals = true;
  double duration = 25.0;
  std::uint64_t seed = 1;
};

// hunt.*, target.*, the planner's block (controllers/hunting/
// planner_params.h), aero.downwash, crazyflie.mass_kg and positioning.*
ParamBinding<HuntSetup> HuntParams();
// checks what bounds cannot (the arena's floor below its ceiling), naming
// the keys; RunExperiment calls it before the run folder exists
void ValidateHuntParams(const ParamSet& p);
const char* MotionName(TargetMotion m);
// short label of the configuration, e.g. "design 1, static target,
// avoidance on, downwash off"
std::string SetupLabel(const HuntSetup& s);

}  // namespace pg::hunt_exp

#endif  // PG_EXPERIMENTS_HUNT_HUNT_SETUP_H_
