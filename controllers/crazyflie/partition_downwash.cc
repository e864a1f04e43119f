#include "controllers/crazyflie/partition_downwash.h"

#include <algorithm>
#include <cmath>

#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/thrust_map.h"

namespace pg::cf {
namespace {

double RotorOmega(double thrust) { return PwmToOmega(ThrustToPwm(thrust)); }

}  // namespace

void PartitionDownwash::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  const size_t n = discs_.size();
  for (size_t s = 0; s < part_.drones.size(); ++s) {
    const size_t lo = part_.drones[s];
    const Vec3& pl = centre_[lo];
    above_.clear();
    for (size_t up = 0; up < n; ++up) {
      const Vec3& pu = centre_[up];
      const double dz = pu[2] - pl[2];
      if (up == lo || dz < -2.0 * kArm) continue;  // tilt moves rotors < arm
      const double reach = flow_.Reach(discs_[up], std::max(dz, 0.0) + kArm);
      if (std::hypot(pu[0] - pl[0], pu[1] - pl[1]) > reach + 2.0 * kArm)
        continue;
      above_.push_back(up);
    }
    if (above_.empty()) continue;
    const int body = part_.body[s];
    const mjtNum* R = d->xmat + 9 * body;
    const mjtNum* v = d->qvel + part_.qvel[s];
    const double climb = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
    for (int k = 0; k < 4; ++k) {
      double w2 = 0.0;
      for (size_t up : above_) {
        const double u = flow_.DownwardVelocity(discs_[up], discs_[lo][k].pos);
        w2 += u * u;
      }
      const double w = std::sqrt(w2);
      const double t = discs_[lo][k].thrust;
      const double dt = flow_.ThrustChange(t, RotorOmega(t), climb, w * R[8]);
      if (dt == 0.0) continue;
      mjtNum f[3] = {R[2] * dt, R[5] * dt, R[8] * dt}, zero[3] = {0, 0, 0};
      mj_applyFT(m, d, f, zero, d->site_xpos + 3 * part_.site[s][k], body,
                 qfrc);
    }
  }
}

}  // namespace pg::cf
