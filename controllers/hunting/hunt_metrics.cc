#include "controllers/hunting/hunt_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controllers/hunting/assignment.h"

namespace pg::hunt {

HuntMetrics::HuntMetrics(const HuntMetricsConfig& config)
    : config_(config),
      arrival_(config.hunters, NAN),
      err_(config.hunters, NAN),
      monitor_(config.tolerance_m, config.hold_s),
      close_((config.hunters + 1) * (config.hunters + 1), 0) {}

void HuntMetrics::StepContacts(int contacts) {
  const bool now = contacts > 0;
  if (now && !touching_) ++collisions_;
  touching_ = now;
}

void HuntMetrics::Sample(const HuntView& view, double t) {
  t_ = t;
  const HuntPlanner& planner = view.planner();
  if (!view.hunting()) return;
  const int n = view.hunters();
  const Eigen::Vector3d target = view.Position(n);
  const std::vector<Eigen::Vector3d> vertices = planner.Vertices(target);
  const std::vector<int>& assign = planner.assignment();
  const double t_rel = t - config_.hunt_start_s;
  bool all = true;
  for (int i = 0; i < n; ++i) {
    err_[i] = (view.Position(i) - vertices[assign[i]]).norm();
    const bool in = err_[i] <= config_.tolerance_m;
    if (in && std::isnan(arrival_[i])) arrival_[i] = t_rel;
    all = all && in;
  }
  formed_now_ = all;
  monitor_.Update(t_rel, err_);
  std::vector<Eigen::Vector3d> q(n);
  for (int i = 0; i < n; ++i) {
    q[i] = view.Position(i);
    min_z_ = std::min(min_z_, q[i].z());
    min_ref_z_ = std::min(min_ref_z_, planner.references()[i].p.z());
  }
  min_swap_ =
      std::min(min_swap_, SwapMargin(AngleCost(q, vertices, target), assign));
  SamplePairs(view);
}

void HuntMetrics::SamplePairs(const HuntView& view) {
  const int n = view.hunters();
  cur_min_ = INFINITY;
  for (int i = 0; i <= n; ++i) {
    for (int j = i + 1; j <= n; ++j) {
      const double d = (view.Position(i) - view.Position(j)).norm();
      cur_min_ = std::min(cur_min_, d);
      char& close = close_[i * (n + 1) + j];
      if (!close && d < config_.near_miss_m) {
        close = 1;
        ++near_misses_;
      } else if (close && d > config_.near_miss_m + 0.05) {
        close = 0;
      }
    }
  }
  min_dist_ = std::min(min_dist_, cur_min_);
}

HuntSummary HuntMetrics::Summary(const HuntView& view) const {
  HuntSummary s;
  s.encircle_time_s = monitor_.encircle_time();
  s.encircled = monitor_.encircled();
  s.hold_s = monitor_.hold_s();
  s.broke_after = monitor_.broke_after();
  s.formed_at_end = formed_now_;
  s.arrival_s = arrival_;
  double lo = INFINITY, hi = -INFINITY, sum = 0, mx = 0;
  bool all_arrived = true;
  for (size_t i = 0; i < arrival_.size(); ++i) {
    all_arrived = all_arrived && !std::isnan(arrival_[i]);
    lo = std::min(lo, arrival_[i]);
    hi = std::max(hi, arrival_[i]);
    sum += err_[i];
    if (err_[i] > mx) s.worst_hunter = static_cast<int>(i);
    mx = std::max(mx, err_[i]);
  }
  if (all_arrived) s.arrival_spread_s = hi - lo;
  s.final_error_mean_m = sum / arrival_.size();
  s.final_error_max_m = mx;
  s.min_distance_m = std::isinf(min_dist_) ? NAN : min_dist_;
  s.min_hunter_z_m = std::isinf(min_z_) ? NAN : min_z_;
  s.min_reference_z_m = std::isinf(min_ref_z_) ? NAN : min_ref_z_;
  s.switches = view.planner().switches();
  s.hunter_changes = view.planner().hunter_changes();
  s.min_swap_margin = std::isinf(min_swap_) ? NAN : min_swap_;
  s.near_misses = near_misses_;
  s.collisions = collisions_;
  s.simulated_s = t_;
  return s;
}

nlohmann::json SummaryJson(const HuntSummary& s) {
  nlohmann::json j;
  j["encircled"] = s.encircled;
  j["encircle_time_s"] = s.encircle_time_s;
  j["encircle_hold_s"] = s.hold_s;
  j["broke_after_encircled"] = s.broke_after;
  j["formed_at_end"] = s.formed_at_end;
  j["final_vertex_error_mean_m"] = s.final_error_mean_m;
  j["final_vertex_error_max_m"] = s.final_error_max_m;
  j["arrival_spread_s"] = s.arrival_spread_s;
  j["arrival_s"] = s.arrival_s;
  j["min_pairwise_distance_m"] = s.min_distance_m;
  j["min_hunter_z_m"] = s.min_hunter_z_m;
  j["min_reference_z_m"] = s.min_reference_z_m;
  j["worst_hunter"] = s.worst_hunter;
  j["assignment_switches"] = s.switches;
  j["assignment_hunter_changes"] = s.hunter_changes;
  j["min_swap_margin"] = s.min_swap_margin;
  j["near_misses"] = s.near_misses;
  j["collisions"] = s.collisions;
  j["simulated_s"] = s.simulated_s;
  return j;
}

namespace {

std::string Fmt(double x, const char* f = "%.2f") {
  if (std::isnan(x)) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), f, x);
  return b;
}

}  // namespace

std::vector<std::string> SummaryHeader() {
  return {"encircled [s]",      "formed at end", "final err mean/max [m]",
          "arrival spread [s]", "min dist [m]",  "switches",
          "collisions"};
}

std::vector<std::string> SummaryCells(const HuntSummary& m) {
  return {Fmt(m.encircle_time_s),
          m.formed_at_end ? "yes" : "no",
          Fmt(m.final_error_mean_m, "%.3f") + " / " +
              Fmt(m.final_error_max_m, "%.3f"),
          Fmt(m.arrival_spread_s),
          Fmt(m.min_distance_m, "%.3f"),
          std::to_string(m.switches),
          std::to_string(m.collisions)};
}

}  // namespace pg::hunt
