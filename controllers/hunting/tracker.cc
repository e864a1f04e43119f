#include "controllers/hunting/tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "src/linsys/attitude_chain.h"
#include "src/sim/error.h"

namespace pg::hunt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double WrapDeg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a <= 0.0) a += 360.0;
  return a - 180.0;
}

}  // namespace

double SeedThrustMap(double az_g, double min_pwm, double max_pwm) {
  const double az = std::clamp(az_g, -1.0, 1.0);
  return (az + 1.0) * (max_pwm - min_pwm) / 2.0 + min_pwm;
}

HunterTracker::HunterTracker(const TrackerParams& params) : params_(params) {
  if (!(params.dt > 0.0)) throw pg::Error("HunterTracker: dt must be > 0 s");
  if (!(params.max_thrust_pwm > params.min_thrust_pwm)) {
    throw pg::Error("HunterTracker: max_thrust_pwm must exceed min_thrust_pwm");
  }
  linsys::AttitudeChainParams cp;
  cp.dt = params.dt;
  cp.gravity = params.gravity;
  cp.q_diag = params.q_diag;
  cp.r_diag = params.r_diag;
  const linsys::AttitudeChain chain = linsys::ComputeAttitudeChain(cp);
  model_d_ = chain.six_state_d;
  a_ = chain.first_avg;
  k_ = params.discrete_gain ? chain.lqr_discrete.k : chain.lqr_continuous.k;
}

void HunterTracker::Reset() {
  z_int_ = 0.0;
  yaw_err_prev_ = 0.0;
  first_ = true;
}

Eigen::VectorXcd HunterTracker::ClosedLoopPoles() const {
  const Eigen::MatrixXd acl = model_d_.a - model_d_.b * k_;
  return acl.eigenvalues();
}

TrackerCommand HunterTracker::Update(const cf::State& st,
                                     const TrackerReference& ref) {
  const TrackerParams& pr = params_;
  const double g_deg = pr.gravity * kDeg;  // accel per degree of tilt
  // yaw-aligned frame: world vectors rotated by -yaw
  const double cy = std::cos(st.yaw_deg * kDeg),
               sy = std::sin(st.yaw_deg * kDeg);
  auto to_body = [&](double wx, double wy) {
    return Eigen::Vector2d(cy * wx + sy * wy, -sy * wx + cy * wy);
  };
  const Eigen::Vector2d e_p = to_body(st.position[0] - ref.state.p.x(),
                                      st.position[1] - ref.state.p.y());
  const Eigen::Vector2d e_v = to_body(st.velocity[0] - ref.state.v.x(),
                                      st.velocity[1] - ref.state.v.y());
  const Eigen::Vector2d a_ref = to_body(ref.state.a.x(), ref.state.a.y());
  // attitude giving the reference acceleration: x'' = g theta, y'' = -g phi
  const double phi_ref = -a_ref.y() / g_deg;
  const double theta_ref = a_ref.x() / g_deg;
  Eigen::VectorXd dx(6);
  dx << e_p.x(), e_p.y(), e_v.x(), e_v.y(), st.roll_deg - phi_ref,
      -st.pitch_deg - theta_ref;
  const Eigen::Vector2d u = Eigen::Vector2d(phi_ref, theta_ref) - k_ * dx;

  TrackerCommand out;
  out.roll_deg = std::clamp(u[0], -pr.rp_limit_deg, pr.rp_limit_deg);
  out.pitch_deg = std::clamp(-u[1], -pr.rp_limit_deg, pr.rp_limit_deg);

  // height PID in units of g, with the reference acceleration fed forward
  const double ez = ref.state.p.z() - st.position[2];
  const double evz = ref.state.v.z() - st.velocity[2];
  const double az_unsat = ref.state.a.z() / pr.gravity + pr.z_kp * ez +
                          pr.z_kd * evz + pr.z_ki * z_int_;
  // integrate only while the output is not saturated the same way
  if (!((az_unsat >= 1.0 && ez > 0) || (az_unsat <= -1.0 && ez < 0))) {
    z_int_ += ez * pr.dt;
    if (pr.z_ki > 0.0) {
      const double cap = pr.z_i_limit / pr.z_ki;
      z_int_ = std::clamp(z_int_, -cap, cap);
    }
  }
  out.az_g = std::clamp(az_unsat, -1.0, 1.0);
  double az = out.az_g;
  if (pr.tilt_compensation) {
    const double c =
        std::cos(st.roll_deg * kDeg) * std::cos(st.pitch_deg * kDeg);
    az = (az + 1.0) / std::max(c, 0.5) - 1.0;
  }
  out.thrust_pwm = SeedThrustMap(az, pr.min_thrust_pwm, pr.max_thrust_pwm);

  // yaw PD on the wrapped error
  const double e_yaw = WrapDeg(ref.yaw_deg - st.yaw_deg);
  const double de = first_ ? 0.0 : WrapDeg(e_yaw - yaw_err_prev_) / pr.dt;
  yaw_err_prev_ = e_yaw;
  first_ = false;
  out.yawrate_dps = std::clamp(pr.yaw_kp * e_yaw + pr.yaw_kd * de,
                               -pr.yawrate_limit_dps, pr.yawrate_limit_dps);
  return out;
}

}  // namespace pg::hunt
