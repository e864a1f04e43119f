// Seed 003's controllers on a MuJoCo quadrotor (mjcf/fl_quad.xml).
//
// Frames: the seed's vehicle frame is north-east-down with a
// forward-right-down body; MuJoCo's world here is z up with a
// forward-left-up body. With D = diag(1, -1, -1) (a half turn about x),
// W_mj = D W_seed and B_mj = D B_seed, so R_mj = D R_seed D =
// Rz(-psi) Ry(-theta) Rx(phi): MuJoCo's ZYX angles are (phi, -theta, -psi),
// positions (x, -y, -z), body rates (p, -q, -r), torques (t_phi, -t_theta,
// -t_psi); thrust acts along body +z in both (up).
// The seed's x2, x4, x6 are taken as the body rates p, q, r (its eq. 144
// sets Euler rates equal to body rates; MuJoCo integrates the exact
// quaternion kinematics, which is where the two plants part at large
// angles).
#ifndef PG_CONTROLLERS_FL_LQR_MUJOCO_QUAD_H_
#define PG_CONTROLLERS_FL_LQR_MUJOCO_QUAD_H_

#include <memory>
#include <string>

#include "controllers/fl_lqr/closed_loop.h"
#include "src/sim/controller.h"

namespace pg::fl_lqr {

// The seed-model coefficients this body's mass and inertia give
// (b = 1/J, c = inertia differences over J, k = 1/m, g = |gravity|).
SeedQuadParams CoefficientsOfBody(const mjModel* m, int body);

// The seed's state vector of free body `body` (its free joint first).
State SeedStateOf(const mjModel* m, const mjData* d, int body);
// Writes seed state x into the body's free joint (qpos, qvel).
void SetSeedState(const mjModel* m, mjData* d, int body, const State& x);

// A seed-state control law run as a MuJoCo controller at `period` s,
// writing the four actuators thrust, roll_torque, pitch_torque,
// yaw_torque of body `body_name`.
class SeedLawController : public Controller {
 public:
  SeedLawController(std::shared_ptr<ControlLaw> law, double period,
                    std::string body_name = "quad");
  std::string name() const override { return "seed_law"; }
  double period() const override { return period_; }
  void Bind(const mjModel* m) override;
  void Reset(const mjModel*, const mjData*) override { law_->Reset(); }
  void Compute(const mjModel* m, mjData* d) override;
  const Input& last_input() const { return last_; }

 private:
  std::shared_ptr<ControlLaw> law_;
  double period_;
  std::string body_name_;
  int body_ = -1;
  int act_[4] = {-1, -1, -1, -1};
  Input last_ = Input::Zero();
};

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_MUJOCO_QUAD_H_
