#include "src/sim/free_body.h"

#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg {

FreeJoint FindFreeJoint(const mjModel* m, const std::string& joint) {
  FreeJoint j;
  j.joint = RequireId(m, mjOBJ_JOINT, joint, "free body");
  if (m->jnt_type[j.joint] != mjJNT_FREE) {
    throw Error("free body: joint '" + joint + "' is not a free joint");
  }
  j.qpos = m->jnt_qposadr[j.joint];
  j.qvel = m->jnt_dofadr[j.joint];
  j.body = m->jnt_bodyid[j.joint];
  return j;
}

void SetFreeState(const mjModel*, mjData* d, const FreeJoint& j,
                  const std::array<double, 3>& pos,
                  const std::array<double, 4>& quat,
                  const std::array<double, 3>& linvel,
                  const std::array<double, 3>& angvel_world) {
  mjtNum q[4] = {quat[0], quat[1], quat[2], quat[3]};
  mju_normalize4(q);
  for (int i = 0; i < 3; ++i) d->qpos[j.qpos + i] = pos[i];
  for (int i = 0; i < 4; ++i) d->qpos[j.qpos + 3 + i] = q[i];
  for (int i = 0; i < 3; ++i) d->qvel[j.qvel + i] = linvel[i];
  // body-frame angular velocity: R^T w
  mjtNum w[3] = {angvel_world[0], angvel_world[1], angvel_world[2]};
  mjtNum neg[4];
  mju_negQuat(neg, q);
  mjtNum local[3];
  mju_rotVecQuat(local, w, neg);
  for (int i = 0; i < 3; ++i) d->qvel[j.qvel + 3 + i] = local[i];
}

int ContactsBetweenFreeBodies(const mjModel* m, const mjData* d) {
  int count = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->body_rootid[m->geom_bodyid[d->contact[c].geom1]];
    const int b2 = m->body_rootid[m->geom_bodyid[d->contact[c].geom2]];
    if (b1 != 0 && b2 != 0 && b1 != b2) ++count;
  }
  return count;
}

std::array<double, 3> AngularVelocityWorld(const mjData* d,
                                           const FreeJoint& j) {
  const mjtNum* q = d->qpos + j.qpos + 3;
  mjtNum world[3];
  mju_rotVecQuat(world, d->qvel + j.qvel + 3, q);
  return {world[0], world[1], world[2]};
}

}  // namespace pg
