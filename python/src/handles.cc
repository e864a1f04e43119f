#include "python/src/handles.h"

#include <stdexcept>
#include <string>

#include "src/sim/error.h"

namespace pg::python {

void Stepper::Step(long n) {
  if (n < 0) throw std::invalid_argument("step: n must be >= 0");
  StartOnce();
  Simulation& s = sim();
  for (long k = 0; k < n; ++k) s.Step();
}

Drone& Stepper::drone(int i) {
  if (i < 0 || i >= drones())
    throw std::out_of_range("no drone " + std::to_string(i) + " (" +
                            std::to_string(drones()) + " with firmware)");
  return drones_[i];
}

SwarmHandle::SwarmHandle(const cf::SwarmSpec& spec)
    : swarm_(std::make_unique<cf::Swarm>(spec)) {
  for (int i = 0; i < swarm_->n(); ++i) {
    Drone d;
    // the swarm owns the firmware; the handle outlives nothing of it
    d.firmware = std::shared_ptr<cf::CrazyflieFirmware>(std::shared_ptr<void>(),
                                                        &swarm_->firmware(i));
    d.cflib = std::make_unique<cf::cflib::Crazyflie>(d.firmware->commander());
    drones_.push_back(std::move(d));
  }
}

void SwarmHandle::StartOnce() {
  if (started_) return;
  swarm_->Start();
  started_ = true;
}

ModelHandle::ModelHandle(ModelPtr model)
    : sim_(std::make_unique<Simulation>(std::move(model))) {}

int ModelHandle::AttachFirmware(int drone, std::uint64_t seed) {
  if (started_)
    throw std::logic_error("attach_firmware: before the first step");
  for (int a : attached_)
    if (a == drone)
      throw std::invalid_argument("attach_firmware: drone " +
                                  std::to_string(drone) + " has firmware");
  cf::FirmwareConfig fc;
  fc.drone = drone;
  fc.period_s = sim_->timestep();
  fc.positioning.seed = seed;
  fc.radio.seed = seed + 1;
  Drone d;
  d.firmware = std::make_shared<cf::CrazyflieFirmware>(fc);
  d.cflib = std::make_unique<cf::cflib::Crazyflie>(d.firmware->commander());
  // binds now, so a missing actuator or sensor is reported here
  d.firmware->Bind(sim_->model());
  drones_.push_back(std::move(d));
  attached_.push_back(drone);
  return drones() - 1;
}

void ModelHandle::StartOnce() {
  if (started_) return;
  for (Drone& d : drones_) sim_->AddController(d.firmware);
  sim_->Start();
  started_ = true;
}

}  // namespace pg::python
