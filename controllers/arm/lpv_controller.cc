#include "controllers/arm/lpv_controller.h"

#include <Eigen/Dense>
#include <cmath>

#include "src/sim/error.h"

namespace pg::arm {
namespace {

using Gain = Eigen::Matrix<double, 3, kAugStates>;

// the y-reference in p coordinates
Eigen::Vector3d PRef(const ArmVector& r) { return {r[0], r[1], r[1] + r[2]}; }

Eigen::Matrix<double, kAugStates, 1> Stack(const Vector6& p,
                                           const Eigen::Vector3d& xa,
                                           const Eigen::Vector3d& xs,
                                           const Eigen::Vector3d& r) {
  Eigen::Matrix<double, kAugStates, 1> xi;
  xi << p, xa, xs, r;
  return xi;
}

}  // namespace

LpvController::LpvController(std::shared_ptr<const JointReference> reference,
                             std::shared_ptr<const LpvDesign> design,
                             LpvControllerOptions options)
    : JointController("lpv", options.period, std::move(reference)),
      design_(std::move(design)),
      options_(std::move(options)) {
  if (!design_ || design_->k.empty()) throw Error(name() + ": needs a design");
}

void LpvController::OnBind(const mjModel* /*m*/) {}

void LpvController::OnReset(const mjModel* /*m*/, const JointState& x) {
  outside_ = 0;
  const LpvArmConstants& b = design_->constants;
  const Vector6 p = LpvState(x);
  // gravity in p coordinates, and the joint torques that give it
  const double gp2 = -b.g2 * std::sin(p[1]), gp3 = -b.g3 * std::sin(p[2]);
  xa_ = Eigen::Vector3d(0, gp2 + gp3, gp3);
  // x_S with u = K xi = x_a at r = y
  rho_ = p.tail<5>();
  phi_ = design_->ClampedPhi(AffineParameters(b, rho_));
  const Gain k = design_->Gain(phi_);
  const Eigen::Vector3d y = p.head<3>();
  const Eigen::Vector3d rest = xa_ - k.leftCols<6>() * p -
                               k.block<3, 3>(0, 6) * xa_ - k.rightCols<3>() * y;
  xs_ = k.block<3, 3>(0, 9).fullPivLu().solve(rest);
}

ArmVector LpvController::Torque(const JointState& x, const JointTarget& r) {
  const LpvDesign& d = *design_;
  const double h = period();
  const Vector6 p = LpvState(x);
  const Eigen::Vector3d rp = PRef(r.q);
  rho_ = p.tail<5>();
  const Theta th = AffineParameters(d.constants, rho_);
  const Eigen::VectorXd raw = d.pca.Phi(th);
  phi_ = raw.cwiseMax(d.pca.phi_min).cwiseMin(d.pca.phi_max);
  if (phi_ != raw) ++outside_;
  const Eigen::Vector3d u = d.Gain(phi_) * Stack(p, xa_, xs_, rp);
  // exact filter over the tick with u held, and its mean (the torque)
  const double tau = d.options.actuator_tau, ea = std::exp(-h / tau);
  const Eigen::Vector3d mean = u + (xa_ - u) * (tau / h) * (1 - ea);
  xa_ = ea * xa_ + (1 - ea) * u;
  const ArmModel& a = arm();
  xa_ = xa_.cwiseMax(-a.tau_max.head<3>()).cwiseMin(a.tau_max.head<3>());
  for (int i = 0; i < 3; ++i) {
    const double w = d.options.weights.omega_s[i], es = std::exp(-w * h);
    xs_[i] = es * xs_[i] + (1 - es) / w * (rp[i] - p[i]);
  }
  ArmVector t;
  t.head<3>() = mean;
  for (int i = 3; i < kNumJoints; ++i) {
    t[i] = a.tau_max[i] * (options_.pd.kp[i] * (r.q[i] - x.q[i]) +
                           options_.pd.kd[i] * (r.qd[i] - x.qd[i]));
  }
  return t;
}

std::shared_ptr<const LpvDesign> DesignForModel(const mjModel* m,
                                                const LpvDesignOptions& o) {
  return std::make_shared<const LpvDesign>(
      SynthesizePolytopic(IdentifyLpvConstants(m, Eigen::Vector3d::Zero()), o));
}

}  // namespace pg::arm
