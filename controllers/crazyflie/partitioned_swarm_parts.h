// The pieces of PartitionedEngine (partitioned_swarm.h) that its source
// files share: one world, a drone's movable state, and the router that is
// the firmware's plant. Internal to the engine.
#ifndef CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_PARTS_H_
#define CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_PARTS_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/crazyflie/accelerometers.h"
#include "controllers/crazyflie/partition_downwash.h"
#include "controllers/crazyflie/partitioned_swarm.h"
#include "controllers/crazyflie/rotors.h"
#include "src/sim/error.h"

namespace pg::cf {

// One MuJoCo world of the swarm: drones `drones` (global indices,
// ascending) in slots 0..K-1, named cf<slot> in its model.
struct PartitionedEngine::Partition : PartitionDrones {
  std::unique_ptr<Simulation> sim;
  std::shared_ptr<Rotors> rotors;
  std::shared_ptr<Accelerometers> acc;
  std::vector<std::array<int, 3>> sensor;  // gyro, quat, pos
};

// what moves with a drone into another world
struct PartitionedEngine::DroneState {
  std::array<mjtNum, 7> qpos{};
  std::array<mjtNum, 6> qvel{}, warm{};
  std::array<double, 4> thrust{}, command{};
};

// MotorBank and Imu of drone i, wherever it is stepped. Called from the
// partitions' threads, each for its own drones only.
class PartitionedEngine::Router : public MotorBank, public Imu {
 public:
  explicit Router(PartitionedEngine& e)
      : e_(e), command_(4 * e.n_, 0.0), force_(e.n_, {0.0, 0.0, 0.0}) {}
  void BindDrone(const mjModel*, int i, const std::string& who) override {
    if (i < 0 || i >= e_.n_) {
      throw Error(who + ": the partitioned swarm has " + std::to_string(e_.n_) +
                  " drones");
    }
  }
  void Command(mjData*, int i, int k, double thrust_n) override {
    command_[4 * i + k] = thrust_n;
    Rotors(i).SetCommand(e_.where_[i].slot, k, thrust_n);
  }
  double Thrust(const mjModel*, const mjData*, int i, int k) const override {
    return e_.parts_[e_.where_[i].part]->rotors->Thrust(e_.where_[i].slot, k);
  }
  void Hold(const mjModel*, mjData*, int i, int k, double thrust_n) override {
    command_[4 * i + k] = thrust_n;
    Rotors(i).SetThrust(e_.where_[i].slot, k, thrust_n);
  }
  // the gyro as copied into the view with the drone's other sensors
  std::array<double, 3> Gyro(const mjData* d, int i) const override {
    const mjtNum* s = d->sensordata + e_.view_sensor_[i][0];
    return {s[0], s[1], s[2]};
  }
  // the accelerometer after the last step (as cf::Accelerometers gives it)
  std::array<double, 3> SpecificForce(const mjData*, int i) const override {
    return force_[i];
  }
  double command(int i, int k) const { return command_[4 * i + k]; }
  void set_force(int i, const std::array<double, 3>& f) { force_[i] = f; }

 private:
  cf::Rotors& Rotors(int i) { return *e_.parts_[e_.where_[i].part]->rotors; }
  PartitionedEngine& e_;
  std::vector<double> command_;
  std::vector<std::array<double, 3>> force_;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_PARTS_H_
