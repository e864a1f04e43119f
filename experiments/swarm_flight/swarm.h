// A Crazyflie swarm flight: the swarm (controllers/crazyflie/swarm_builder.h)
// and the host script (controllers/crazyflie/formation_script.h) that
// commands take-off, the formation and landing through each drone's
// commander at the radio rate.
#ifndef PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_
#define PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_

#include <memory>
#include <vector>

#include "controllers/crazyflie/engine_params.h"
#include "controllers/crazyflie/formation.h"
#include "controllers/crazyflie/formation_script.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/io/shared_params.h"

namespace pg {

using cf::Formation;
using cf::FormationSpec;
using cf::Vec3;

struct SwarmSetup {
  FormationSpec formation;  // its n is the drone count
  cf::FormationSchedule schedule;
  cf::PlantParams plant;  // only the mass is offered
  SimParams sim;          // only the step: the firmware's 1 kHz tick
  cf::PositioningConfig positioning;
  cf::RadioConfig radio;
  cf::AeroSwitches aero;
  cf::EngineParams engine;  // swarm.engine, swarm.partitions, swarm.threads
  // render-only geoms in the model (the video); the dynamics are the same
  // bit for bit without them
  bool visuals = true;
  std::uint64_t seed = 1;
};

// swarm.*, formation.*, schedule.*, radio.* and the shared blocks the
// flight uses (crazyflie.mass_kg, sim.timestep_s, positioning.*, aero.*)
ParamBinding<SwarmSetup> SwarmParams();
// sim.timestep_s must divide the firmware's 1 ms tick (throws pg::Error
// naming the key; RunExperiment calls it before the run folder exists)
void ValidateSwarmParams(const ParamSet& p);

// The swarm on the lean plant, drones on the floor grid in a colour wheel,
// and the formation script (the transfer time resolved) ahead of the
// firmware.
class SwarmFlight {
 public:
  explicit SwarmFlight(const SwarmSetup& setup);
  cf::Swarm& swarm() { return *swarm_; }
  const cf::Swarm& swarm() const { return *swarm_; }
  Simulation& sim() { return swarm_->sim(); }
  int n() const { return swarm_->n(); }
  const SwarmSetup& setup() const { return setup_; }
  const Formation& formation() const { return formation_; }
  const cf::FormationScript& script() const { return *script_; }

 private:
  SwarmSetup setup_;
  Formation formation_;
  std::unique_ptr<cf::Swarm> swarm_;
  std::shared_ptr<cf::FormationScript> script_;
};

}  // namespace pg

#endif  // PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_
