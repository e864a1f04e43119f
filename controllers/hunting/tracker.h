// Trajectory controller of one hunter (seed 000): LQR on the 6-state model
// with the first-order attitude approximation for x and y, a PID for
// height, a PD for yaw and the seed's linear acceleration-to-thrust map.
// Output: the firmware's attitude set-point (cflib send_setpoint).
//
// Frames and units: world frame (x, y horizontal, z up) [m], [m/s],
// [m/s^2]; attitude in degrees with the firmware's signs (roll positive =
// right side down, pitch positive = nose up, the legacy sign; yaw positive
// counter-clockwise from above); yaw rate [deg/s]; thrust [PWM counts].
// The seed's model x'' = g theta, y'' = -g phi uses the right-handed pitch
// theta (nose down positive), so theta = -pitch_deg.
#ifndef CONTROLLERS_HUNTING_TRACKER_H_
#define CONTROLLERS_HUNTING_TRACKER_H_

#include <Eigen/Dense>

#include "controllers/crazyflie/cascade.h"
#include "controllers/hunting/spline.h"
#include "src/linsys/state_space.h"

namespace pg::hunt {

struct TrackerParams {
  double dt = 0.01;  // control period [s] (ZOH of the model, the seed's 0.01)
  // gain: dlqr on the ZOH model (true) or the seed's printed continuous
  // lqr gain applied in discrete time (false)
  bool discrete_gain = true;
  // LQR weights on (x, y, vx, vy, phi, theta) and (u_phi, u_theta): seed's
  Eigen::VectorXd q_diag =
      (Eigen::VectorXd(6) << 1, 1, 1, 1, 0.01, 0.01).finished();
  Eigen::VectorXd r_diag = Eigen::Vector2d(0.01, 0.01);
  double gravity = 9.81;       // [m/s^2]
  double rp_limit_deg = 20.0;  // roll/pitch command clamp [deg]
  // height PID: output a_z in units of g (dimensionless), clamped to [-1, 1]
  double z_kp = 0.4;       // [1/m]
  double z_ki = 0.1;       // [1/(m s)]
  double z_kd = 0.35;      // [s/m]
  double z_i_limit = 0.5;  // |ki * integral| cap (units of g)
  // seed: thrust = (a_z + 1) (max - min) / 2 + min; a_z = 0 gives the middle
  double min_thrust_pwm = 10000.0;
  double max_thrust_pwm = 60000.0;
  // divide a_z + 1 by cos(roll) cos(pitch) (not in the seed)
  bool tilt_compensation = false;
  // yaw PD on the wrapped error -> yaw-rate command [deg/s]
  double yaw_kp = 2.0;  // [1/s]
  double yaw_kd = 0.1;  // [-]
  double yawrate_limit_dps = 90.0;
};

// Reference of one hunter: position, velocity, acceleration (e.g. from the
// spline, WaypointReference) and yaw [deg].
struct TrackerReference {
  Reference state;
  double yaw_deg = 0.0;
};

// Firmware set-point: send_setpoint(roll_deg, pitch_deg, yawrate_dps,
// thrust_pwm).
struct TrackerCommand {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;  // legacy sign (positive = nose up)
  double yawrate_dps = 0.0;
  double thrust_pwm = 0.0;
  double az_g = 0.0;  // height PID output before the thrust map [g]
};

// The seed's thrust map, a_z clamped to [-1, 1].
double SeedThrustMap(double az_g, double min_pwm, double max_pwm);

class HunterTracker {
 public:
  // Builds the model with src/linsys (ComputeAttitudeChain at params.dt) and
  // the gain. Throws pg::Error for dt <= 0 or min >= max thrust.
  explicit HunterTracker(const TrackerParams& params = {});

  // One control step from the estimate (firmware state, legacy pitch).
  // Horizontal: u = u_ref - K (x - x_ref) in the yaw-aligned frame, where
  // x_ref holds the reference position and velocity and the attitude that
  // gives the reference acceleration, u_ref that attitude (steady state of
  // the first-order model).
  TrackerCommand Update(const cf::State& state, const TrackerReference& ref);
  void Reset();

  // 2 x 6 gain, u = -K x (MATLAB convention; the seed's K_lqr = -K)
  const Eigen::MatrixXd& gain() const { return k_; }
  // the ZOH 6-state model the gain was designed on (dt = params.dt)
  const linsys::StateSpace& model() const { return model_d_; }
  // eig(Ad - Bd K)
  Eigen::VectorXcd ClosedLoopPoles() const;
  // first-order attitude coefficient (phi' = -a phi + a u) [1/s]
  double attitude_rate() const { return a_; }
  const TrackerParams& params() const { return params_; }

 private:
  TrackerParams params_;
  linsys::StateSpace model_d_;
  Eigen::MatrixXd k_;
  double a_ = 0.0;
  double z_int_ = 0.0;  // integral of the height error [m s]
  double yaw_err_prev_ = 0.0;
  bool first_ = true;
};

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_TRACKER_H_
