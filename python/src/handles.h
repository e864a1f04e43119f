// What the Python module holds: a Crazyflie swarm from the swarm builder or
// any MJCF model, each a pg::Simulation with firmware attached, and cflib
// handles on its drones. Stepping releases the GIL (module.cc); numpy views
// on mjData keep their owner alive.
#ifndef PYTHON_SRC_HANDLES_H_
#define PYTHON_SRC_HANDLES_H_

#include <memory>
#include <string>
#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/sim/simulation.h"

namespace pg::python {

// One drone's firmware with cflib's host API on its commander.
struct Drone {
  std::shared_ptr<cf::CrazyflieFirmware> firmware;
  std::unique_ptr<cf::cflib::Crazyflie> cflib;
};

// The part every handle shares: a simulation, started on the first step.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual Simulation& sim() = 0;
  // n physics steps; the caller releases the GIL
  void Step(long n);
  Drone& drone(int i);
  int drones() const { return static_cast<int>(drones_.size()); }

 protected:
  virtual void StartOnce() = 0;
  std::vector<Drone> drones_;
};

// cf::Swarm from a SwarmSpec (lean or full plant), every drone with cflib.
class SwarmHandle : public Stepper {
 public:
  explicit SwarmHandle(const cf::SwarmSpec& spec);
  Simulation& sim() override { return swarm_->sim(); }
  cf::Swarm& swarm() { return *swarm_; }

 private:
  void StartOnce() override;
  std::unique_ptr<cf::Swarm> swarm_;
  bool started_ = false;
};

// Any MJCF model; Crazyflies named cf<i> (CrazyflieMjcf's names, full
// plant: actuators cf<i>_m1..m4, sensors cf<i>_gyro/_acc/_quat/_pos) get
// firmware with AttachFirmware before the first step.
class ModelHandle : public Stepper {
 public:
  explicit ModelHandle(ModelPtr model);
  Simulation& sim() override { return *sim_; }
  int AttachFirmware(int drone, std::uint64_t seed);

 private:
  void StartOnce() override;
  std::unique_ptr<Simulation> sim_;
  std::vector<int> attached_;  // drone indices i of cf<i>
  bool started_ = false;
};

}  // namespace pg::python

#endif  // PYTHON_SRC_HANDLES_H_
