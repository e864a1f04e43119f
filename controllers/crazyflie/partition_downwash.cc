#include "controllers/crazyflie/partition_downwash.h"

#include "controllers/crazyflie/jet_forces.h"

namespace pg::cf {
void PartitionDownwash::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  for (size_t s = 0; s < part_.drones.size(); ++s) {
    const size_t lo = part_.drones[s];
    above_.clear();
    for (size_t up = 0; up < discs_.size(); ++up) {
      if (up != lo && JetMayReach(flow_, discs_[up], centre_[up].data(),
                                  centre_[lo].data())) {
        above_.push_back(up);
      }
    }
    if (above_.empty()) continue;
    ApplyJetThrust(m, d, flow_, discs_, lo, above_, part_.body[s],
                   part_.qvel[s], part_.site[s], qfrc);
  }
}

}  // namespace pg::cf
