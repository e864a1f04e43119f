#include "controllers/payload/payload_plant.h"

#include <cmath>
#include <numbers>

#include "controllers/payload/payload_mjcf.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg::payload {

RotorForces::RotorForces(const QuadParams& q, int quads, RotorFault fault)
    : q_(q), n_(quads), fault_(fault) {}

void RotorForces::Bind(const mjModel* m) {
  body_ = RequireId(m, mjOBJ_BODY, "frame", name());
  site_.clear();
  act_.clear();
  actuator_.clear();
  for (int i = 0; i < n_; ++i) {
    for (int k = 0; k < 4; ++k) {
      site_.push_back(RequireId(m, mjOBJ_SITE, RotorName(i, k), name()));
      const int a = RequireId(m, mjOBJ_ACTUATOR, RotorName(i, k), name());
      // MuJoCo 2.2.2: the activations belong to the last na actuators
      const int adr = a - (m->nu - m->na);
      if (m->actuator_dyntype[a] == mjDYN_NONE || adr < 0) {
        throw Error(name() + ": actuator '" + RotorName(i, k) +
                    "' has no activation (rotor lag)");
      }
      actuator_.push_back(a);
      act_.push_back(adr);
    }
  }
}

void RotorForces::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  const double b = q_.thrust_factor_n_s2, kd = q_.DragFactor();
  const double jr = q_.rotor_inertia_kg_m2, tau = q_.rotor_tau_s;
  const mjtNum* c = d->subtree_com + 3 * body_;
  const mjtNum* w = d->cvel + 6 * body_;  // world angular velocity first
  mjtNum force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
  for (int i = 0; i < n_; ++i) {
    const double scale =
        (i == fault_.quad && d->time >= fault_.time_s) ? fault_.factor : 1.0;
    for (int k = 0; k < 4; ++k) {
      const int r = 4 * i + k;
      const double om = d->act[act_[r]];
      const double om_dot = (d->ctrl[actuator_[r]] - om) / tau;
      const mjtNum* xm = d->site_xmat + 9 * site_[r];
      const mjtNum z[3] = {xm[2], xm[5], xm[8]};
      const double spin = (k % 2 == 0) ? 1.0 : -1.0;  // about +z for 1, 3
      const double thrust = scale * b * om * om;
      const mjtNum* p = d->site_xpos + 3 * site_[r];
      const mjtNum arm[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
      mjtNum f[3] = {thrust * z[0], thrust * z[1], thrust * z[2]}, rf[3];
      mju_cross(rf, arm, f);
      // yaw reaction and spin-up reaction along z; gyroscopic -w x h
      const double tz = -spin * scale * kd * om * om - spin * jr * om_dot;
      const mjtNum h[3] = {spin * jr * om * z[0], spin * jr * om * z[1],
                           spin * jr * om * z[2]};
      mjtNum gyro[3];
      mju_cross(gyro, w, h);
      for (int a = 0; a < 3; ++a) {
        force[a] += f[a];
        torque[a] += rf[a] + tz * z[a] - gyro[a];
      }
    }
  }
  mjtNum point[3] = {c[0], c[1], c[2]};
  mj_applyFT(m, d, force, torque, point, body_, qfrc);
}

ParamBinding<WindParams> WindParamBlock() {
  ParamBinding<WindParams> b;
  b.Bind("wind.enabled", &WindParams::enabled, "the eq. (34) gust on or off");
  b.Bind("wind.mode", &WindParams::mode, {"acceleration", "drag"},
         "eq. (34) as eq. (1)'s disturbance accelerations, or as air "
         "velocity through a drag");
  b.Bind("wind.gust_scale", &WindParams::gust_scale, "", {0, 100},
         "factor on eq. (34)");
  b.Bind("wind.drag_n_s2_m2", &WindParams::drag_n_s2_m2, "N s^2/m^2", {0, 1e3},
         "k of the drag mode, F = k |v_rel| v_rel");
  b.Bind("wind.turbulence_sigma_m_s", &WindParams::turbulence_sigma_m_s, "m/s",
         {0, 20}, "Dryden-style turbulence intensity (drag mode)");
  b.Bind("wind.turbulence_length_m", &WindParams::turbulence_length_m, "m",
         {0.1, 1e4}, "Dryden scale length");
  b.Bind("wind.airspeed_m_s", &WindParams::airspeed_m_s, "m/s", {0.1, 100},
         "airspeed in the Dryden time constant L / V");
  return b;
}

