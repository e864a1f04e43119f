// cf::Downwash's force (aero.h) on the drones of one world of a
// partitioned swarm (partitioned_swarm.h) from every drone of the swarm:
// the same arithmetic, in the same order, with the upper drones' rotor
// discs from the engine's snapshot of this step's position stage, so the
// forces equal the single world's to the bit.
#ifndef CONTROLLERS_CRAZYFLIE_PARTITION_DOWNWASH_H_
#define CONTROLLERS_CRAZYFLIE_PARTITION_DOWNWASH_H_

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "controllers/crazyflie/downwash.h"
#include "src/sim/controller.h"

namespace pg::cf {

// The drones of one world: global index, free-joint dof, body and rotor
// sites of each slot (slot s is cf<s> in the world's model).
struct PartitionDrones {
  std::vector<int> drones;  // global indices, ascending
  std::vector<int> qpos, qvel, body;
  std::vector<std::array<int, 4>> site;
};

class PartitionDownwash : public ForceModel {
 public:
  using Discs = std::vector<std::array<RotorDisc, 4>>;
  // discs[i] (site positions [m, world] and thrust [N]) and centre[i] (body
  // origin [m, world]) of every drone i, filled before Apply; all held by
  // reference
  PartitionDownwash(const DownwashFlow& flow, const Discs& discs,
                    const std::vector<Vec3>& centre,
                    const PartitionDrones& part)
      : flow_(flow), discs_(discs), centre_(centre), part_(part) {}
  std::string name() const override { return "crazyflie_downwash"; }
  void Bind(const mjModel*) override {}
  void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) override;

 private:
  const DownwashFlow& flow_;
  const Discs& discs_;
  const std::vector<Vec3>& centre_;
  const PartitionDrones& part_;
  std::vector<size_t> above_;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_PARTITION_DOWNWASH_H_
