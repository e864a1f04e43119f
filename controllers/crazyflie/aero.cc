#include "controllers/crazyflie/aero.h"

#include <algorithm>
#include <cmath>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/jet_forces.h"
#include "controllers/crazyflie/mixer.h"
#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/thrust_map.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg::cf {

std::vector<DroneHandles> BindDrones(const mjModel* m, int n,
                                     const std::string& who,
                                     MotorBank& motors) {
  std::vector<DroneHandles> out;
  for (int i = 0; n <= 0 || i < n; ++i) {
    if (n <= 0 && mj_name2id(m, mjOBJ_BODY, DroneName(i).c_str()) < 0) break;
    DroneHandles h;
    h.index = i;
    h.body = RequireId(m, mjOBJ_BODY, DroneName(i), who);
    const int jnt = RequireId(m, mjOBJ_JOINT, DroneName(i) + "_root", who);
    h.qvel = m->jnt_dofadr[jnt];
    motors.BindDrone(m, i, who);
    for (int k = 0; k < 4; ++k)
      h.site[k] = RequireId(m, mjOBJ_SITE, MotorName(i, k + 1), who);
    out.push_back(h);
  }
  if (out.empty()) throw Error(who + ": no drone body 'cf0' in model");
  return out;
}

void RotorDrag::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  for (const DroneHandles& h : drones_) {
    double omega = 0.0;
    for (int k = 0; k < 4; ++k)
      omega += PwmToOmega(ThrustToPwm(Thrust(m, d, h, k)));
    const mjtNum* R = d->xmat + 9 * h.body;
    const mjtNum* v =
        d->qvel + h.qvel;  // world linear velocity of the body origin
    mjtNum vb[3], fb[3], fw[3], zero[3] = {0, 0, 0};
    mju_mulMatTVec(vb, R, v, 3, 3);
    for (int k = 0; k < 3; ++k) fb[k] = -k_[k] * omega * vb[k];
    mju_mulMatVec(fw, R, fb, 3, 3);
    mj_applyFT(m, d, fw, zero, d->xipos + 3 * h.body, h.body, qfrc);
  }
}

GroundEffect::GroundEffect(int n, double floor_z, double coeff)
    : RotorForceModel(n),
      floor_z_(floor_z),
      coeff_(coeff),
      min_height_(kPropRadius / 4.0 * std::sqrt(coeff)) {}

double GroundEffect::Gain(double h) const {
  const double hc = std::max(h, min_height_);
  const double x = kPropRadius / (4.0 * hc);
  return coeff_ * x * x;
}

void GroundEffect::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  for (const DroneHandles& h : drones_) {
    const mjtNum* R = d->xmat + 9 * h.body;
    if (R[8] <= 0.0) continue;  // upside down: no cushion
    for (int k = 0; k < 4; ++k) {
      const mjtNum* p = d->site_xpos + 3 * h.site[k];
      const double df = Thrust(m, d, h, k) * Gain(p[2] - floor_z_);
      mjtNum f[3] = {R[2] * df, R[5] * df, R[8] * df}, zero[3] = {0, 0, 0};
      mj_applyFT(m, d, f, zero, p, h.body, qfrc);
    }
  }
}

namespace {

// rotors of a level drone centred at c (the plant's motor positions), each
// giving t [N]
std::array<RotorDisc, 4> LevelRotors(const Vec3& c, double t) {
  const auto mp = MotorPositions();
  std::array<RotorDisc, 4> r;
  for (int k = 0; k < 4; ++k) {
    r[k].pos = {c[0] + mp[k][0], c[1] + mp[k][1], c[2]};
    r[k].thrust = t;
  }
  return r;
}

double RotorOmega(double thrust) { return PwmToOmega(ThrustToPwm(thrust)); }

}  // namespace

double Downwash::Force(double dz, double dxy, double upper_thrust,
                       double lower_thrust) const {
  const auto upper = LevelRotors({0, 0, 0}, 0.25 * upper_thrust);
  const auto lower = LevelRotors({dxy, 0, -dz}, 0.25 * lower_thrust);
  double f = 0.0;
  for (const RotorDisc& r : lower) {
    const double w = flow_.DownwardVelocity(upper, r.pos);
    f -= flow_.ThrustChange(r.thrust, RotorOmega(r.thrust), 0.0, w);
  }
  return f;
}

void Downwash::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  if (!enabled_) return;
  std::vector<std::array<RotorDisc, 4>> discs(drones_.size());
  for (size_t i = 0; i < drones_.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      const mjtNum* p = d->site_xpos + 3 * drones_[i].site[k];
      discs[i][k] = {{p[0], p[1], p[2]}, Thrust(m, d, drones_[i], k)};
    }
  }
  for (size_t lo = 0; lo < drones_.size(); ++lo) {
    const DroneHandles& h = drones_[lo];
    // the drones whose flow can reach this one
    const mjtNum* pl = d->xpos + 3 * h.body;
    std::vector<size_t> above;
    for (size_t up = 0; up < drones_.size(); ++up) {
      if (up != lo &&
          JetMayReach(flow_, discs[up], d->xpos + 3 * drones_[up].body, pl)) {
        above.push_back(up);
      }
    }
    if (above.empty()) continue;
    ApplyJetThrust(m, d, flow_, discs, lo, above, h.body, h.qvel, h.site, qfrc);
  }
}

}  // namespace pg::cf