std::array<double, 3> Gust(double t) {
  std::array<double, 3> w{};
  const double shift[3] = {20, 30, 40};
  const double pi = std::numbers::pi;
  for (int i = 0; i < 3; ++i) {
    const double u = t - shift[i];
    w[i] = 0.5 * std::sin(pi * u / 20) + 0.2 * std::sin(pi * u / 10) +
           0.06 * std::sin(pi * u / 5);
  }
  return w;
}

Turbulence::Turbulence(const WindParams& w, std::uint64_t seed)
    : w_(w), rng_(StreamSeed(seed, "wind.turbulence")) {}

void Turbulence::Advance(const mjModel* m, const mjData*) {
  if (w_.turbulence_sigma_m_s <= 0) return;
  const double a =
      std::exp(-w_.airspeed_m_s * m->opt.timestep / w_.turbulence_length_m);
  const double s = w_.turbulence_sigma_m_s * std::sqrt(1 - a * a);
  for (double& v : v_) v = a * v + s * rng_.Gaussian();
}

WindForce::WindForce(const WindParams& w,
                     std::shared_ptr<const Turbulence> turb)
    : w_(w), turb_(std::move(turb)) {}

void WindForce::Bind(const mjModel* m) {
  body_ = RequireId(m, mjOBJ_BODY, "frame", name());
  mass_ = m->body_subtreemass[body_];
}

std::array<double, 3> WindForce::Wind(double t) const {
  std::array<double, 3> w{};
  if (w_.enabled) {
    w = Gust(t);
    for (double& v : w) v *= w_.gust_scale;
  }
  if (turb_ && w_.mode == "drag") {
    for (int i = 0; i < 3; ++i) w[i] += turb_->velocity()[i];
  }
  return w;
}

void WindForce::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  const std::array<double, 3> w = Wind(d->time);
  mjtNum f[3];
  if (w_.mode == "acceleration") {
    for (int i = 0; i < 3; ++i) f[i] = mass_ * w[i];
  } else {
    const mjtNum* v = d->cvel + 6 * body_ + 3;  // CoM linear velocity
    const mjtNum rel[3] = {w[0] - v[0], w[1] - v[1], w[2] - v[2]};
    const double s = w_.drag_n_s2_m2 * mju_norm3(rel);
    for (int i = 0; i < 3; ++i) f[i] = s * rel[i];
  }
  mjtNum zero[3] = {0, 0, 0};
  mjtNum point[3];
  mju_copy3(point, d->subtree_com + 3 * body_);
  mj_applyFT(m, d, f, zero, point, body_, qfrc);
}

Vec12 FrameTruth(const mjModel* m, const mjData* d, const FreeJoint& j) {
  (void)m;
  const mjtNum* q = d->qpos + j.qpos;
  const mjtNum* v = d->qvel + j.qvel;
  const double qw = q[3], qx = q[4], qy = q[5], qz = q[6];
  const double phi =
      std::atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy));
  const double theta =
      std::asin(std::clamp(2 * (qw * qy - qz * qx), -1.0, 1.0));
  const double psi =
      std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
  const double p = v[3], qq = v[4], r = v[5];  // body frame
  const double sf = std::sin(phi), cf = std::cos(phi);
  const double ct = std::cos(theta), tt = std::tan(theta);
  Vec12 x;
  x << phi, p + (sf * qq + cf * r) * tt, theta, cf * qq - sf * r, psi,
      (sf * qq + cf * r) / ct, q[0], v[0], q[1], v[1], q[2], v[2];
  return x;
}

std::array<double, 4> QuatFromEuler(double phi, double theta, double psi) {
  const double cr = std::cos(phi / 2), sr = std::sin(phi / 2);
  const double cp = std::cos(theta / 2), sp = std::sin(theta / 2);
  const double cy = std::cos(psi / 2), sy = std::sin(psi / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
          cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy};
}

}  // namespace pg::payload
