// The trajectory of a hunt (HuntView): one CSV row per sample (every
// drone, references, assigned vertices, vertex errors; units in the column
// names), kept also for the plots (bounded: a BoundedTrace each, so memory
// is flat with run length): top x-y and side x-z views like seed figures
// 16/19/21, a 3D view, vertex errors and minimum distance.
#ifndef CONTROLLERS_HUNTING_HUNT_TRACE_H_
#define CONTROLLERS_HUNTING_HUNT_TRACE_H_

#include <functional>
#include <string>
#include <vector>

#include "controllers/hunting/hunt_metrics.h"
#include "src/io/trace.h"

namespace pg::hunt {

class HuntTrace {
 public:
  explicit HuntTrace(int hunters);
  // t_s, hunting, formed, min_dist_m, target_{x,y,z}_m, then per hunter
  // h<i>_{x,y,z}_m, h<i>_ref_{x,y,z}_m, h<i>_vertex (index),
  // h<i>_vertex_{x,y,z}_m, h<i>_err_m (NaN before hunting)
  std::vector<std::string> Columns() const;
  // one row at time t [s] from the current state, also kept for the plots
  void Row(const HuntView& view, const HuntMetrics& metrics, double t,
           std::vector<double>& row);
  // plots/top_view.png, side_view.png, trajectories_3d.png and
  // error_distance.png (at most 12 hunters drawn); `path_of` maps a file
  // name to its path
  void SavePlots(
      const HuntView& view,
      const std::function<std::string(const std::string&)>& path_of) const;

 private:
  int n_;
  BoundedTrace series_{2};            // t, min distance
  std::vector<BoundedTrace> drones_;  // per drone (target last): t x y z err
};

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_HUNT_TRACE_H_
