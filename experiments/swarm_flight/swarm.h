// A Crazyflie swarm flight: the swarm (controllers/crazyflie/swarm_builder.h)
// and a host script (the cflib side) that commands take-off, the
// formation (controllers/crazyflie/formation.h) and landing through each
// drone's commander at the radio rate.
#ifndef PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_
#define PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_

#include <memory>
#include <vector>

#include "controllers/crazyflie/formation.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/io/shared_params.h"

namespace pg {

using cf::Formation;
using cf::FormationSpec;
using cf::Vec3;

struct SwarmSetup {
  FormationSpec formation;  // its n is the drone count
  cf::PlantParams plant;    // only the mass is offered
  SimParams sim;            // only the step: the firmware's 1 kHz tick
  double takeoff_s = 2.0;   // take-off duration
  double move_s = 0.0;      // floor-to-formation transfer (0: automatic)
  double land_s = 2.5;      // landing duration
  double duration = 14.0;   // whole run, s
  cf::PositioningConfig positioning;
  cf::RadioConfig radio;
  cf::AeroSwitches aero;
  // render-only geoms in the model (the video); the dynamics are the same
  // bit for bit without them
  bool visuals = true;
  std::uint64_t seed = 1;

  double formation_start() const { return takeoff_s + 0.5 + move_s; }
  double land_start() const { return duration - land_s - 0.5; }
};

// swarm.*, formation.*, schedule.*, radio.* and the shared blocks the
// flight uses (crazyflie.mass_kg, sim.timestep_s, positioning.*, aero.*)
ParamBinding<SwarmSetup> SwarmParams();
// sim.timestep_s must divide the firmware's 1 ms tick (throws pg::Error
// naming the key; RunExperiment calls it before the run folder exists)
void ValidateSwarmParams(const ParamSet& p);

// The cflib-side script as a controller at the radio period (10 ms): its
// state is the phase it has commanded; it writes no ctrl.
class SwarmScript : public Controller {
 public:
  SwarmScript(const SwarmSetup& setup, const Formation& formation,
              std::vector<cf::CrazyflieFirmware*> drones);
  std::string name() const override { return "swarm_script"; }
  double period() const override { return 0.01; }
  void Bind(const mjModel*) override {}
  void Reset(const mjModel*, const mjData*) override { phase_ = 0; }
  void Compute(const mjModel* m, mjData* d) override;
  // set-point of drone i at time t (NaN outside the formation phase)
  Vec3 Reference(int i, double t) const;

 private:
  SwarmSetup setup_;
  const Formation& formation_;
  std::vector<cf::CrazyflieFirmware*> drones_;
  int phase_ = 0;
};

class SwarmFlight {
 public:
  explicit SwarmFlight(const SwarmSetup& setup);
  cf::Swarm& swarm() { return *swarm_; }
  const cf::Swarm& swarm() const { return *swarm_; }
  Simulation& sim() { return swarm_->sim(); }
  int n() const { return swarm_->n(); }
  const SwarmSetup& setup() const { return setup_; }
  const Formation& formation() const { return formation_; }
  const SwarmScript& script() const { return *script_; }

 private:
  SwarmSetup setup_;
  Formation formation_;
  std::unique_ptr<cf::Swarm> swarm_;
  std::shared_ptr<SwarmScript> script_;
};

}  // namespace pg

#endif  // PG_EXPERIMENTS_SWARM_FLIGHT_SWARM_H_
