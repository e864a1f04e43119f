// Runs for seed 004's comparison of the joint controllers: its motion (the
// two predictions' targets, sigmoid references from 0.3 s, retargeted at
// 0.7 s, arrival at the 0.981 s mean flight time, speed-limit stretched),
// RMSE over [0.3 s, arrival] (docs/ARM.md), with the scheduling signals
// and joint paths recorded for the stability checks and plots.
#ifndef PG_CONTROLLERS_ARM_LPV_EVAL_H_
#define PG_CONTROLLERS_ARM_LPV_EVAL_H_

#include <functional>
#include <memory>
#include <vector>

#include "controllers/arm/joint_controller.h"
#include "controllers/arm/lpv_model.h"
#include "controllers/arm/tracking_metrics.h"
#include "src/sim/model.h"

namespace pg::arm {

using ControllerFactory = std::function<std::shared_ptr<JointController>(
    std::shared_ptr<const JointReference>)>;

struct MotionRecord {
  TrackingRmse rmse;         // q1..q6 against the reference, rad
  std::vector<double> t;     // s, every `record_every` steps
  std::vector<Vector5> rho;  // scheduling signals
  std::vector<ArmVector> q, r;
  std::int64_t saturated_ticks = 0;
  double t_end = 0;  // arrival of the (stretched) reference
};

// seed 004's targets (deg): (-90, 12.34, -65.81, 74.28) at 0.3 s,
// (-90, 19.68, -86.23, 73.43) at 0.7 s, from `start` (default the zero
// pose with q1 = -90 deg)
MotionRecord RunSeedMotion(ModelPtr model, const ControllerFactory& make,
                           int record_every = 10);
MotionRecord RunSeedMotionFrom(ModelPtr model, const ControllerFactory& make,
                               const ArmVector& start, int record_every = 10);

// a copy of m with the forearm (body link4 and beyond: wrist, flange,
// paddle) `mass_factor` times heavier (inertia scaled alike) and every
// arm joint's dry friction `friction_factor` times its MJCF value
ModelPtr PerturbedArm(const mjModel* m, double mass_factor,
                      double friction_factor);

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_EVAL_H_
