// A parameter sweep of the hunt drawn and scored, variant by variant: the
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
