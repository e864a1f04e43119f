// The hunt's studies beyond its one run, each a family of full runs on the
// plant without video: the comparison grid (design x target motion x
// avoidance x downwash x start), design 2's gains (seed: "effect of
// increasing the alphas"), design 1's waypoint count (seed figure 16: 10,
// 20, 50) and its pure-pursuit look-ahead (seed figure 19: 5, 15, 30 cm).
#ifndef PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_
#define PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

// One member of a sweep: its label and the setup it flies.
struct SweepVariant {
  std::string label;
  HuntSetup setup;
};
std::vector<SweepVariant> AlphaVariants(const HuntSetup& base);
std::vector<SweepVariant> WaypointVariants(const HuntSetup& base);
std::vector<SweepVariant> LookaheadVariants(const HuntSetup& base);

// Flies every variant, writes plots/<name>_error.png and
// plots/<name>_3d.png through `path_of` (hunt::SweepPlot, paths clipped at
// twice the start radius) and returns the per-variant results.
nlohmann::json RunSweep(
    const std::string& name, const std::string& title,
    const std::vector<SweepVariant>& variants,
    const std::function<std::string(const std::string&)>& path_of);

}  // namespace pg::hunt_exp

#endif  // PG_EXPERIMENTS_HUNT_HUNT_STUDIES_H_
