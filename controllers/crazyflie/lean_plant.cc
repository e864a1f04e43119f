#include "controllers/crazyflie/lean_plant.h"

#include <string>

#include "src/sim/random.h"

namespace pg::cf {

void MakeLean(SwarmConfig& sc, bool visuals) {
  sc.visuals = visuals;
  sc.rotor_actuators = false;
  sc.accelerometers = false;
  sc.explicit_contacts = true;
}

LeanPlant::LeanPlant(Simulation& sim, int n, double motor_tau)
    : rotors_(std::make_shared<Rotors>(n, motor_tau)),
      accelerometers_(std::make_shared<Accelerometers>(n)) {
  // the rotors' thrust is a force during the step and a state after it
  sim.AddForceModel(rotors_);
  sim.AddPlantState(rotors_);
  sim.AddPlantState(accelerometers_);
}

void LeanPlant::Configure(FirmwareConfig& fc) const {
  fc.rotors = rotors_;
  fc.accelerometers = accelerometers_;
}

std::shared_ptr<CrazyflieFirmware> LeanPlant::MakeFirmware(
    int i, FirmwareConfig base, std::uint64_t seed) const {
  base.drone = i;
  Configure(base);
  base.positioning.seed = StreamSeed(seed, "positioning/" + std::to_string(i));
  base.radio.seed = StreamSeed(seed, "radio/" + std::to_string(i));
  return std::make_shared<CrazyflieFirmware>(base);
}

void LeanPlant::AddAero(Simulation& sim,
                        std::shared_ptr<RotorForceModel> model) const {
  model->ReadThrustFrom(rotors_);
  sim.AddForceModel(std::move(model));
}

}  // namespace pg::cf
