#include "controllers/crazyflie/jet_forces.h"

#include <algorithm>
#include <cmath>

#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/thrust_map.h"

namespace pg::cf {

bool JetMayReach(const DownwashFlow& flow, const RotorDiscs& upper_discs,
                 const mjtNum* upper, const mjtNum* lower) {
  const double dz = upper[2] - lower[2];
  if (dz < -2.0 * kArm) return false;
  const double reach = flow.Reach(upper_discs, std::max(dz, 0.0) + kArm);
  return std::hypot(upper[0] - lower[0], upper[1] - lower[1]) <=
         reach + 2.0 * kArm;
}

void ApplyJetThrust(const mjModel* m, mjData* d, const DownwashFlow& flow,
                    const std::vector<RotorDiscs>& discs, std::size_t lower,
                    const std::vector<std::size_t>& above, int body, int qvel,
                    const std::array<int, 4>& sites, mjtNum* qfrc) {
  const mjtNum* R = d->xmat + 9 * body;
  const mjtNum* v = d->qvel + qvel;  // world linear velocity
  const double climb = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
  for (int k = 0; k < 4; ++k) {
    double w2 = 0.0;
    for (std::size_t up : above) {
      const double u = flow.DownwardVelocity(discs[up], discs[lower][k].pos);
      w2 += u * u;
    }
    const double w = std::sqrt(w2);
    const double t = discs[lower][k].thrust;
    // inflow along the rotor axis: the air's velocity (0, 0, -w) on -z_body
    const double dt =
        flow.ThrustChange(t, PwmToOmega(ThrustToPwm(t)), climb, w * R[8]);
    if (dt == 0.0) continue;
    mjtNum f[3] = {R[2] * dt, R[5] * dt, R[8] * dt}, zero[3] = {0, 0, 0};
    mj_applyFT(m, d, f, zero, d->site_xpos + 3 * sites[k], body, qfrc);
  }
}

}  // namespace pg::cf
