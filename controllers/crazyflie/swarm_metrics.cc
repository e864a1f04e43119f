#include "controllers/crazyflie/swarm_metrics.h"

#include <algorithm>
#include <cmath>

#include "src/io/plot.h"

namespace pg::cf {

SwarmMetrics::SwarmMetrics(const Swarm& swarm, ReferenceFn reference,
                           double airborne_after_s)
    : swarm_(swarm),
      reference_(std::move(reference)),
      airborne_after_s_(airborne_after_s),
      min_sep_(INFINITY),
      drones_(swarm.n(), BoundedTrace(4)) {}

std::vector<std::string> SwarmMetrics::Columns() const {
  std::vector<std::string> c = {"t_s"};
  for (int i = 0; i < swarm_.n(); ++i) {
    const std::string d = DroneName(i) + "_";
    for (const char* s : {"x_m", "y_m", "z_m", "ref_x_m", "ref_y_m", "ref_z_m",
                          "roll_deg", "pitch_deg"}) {
      c.push_back(d + s);
    }
  }
  return c;
}

void SwarmMetrics::Contacts() {
  const bool now = swarm_.DroneContacts() > 0;
  collisions_ += now && !touching_;
  touching_ = now;
}

void SwarmMetrics::Sample(std::vector<double>& row) {
  const int n = swarm_.n();
  const double t = swarm_.sim().time();
  row.push_back(swarm_.sim().step_time());
  double step_err = 0;
  int step_n = 0;
  std::vector<Vec3> pos(n);
  for (int i = 0; i < n; ++i) {
    pos[i] = swarm_.Position(i);
    const Vec3 ref = reference_(i, t);
    const auto rp = swarm_.RollPitch(i);
    row.insert(row.end(), {pos[i][0], pos[i][1], pos[i][2], ref[0], ref[1],
                           ref[2], rp[0], rp[1]});
    if (!std::isnan(ref[0])) {
      const double e2 = std::pow(pos[i][0] - ref[0], 2) +
                        std::pow(pos[i][1] - ref[1], 2) +
                        std::pow(pos[i][2] - ref[2], 2);
      sq_err_ += e2;
      step_err += e2;
      ++step_n;
      ++err_samples_;
    }
    max_tilt_ = std::max({max_tilt_, std::abs(rp[0]), std::abs(rp[1])});
    drones_[i].Add({t, pos[i][0], pos[i][1], pos[i][2]});
  }
  double sep = INFINITY;
  if (t > airborne_after_s_) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        sep = std::min(sep,
                       std::hypot(pos[i][0] - pos[j][0], pos[i][1] - pos[j][1],
                                  pos[i][2] - pos[j][2]));
      }
    }
    min_sep_ = std::min(min_sep_, sep);
  }
  series_.Add({t, sep, step_n ? std::sqrt(step_err / step_n) : NAN});
}

void SwarmMetrics::Put(nlohmann::json& metrics) const {
  metrics["tracking_rmse_m"] =
      err_samples_ ? std::sqrt(sq_err_ / err_samples_) : NAN;
  metrics["max_tilt_deg"] = max_tilt_;
  metrics["min_separation_m"] = std::isinf(min_sep_) ? NAN : min_sep_;
  metrics["collisions"] = collisions_;
}

void SwarmMetrics::SavePlots(
    const std::function<std::string(const std::string&)>& path_of) const {
  PlotFigure top{"Top view", "x [m]", "y [m]", {}, true};
  PlotFigure height{"Height", "t [s]", "z [m]", {}};
  for (int i = 0; i < std::min(swarm_.n(), 16); ++i) {
    const BoundedTrace& d = drones_[i];
    top.series.push_back({DroneName(i), d.column(1), d.column(2)});
    height.series.push_back({DroneName(i), d.column(0), d.column(3)});
  }
  SavePlot(top, path_of("plots/top_view.png"));
  ::pg::SavePlots({height,
                   {"Tracking error (formation phase, RMS over drones)",
                    "t [s]",
                    "[m]",
                    {{"RMS error", series_.column(0), series_.column(2)}}},
                   {"Minimum pairwise separation",
                    "t [s]",
                    "[m]",
                    {{"min distance", series_.column(0), series_.column(1)}}}},
                  path_of("plots/height_error_separation.png"));
}

}  // namespace pg::cf
