// Seed 004's augmented LPV-PD controller: the gain-scheduled LPV design
// (lpv_synthesis.h) on q1..q3, the manufacturer's PD on q4..q6.
//
// Each tick (period h, 1 ms): x = [q1, q2, q3~, qd1, qd2, qd3~] from the
// joint sensors, theta(rho) from the seed's closed forms, phi = Us^T
// N(theta) clamped into the design box, u = K(phi) [x; x_a; x_S; r] with
// r = [r1, r2, r2 + r3]. The controller's own states are discretised
// exactly for a held input: torque filter x_a+ = e^(-h/tau) x_a +
// (1 - e^(-h/tau)) u (the torque applied is its mean over the tick) and
// W_S's state x_S+ = e^(-w h) x_S + (1 - e^(-w h))/w (r - y). At reset the
// filter holds the gravity torque and x_S the matching equilibrium, so a
// held reference starts without a jump.
#ifndef PG_CONTROLLERS_ARM_LPV_CONTROLLER_H_
#define PG_CONTROLLERS_ARM_LPV_CONTROLLER_H_

#include <memory>

#include "controllers/arm/joint_controller.h"
#include "controllers/arm/lpv_synthesis.h"
#include "controllers/arm/pd_controller.h"

namespace pg::arm {

struct LpvControllerOptions {
  double period = 0.001;     // s
  ManufacturerPdOptions pd;  // gains used on q4..q6
};

class LpvController : public JointController {
 public:
  LpvController(std::shared_ptr<const JointReference> reference,
                std::shared_ptr<const LpvDesign> design,
                LpvControllerOptions options = {});

  const LpvDesign& design() const { return *design_; }
  // the last scheduling point and reduced parameters
  const Vector5& last_rho() const { return rho_; }
  const Eigen::VectorXd& last_phi() const { return phi_; }
  // ticks at which phi left the design box (and was clamped)
  std::int64_t outside_box_ticks() const { return outside_; }

 protected:
  void OnBind(const mjModel* m) override;
  void OnReset(const mjModel* m, const JointState& x) override;
  ArmVector Torque(const JointState& x, const JointTarget& r) override;

 private:
  std::shared_ptr<const LpvDesign> design_;
  LpvControllerOptions options_;
  Eigen::Vector3d xa_ = Eigen::Vector3d::Zero(), xs_ = Eigen::Vector3d::Zero();
  Vector5 rho_ = Vector5::Zero();
  Eigen::VectorXd phi_;
  std::int64_t outside_ = 0;
};

// The design for the arm in m with default options (synthesis ~1 s).
std::shared_ptr<const LpvDesign> DesignForModel(const mjModel* m,
                                                const LpvDesignOptions& o = {});

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_CONTROLLER_H_
