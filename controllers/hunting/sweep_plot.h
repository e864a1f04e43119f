// Parameter sweeps of the hunt planner, and a sweep drawn and scored
// variant by variant (SweepPlot): the
// mean vertex error over time (log scale) and every hunter's path while
// hunting (3D, one colour per variant, clipped where a hunter is farther
// than a radius from the target), and per variant its label, encirclement
// time, final mean vertex error, whether a hunter flew off, and the
// hunters' mean path length within the clip radius [m].
#ifndef CONTROLLERS_HUNTING_SWEEP_PLOT_H_
#define CONTROLLERS_HUNTING_SWEEP_PLOT_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/hunting/hunt_metrics.h"
#include "src/io/plot.h"

namespace pg::hunt {

// A member of a sweep of the planner's parameters: its label and what it
// changes in the configuration.
struct PlannerVariant {
  std::string label;
  std::function<void(HuntPlannerConfig&)> apply;
};
// design 2 with alpha1 = alpha2 = 0.03, `alpha` (the default) and 0.3 (the
// seed: "effect of increasing the alphas")
std::vector<PlannerVariant> AlphaSweep(double alpha);
// design 1 with 10, 20 and 50 arc waypoints (seed figure 16)
std::vector<PlannerVariant> WaypointSweep();
// design 1 with a 5, 15 and 30 cm pure-pursuit look-ahead (seed figure 19)
std::vector<PlannerVariant> LookaheadSweep();

class SweepPlot {
 public:
  explicit SweepPlot(std::string title);
  // starts a variant of `hunters` hunters; paths are clipped beyond
  // `clip_radius_m` from the target
  void Begin(const std::string& label, int hunters, double clip_radius_m);
  // at the metric rate, time t [s], `errors` the current vertex errors
  void Sample(double t, const std::vector<double>& errors,
              const HuntView& view);
  // ends the variant with its run's summary
  void End(const HuntSummary& summary);
  // the variants' results (a JSON array, in order)
  const nlohmann::json& results() const { return results_; }
  // plots/<name>_error.png and plots/<name>_3d.png through `path_of`
  void Save(
      const std::string& name,
      const std::function<std::string(const std::string&)>& path_of) const;

 private:
  PlotFigure err_;
  PlotFigure3 paths_;
  nlohmann::json results_ = nlohmann::json::array();
  // the variant under way
  std::string label_;
  double clip_ = 0.0;
  bool flew_off_ = false;
  PlotSeries mean_;
  std::vector<PlotSeries3> hunter_;
};

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_SWEEP_PLOT_H_
