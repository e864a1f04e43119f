// The partitioned swarm engine (SwarmSpec::engine = kPartitioned,
// swarm_builder.h): the drones of a lean-plant swarm are split over several
// MuJoCo worlds ("partitions", each the drones' bodies, the floor and
// MuJoCo's broadphase for contacts), stepped in parallel on a StepPool. The
// swarm's Simulation keeps the whole model as a view: it is never stepped
// by MuJoCo; after every step the partitions' states are copied into it
// (qpos, qvel, the firmware's sensors, and the kinematics when the model has
// visual geoms, for the video), so that host scripts, metrics and the
// recorder see one swarm.
//
// What couples the partitions, each step:
//  * every drone's firmware is bound to the view (its sensors copied there
//    from the drone's partition) and drives its partition's rotors through
//    a router (MotorBank and Imu by the drone's global index);
//  * downwash: after the partitions' position stage the engine publishes
//    every drone's rotor discs (site positions and thrust) and each
//    partition applies the force from all drones above its own, with the
//    arithmetic of cf::Downwash (aero.h), so the forces equal the single
//    world's (tests/crazyflie/partitioned_swarm_test.cc);
//  * contacts: after each step, drones whose collision spheres are within
//    reach of each other (2 bounding radii + 2 margins + 1 cm) are moved
//    into one partition, the cluster's lowest-indexed drone's (the touched
//    partitions are rebuilt, every state copied: qpos, qvel, the solver's
//    warm start, rotor thrust and command), before they can touch; MuJoCo
//    then resolves their contact in one world. Drones never move back.
// Which drones share a world depends on the partition count and the flight,
// never on the thread count: results are bit-identical for any `threads`.
// Needs the lean plant and Euler or implicit; extra worldbody objects are
// drawn in the view only (they do not collide, as in the lean plant).
#ifndef CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_H_
#define CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_H_

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/downwash.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/plant_io.h"
#include "src/sim/simulation.h"
#include "src/sim/step_pool.h"

namespace pg::cf {

struct PartitionSettings {
  // number of worlds; 0: ceil(N / 32), never more than N
  int partitions = 0;
  // threads stepping them; 0: min(partitions, hardware threads)
  int threads = 0;
};

class PartitionedEngine : public Stepper {
 public:
  // `world`: the swarm's model (drones resolved; the lean switches are set
  // per partition), `aero` the force models every partition gets.
  PartitionedEngine(const SwarmConfig& world, const AeroSwitches& aero,
                    const PartitionSettings& settings, bool check_divergence,
                    const std::string& name);
  ~PartitionedEngine() override;

  // the plant as the firmware sees it: drone i's rotors and IMU, wherever
  // it is stepped
  std::shared_ptr<MotorBank> motors();
  std::shared_ptr<Imu> imu();
  // drone i's firmware runs each step in drone i's partition (before Start)
  void SetFirmware(std::vector<std::shared_ptr<CrazyflieFirmware>> firmware);

  void Start(const mjModel* m, mjData* d) override;
  void Step(const mjModel* m, mjData* d) override;

  int drones() const { return n_; }
  int partitions() const { return static_cast<int>(parts_.size()); }
  int threads() const { return pool_ ? pool_->threads() : 1; }
  // partition of drone i, and the drones of partition p (ascending)
  int PartitionOf(int i) const { return where_[i].part; }
  std::vector<int> DronesOf(int p) const;
  // drones moved between partitions so far
  int migrations() const { return migrations_; }
  // drone-drone contacts in the current step, all partitions
  int DroneContacts() const;
  // the MuJoCo world of partition p (null if it holds no drone)
  const mjModel* partition_model(int p) const;
  const mjData* partition_data(int p) const;

  struct Partition;
  struct Slot {
    int part = 0, slot = 0;
  };

 private:
  struct DroneState;
  class Router;
  std::unique_ptr<Partition> Build(int p, const std::vector<int>& drones,
                                   double time);
  DroneState Capture(int i) const;
  void Restore(int i, const DroneState& s);
  void RunFirmware(const Partition& part);
  void Publish(const Partition& part);
  void Mirror(const Partition& part);
  void Migrate();

  SwarmConfig world_;
  AeroSwitches aero_;
  bool check_divergence_;
  std::string name_;
  int n_;
  int requested_threads_;
  double near_m_ = 0.0;  // centre distance that merges two drones' worlds
  std::vector<std::unique_ptr<Partition>> parts_;
  std::vector<Slot> where_;  // per drone
  std::unique_ptr<StepPool> pool_;
  std::shared_ptr<Router> router_;
  std::vector<std::shared_ptr<CrazyflieFirmware>> firmware_;
  std::vector<std::int64_t> firmware_divisor_;
  DownwashFlow flow_;
  // per drone: rotor discs after the position stage (downwash)
  std::vector<std::array<RotorDisc, 4>> discs_;
  std::vector<Vec3> centre_;
  // the view
  const mjModel* view_m_ = nullptr;
  mjData* view_d_ = nullptr;
  std::vector<int> view_qpos_, view_qvel_;
  std::vector<std::array<int, 3>> view_sensor_;  // gyro, quat, pos
  std::vector<int> order_;                       // drones sorted by x
  std::int64_t tick_ = 0;
  int migrations_ = 0;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_PARTITIONED_SWARM_H_
