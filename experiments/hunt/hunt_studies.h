// The hunt's studies beyond its one run, each a family of full runs on the
// plant without video: the comparison grid (design x target motion x
// avoidance x downwash x start) and the planner's parameter sweeps
// (controllers/hunting/sweep_plot.h).
#ifndef PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_
#define PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/hunting/sweep_plot.h"
#include "experiments/hunt/hunt_world.h"

namespace pg::hunt_exp {

// One row of the comparison grid.
struct ComparisonRow {
  HuntSetup setup;
  hunt::HuntSummary summary;
};

// The grid {ring, cluster} x {design 1, 2, simultaneous} x {static,
// circle} x avoidance x downwash around `base`.
std::vector<ComparisonRow> RunComparison(const HuntSetup& base);
// Markdown table of the grid.
std::string ComparisonMarkdown(const std::vector<ComparisonRow>& rows);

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
