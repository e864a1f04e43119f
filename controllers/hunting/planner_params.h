// The hunt planner's parameters (hunt_planner.h), declared once
// (src/io/param_binding.h): the solid and its orientation (hunt.*), the
// arena, designs 1 and 2, the spline, the avoidance and the simultaneous
// plan. An experiment on the planner includes the block on its
// configuration (ParamBinding::IncludeBase when it extends
// HuntPlannerConfig).
#ifndef CONTROLLERS_HUNTING_PLANNER_PARAMS_H_
#define CONTROLLERS_HUNTING_PLANNER_PARAMS_H_

#include "controllers/hunting/hunt_planner.h"
#include "src/io/param_binding.h"

namespace pg::hunt {

// Defaults from the HuntPlannerConfig handed to Declare. Old spellings
// (hunt.l, arena.z_min, avoid.distance, ...) are rejected naming the new.
ParamBinding<HuntPlannerConfig> PlannerParamBlock();

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_PLANNER_PARAMS_H_
