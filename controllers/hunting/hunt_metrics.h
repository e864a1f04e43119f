// Metrics of one hunting run, accumulated from the true state (HuntView):
// time until every hunter is within the tolerance of its vertex for a hold
// window, per-hunter arrival times and their spread, final vertex errors,
// minimum pairwise distance and near misses, lowest hunter and reference,
// assignment switches, the smallest swap margin and drone-drone
// collisions. Times [s] from the start of
// hunting, distances [m]. Deterministic (no wall clock).
#ifndef CONTROLLERS_HUNTING_HUNT_METRICS_H_
#define CONTROLLERS_HUNTING_HUNT_METRICS_H_

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/hunting/encirclement.h"
#include "controllers/hunting/hunt_view.h"

namespace pg::hunt {

struct HuntSummary {
  // all within tolerance for a whole hold window (EncirclementMonitor)
  bool encircled = false;
  double encircle_time_s = NAN;  // start of that window, from hunting start
  double hold_s = 0.0;           // the window [s]
  bool broke_after = false;      // the formation broke after encircling
  bool formed_at_end = false;    // all within tolerance at the end
  double final_error_mean_m = NAN, final_error_max_m = NAN;
  double arrival_spread_s = NAN;   // max - min of the first arrival times
  std::vector<double> arrival_s;   // per hunter (NaN: never)
  double min_distance_m = NAN;     // any two drones, while hunting
  double min_hunter_z_m = NAN;     // lowest hunter, while hunting
  double min_reference_z_m = NAN;  // lowest reference sent to a hunter
  int worst_hunter = -1;           // largest final vertex error
  int switches = 0;                // assignment changes
  int hunter_changes = 0;          // hunters whose vertex changed, summed
  // smallest SwapMargin (assignment.h) of the assignment in use on the
  // true positions while hunting (-cos cost, dimensionless): how close
  // two hunters came to swapping places
  double min_swap_margin = NAN;
  // approaches of two drones closer than near_miss_m (an approach ends
  // once they are 0.05 m farther apart than that)
  int near_misses = 0;
  int collisions = 0;  // starts of drone-drone contacts
  double simulated_s = 0.0;
};

struct HuntMetricsConfig {
  int hunters = 4;
  double tolerance_m = 0.1;   // vertex tolerance of "encircled"
  double hold_s = 0.0;        // ... held this long
  double hunt_start_s = 0.0;  // simulated time hunting starts
  // two drones' centres closer than this count as a near miss [m]: two
  // Crazyflie spans (0.092 m each) plus 0.016 m
  double near_miss_m = 0.2;
};

class HuntMetrics {
 public:
  explicit HuntMetrics(const HuntMetricsConfig& config);
  // every physics step: the drone-drone contacts of the step
  void StepContacts(int contacts);
  // at the sample rate: errors against the current vertices (true
  // target) at simulated time t
  void Sample(const HuntView& view, double t);
  HuntSummary Summary(const HuntView& view) const;
  // current vertex errors [m] (NaN before hunting)
  const std::vector<double>& errors() const { return err_; }
  bool formed_now() const { return formed_now_; }
  // the encirclement is confirmed (held for the hold window)
  bool encircled() const { return monitor_.encircled(); }
  double current_min_distance() const { return cur_min_; }

 private:
  HuntMetricsConfig config_;
  std::vector<double> arrival_, err_;
  EncirclementMonitor monitor_;
  void SamplePairs(const HuntView& view);

  double min_dist_ = INFINITY, cur_min_ = NAN;
  double min_swap_ = INFINITY;
  std::vector<char> close_;  // pair (i, j) inside a near miss, i * (n+1) + j
  int near_misses_ = 0;
  double min_z_ = INFINITY, min_ref_z_ = INFINITY;
  bool formed_now_ = false, touching_ = false;
  int collisions_ = 0;
  double t_ = 0.0;
};

nlohmann::json SummaryJson(const HuntSummary& s);

// The summary's columns of a markdown comparison table: their header
// cells, and one row's cells ("-" for a missing time or error).
std::vector<std::string> SummaryHeader();
std::vector<std::string> SummaryCells(const HuntSummary& s);

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_HUNT_METRICS_H_
