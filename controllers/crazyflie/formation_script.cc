#include "controllers/crazyflie/formation_script.h"

#include <algorithm>
#include <cmath>

namespace pg::cf {

double TransferTime(const FormationSchedule& s, const Formation& f) {
  if (s.move_s > 0) return s.move_s;
  const FormationSpec& spec = f.spec();
  const std::vector<Vec3> floor = FloorGrid(spec.n, spec.spacing);
  double longest = 0;
  for (int i = 0; i < spec.n; ++i) {
    const Vec3 p = f.Target(i, 0.0);
    longest =
        std::max(longest, std::hypot(p[0] - floor[i][0], p[1] - floor[i][1]));
  }
  return std::max(2.0, longest / 0.5);
}

FormationScript::FormationScript(const FormationSchedule& schedule,
                                 const Formation& formation,
                                 std::vector<CrazyflieFirmware*> drones)
    : schedule_(schedule), formation_(formation), drones_(std::move(drones)) {}

Vec3 FormationScript::Reference(int i, double t) const {
  // sim time accumulates rounding: phase boundaries get 1 ns of slack
  const double t0 = schedule_.formation_start();
  if (t < t0 - 1e-9 || t >= schedule_.land_start() - 1e-9) {
    return {NAN, NAN, NAN};
  }
  return formation_.Target(i, std::max(0.0, t - t0));
}

void FormationScript::Compute(const mjModel*, mjData* d) {
  const double t = d->time;
  const FormationSchedule& s = schedule_;
  const int n = static_cast<int>(drones_.size());
  // phase changes are one-off high-level commands
  if (phase_ == 0) {
    for (auto* f : drones_) {
      f->commander().takeoff(formation_.spec().height, s.takeoff_s);
    }
    phase_ = 1;
  }
  if (phase_ == 1 && t >= s.takeoff_s + 0.5 - 1e-9) {
    for (int i = 0; i < n; ++i) {
      const Vec3 p = formation_.Target(i, 0.0);
      drones_[i]->commander().go_to(p[0], p[1], p[2], 0.0, s.move_s);
    }
    phase_ = 2;
  }
  if (phase_ >= 2 && phase_ < 4 && t >= s.land_start() - 1e-9) {
    for (auto* f : drones_) {
      f->commander().stop_streaming();
      f->commander().land(0.0, s.land_s);
    }
    phase_ = 4;
  }
  // formation phase: stream position set-points like a cflib loop
  if (phase_ >= 2 && phase_ < 4 && t >= s.formation_start() - 1e-9) {
    phase_ = 3;
    for (int i = 0; i < n; ++i) {
      const Vec3 p = Reference(i, t);
      drones_[i]->commander().send_position_setpoint(p[0], p[1], p[2], 0.0);
    }
  }
}

}  // namespace pg::cf
