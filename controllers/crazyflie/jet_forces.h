// The two steps of rotor downwash between drones that the single world
// (Downwash, aero.h) and the partitioned engine (PartitionDownwash) share,
// so both apply the same forces with the same arithmetic: which drones'
// jets can reach a drone, and the thrust change of its rotors in them.
#ifndef PG_CONTROLLERS_CRAZYFLIE_JET_FORCES_H_
#define PG_CONTROLLERS_CRAZYFLIE_JET_FORCES_H_

#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <vector>

#include "controllers/crazyflie/downwash.h"

namespace pg::cf {

using RotorDiscs = std::array<RotorDisc, 4>;

// Whether the jet of the drone centred at `upper` (its discs) may reach
// the drone centred at `lower` (body origins [m, world]): a cheap reject on
// the centres before the per-rotor flow; a tilt moves rotors by less than
// an arm.
bool JetMayReach(const DownwashFlow& flow, const RotorDiscs& upper_discs,
                 const mjtNum* upper, const mjtNum* lower);

// The lower drone's four rotors in the jets of the drones `above` (indices
// into `discs`): the jets' momentum fluxes add (rho U^2 per area), so their
// downward speeds add in quadrature; each rotor's thrust change (inflow
// along its axis, the body's climb rate from qvel at `qvel`) is applied
// along the rotor axis at its site, on `body`, into `qfrc`.
void ApplyJetThrust(const mjModel* m, mjData* d, const DownwashFlow& flow,
                    const std::vector<RotorDiscs>& discs, std::size_t lower,
                    const std::vector<std::size_t>& above, int body, int qvel,
                    const std::array<int, 4>& sites, mjtNum* qfrc);

}  // namespace pg::cf

#endif  // PG_CONTROLLERS_CRAZYFLIE_JET_FORCES_H_
