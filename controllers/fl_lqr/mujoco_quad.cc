#include "controllers/fl_lqr/mujoco_quad.h"

#include <algorithm>
#include <cmath>

#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg::fl_lqr {
namespace {

int FreeJointOf(const mjModel* m, int body) {
  const int j = m->body_jntadr[body];
  if (j < 0 || m->jnt_type[j] != mjJNT_FREE) {
    throw pg::Error("fl_lqr: body '" +
                    std::string(mj_id2name(m, mjOBJ_BODY, body)) +
                    "' has no free joint");
  }
  return j;
}

}  // namespace

SeedQuadParams CoefficientsOfBody(const mjModel* m, int body) {
  const double jx = m->body_inertia[3 * body],
               jy = m->body_inertia[3 * body + 1],
               jz = m->body_inertia[3 * body + 2];
  SeedQuadParams p;
  p.roll_gain = 1 / jx;
  p.pitch_gain = 1 / jy;
  p.yaw_gain = 1 / jz;
  p.roll_coupling = (jy - jz) / jx;
  p.pitch_coupling = (jz - jx) / jy;
  p.yaw_coupling = (jx - jy) / jz;
  p.thrust_gain = 1 / m->body_mass[body];
  p.gravity = std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] +
                        m->opt.gravity[1] * m->opt.gravity[1] +
                        m->opt.gravity[2] * m->opt.gravity[2]);
  return p;
}

State SeedStateOf(const mjModel* m, const mjData* d, int body) {
  const int j = FreeJointOf(m, body);
  const mjtNum* q = d->qpos + m->jnt_qposadr[j];
  const mjtNum* v = d->qvel + m->jnt_dofadr[j];
  mjtNum r[9];
  mju_quat2Mat(r, q + 3);  // row-major, body to world
  const double phi = std::atan2(r[7], r[8]);
  const double theta_mj = -std::asin(std::clamp(r[6], -1.0, 1.0));
  const double psi_mj = std::atan2(r[3], r[0]);
  State x;
  x << phi, v[3], -theta_mj, -v[4], -psi_mj, -v[5], -q[2], -v[2], q[0], v[0],
      -q[1], -v[1];
  return x;
}

void SetSeedState(const mjModel* m, mjData* d, int body, const State& x) {
  const int j = FreeJointOf(m, body);
  mjtNum* q = d->qpos + m->jnt_qposadr[j];
  mjtNum* v = d->qvel + m->jnt_dofadr[j];
  q[0] = x[8];
  q[1] = -x[10];
  q[2] = -x[6];
  // R_mj = Rz(-psi) Ry(-theta) Rx(phi)
  mjtNum qz[4] = {std::cos(-x[4] / 2), 0, 0, std::sin(-x[4] / 2)};
  mjtNum qy[4] = {std::cos(-x[2] / 2), 0, std::sin(-x[2] / 2), 0};
  mjtNum qx[4] = {std::cos(x[0] / 2), std::sin(x[0] / 2), 0, 0};
  mjtNum zy[4];
  mju_mulQuat(zy, qz, qy);
  mju_mulQuat(q + 3, zy, qx);
  v[0] = x[9];
  v[1] = -x[11];
  v[2] = -x[7];
  v[3] = x[1];
  v[4] = -x[3];
  v[5] = -x[5];
}

SeedLawController::SeedLawController(std::shared_ptr<ControlLaw> law,
                                     double period, std::string body_name)
    : law_(std::move(law)), period_(period), body_name_(std::move(body_name)) {}

void SeedLawController::Bind(const mjModel* m) {
  body_ = RequireId(m, mjOBJ_BODY, body_name_, "fl_lqr controller");
  FreeJointOf(m, body_);
  const char* names[4] = {"thrust", "roll_torque", "pitch_torque",
                          "yaw_torque"};
  for (int i = 0; i < 4; ++i) {
    act_[i] = RequireId(m, mjOBJ_ACTUATOR, names[i], "fl_lqr controller");
  }
}

void SeedLawController::Compute(const mjModel* m, mjData* d) {
  last_ = law_->Compute(d->time, SeedStateOf(m, d, body_));
  d->ctrl[act_[0]] = last_[0];
  d->ctrl[act_[1]] = last_[1];
  d->ctrl[act_[2]] = -last_[2];
  d->ctrl[act_[3]] = -last_[3];
}

}  // namespace pg::fl_lqr
