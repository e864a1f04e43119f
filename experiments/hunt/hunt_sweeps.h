// Parameter sweeps of the hunt (no video), each a family of full runs on
// the plant: design 2's gains (seed: "effect of increasing the alphas"),
// design 1's waypoint count (seed figure 16: 10, 20, 50) and its
// pure-pursuit look-ahead (seed figure 19: 5, 15, 30 cm).
#ifndef PG_EXPERIMENTS_HUNT_HUNT_SWEEPS_H_
#define PG_EXPERIMENTS_HUNT_HUNT_SWEEPS_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/hunt/hunt_setup.h"

namespace pg::hunt_exp {

// One member of a sweep: its label and the setup it flies.
struct SweepVariant {
  std::string label;
  HuntSetup setup;
};

// The three families, built from `base`.
std::vector<SweepVariant> AlphaVariants(const HuntSetup& base);
std::vector<SweepVariant> WaypointVariants(const HuntSetup& base);
std::vector<SweepVariant> LookaheadVariants(const HuntSetup& base);

// Flies every variant and writes `<name>_error.png` (mean vertex error over
// time, log scale) and `<name>_3d.png` (every hunter's path while hunting,
// one colour per variant, clipped at twice the start radius from the
// target) through `path_of`; returns per variant its label, encirclement
// time, final mean vertex error, whether a hunter flew off that far, and
// the hunters' mean path length within it [m].
nlohmann::json RunSweep(
    const std::string& name, const std::string& title,
    const std::vector<SweepVariant>& variants,
    const std::function<std::string(const std::string&)>& path_of);

}  // namespace pg::hunt_exp

#endif  // PG_EXPERIMENTS_HUNT_HUNT_SWEEPS_H_
