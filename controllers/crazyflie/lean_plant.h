// The lean Crazyflie plant in one place: the SwarmConfig switches and the
// plant states that stand in for what they leave out. Same dynamics as the
// full plant to rounding (tests/crazyflie/lean_plant_test.cc), a step 2.5x
// (1 drone) to 4.7x (64 drones) cheaper (docs/PERFORMANCE.md):
//   - no motor actuators: cf::Rotors applies the lagged rotor thrust
//   - no accelerometer sensors: cf::Accelerometers reads qacc
//   - explicit contact pairs instead of the broadphase
//   - visual geoms only when something renders (they never touch dynamics)
#ifndef CONTROLLERS_CRAZYFLIE_LEAN_PLANT_H_
#define CONTROLLERS_CRAZYFLIE_LEAN_PLANT_H_

#include <cstdint>
#include <memory>

#include "controllers/crazyflie/accelerometers.h"
#include "controllers/crazyflie/aero.h"
#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/rotors.h"
#include "src/sim/simulation.h"

namespace pg::cf {

// Sets the lean switches on `sc`; `visuals` keeps the render-only geoms.
void MakeLean(SwarmConfig& sc, bool visuals);

class LeanPlant {
 public:
  // rotors (lag tau [s]) and accelerometers for drones cf0..cf<n-1>,
  // attached to `sim` (before its first step)
  LeanPlant(Simulation& sim, int n, double motor_tau = kMotorTau);
  // points a firmware at the rotors and accelerometers
  void Configure(FirmwareConfig& fc) const;
  // the firmware of drone i on this plant: `base` with the drone index and
  // the random streams "positioning/<i>" and "radio/<i>" of the run's seed
  std::shared_ptr<CrazyflieFirmware> MakeFirmware(int i, FirmwareConfig base,
                                                  std::uint64_t seed) const;
  // an aerodynamic model reading the rotors' thrust, attached to the sim
  void AddAero(Simulation& sim, std::shared_ptr<RotorForceModel> model) const;
  const std::shared_ptr<Rotors>& rotors() const { return rotors_; }
  const std::shared_ptr<Accelerometers>& accelerometers() const {
    return accelerometers_;
  }

 private:
  std::shared_ptr<Rotors> rotors_;
  std::shared_ptr<Accelerometers> accelerometers_;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_LEAN_PLANT_H_
