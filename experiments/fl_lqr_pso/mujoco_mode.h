// fl_lqr_pso's MuJoCo mode: the FL-LQR flown on mjcf/fl_quad.xml through
// a MuJoCo controller, against the seed ODE with the same coefficients and
// law (where they agree, where they part), and the seed-coefficient design
// flown on the physical body (model mismatch). CSV, metrics, plots, MP4.
#ifndef PG_EXPERIMENTS_FL_LQR_PSO_MUJOCO_MODE_H_
#define PG_EXPERIMENTS_FL_LQR_PSO_MUJOCO_MODE_H_

#include "experiments/fl_lqr_pso/setup.h"
#include "src/io/experiment.h"

namespace pg::fl_lqr_pso {

void RunMujocoMode(RunContext& ctx, const Setup& setup);

}  // namespace pg::fl_lqr_pso

#endif  // PG_EXPERIMENTS_FL_LQR_PSO_MUJOCO_MODE_H_
