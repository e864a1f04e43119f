// The hunt's figure studies beyond its one run: the seed's figures that
// overlay several variants' traces in one plot (controllers/hunting/
// sweep_plot.h), each variant a full run on the plant without video. Grids
// of scalar results are sweep specs (experiments/hunt/sweeps/).
#ifndef PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_
#define PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/hunting/sweep_plot.h"
#include "experiments/hunt/hunt_world.h"

namespace pg::hunt_exp {

// Flies every variant of `base` (hunt::AlphaSweep, ...), writes
// plots/<name>_error.png and plots/<name>_3d.png through `path_of`
// (hunt::SweepPlot, paths clipped at twice the start radius) and returns
// the per-variant results.
nlohmann::json RunSweep(
    const std::string& name, const std::string& title, const HuntSetup& base,
    const std::vector<hunt::PlannerVariant>& variants,
    const std::function<std::string(const std::string&)>& path_of);

}  // namespace pg::hunt_exp

#endif  // PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_
