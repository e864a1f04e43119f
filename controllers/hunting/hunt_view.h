// What the hunt's metrics, trajectory log, plots and video decorations
// read of a running hunt, whatever scene flies it: the planner, whether
// hunting has started, and the true positions (world frame [m]; drone
// i < hunters() is a hunter, i == hunters() the target).
#ifndef CONTROLLERS_HUNTING_HUNT_VIEW_H_
#define CONTROLLERS_HUNTING_HUNT_VIEW_H_

#include <Eigen/Dense>

#include "controllers/hunting/hunt_planner.h"

namespace pg::hunt {

class HuntView {
 public:
  virtual ~HuntView() = default;
  virtual int hunters() const = 0;
  virtual const HuntPlanner& planner() const = 0;
  // true once the planner has started (references and vertices exist)
  virtual bool hunting() const = 0;
  virtual Eigen::Vector3d Position(int i) const = 0;
};

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_HUNT_VIEW_H_
