#include "controllers/hunting/sweep_plot.h"

#include <cmath>
#include <iterator>

#include "src/io/csv_log.h"

namespace pg::hunt {
namespace {

// distinct line colours for up to six variants
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                "#9467bd", "#ff7f0e", "#8c564b"};

// adds the length of path `h` [m] to `length` (segment by segment, so the
// sum over several paths is that of one running total)
void AddPathLength(const PlotSeries3& h, double& length) {
  for (size_t k = 1; k < h.x.size(); ++k) {
    length += std::hypot(h.x[k] - h.x[k - 1], h.y[k] - h.y[k - 1],
                         h.z[k] - h.z[k - 1]);
  }
}

std::string Colour(size_t v) { return kColours[v % std::size(kColours)]; }

}  // namespace

std::vector<PlannerVariant> AlphaSweep(double alpha) {
  std::vector<PlannerVariant> out;
  for (const double a : {0.03, alpha, 0.3}) {
    out.push_back(
        {"alpha1 = alpha2 = " + FormatDouble(a), [a](HuntPlannerConfig& c) {
           c.design = 2;
           c.alphas.alpha1 = a;
           c.alphas.alpha2 = a;
         }});
  }
  return out;
}

std::vector<PlannerVariant> WaypointSweep() {
  std::vector<PlannerVariant> out;
  for (const int n : {10, 20, 50}) {
    out.push_back({FormatDouble(n) + " waypoints", [n](HuntPlannerConfig& c) {
                     c.design = 1;
                     c.improvement = false;
                     c.waypoints = n;
                   }});
  }
  return out;
}

std::vector<PlannerVariant> LookaheadSweep() {
  std::vector<PlannerVariant> out;
  for (const double l : {0.05, 0.15, 0.30}) {
    out.push_back({"look-ahead " + FormatDouble(100 * l) + " cm",
                   [l](HuntPlannerConfig& c) {
                     c.design = 1;
                     c.improvement = false;
                     c.lookahead_m = l;
                   }});
  }
  return out;
}

SweepPlot::SweepPlot(std::string title)
    : err_{title, "t [s]", "mean vertex error [m]", {}},
      paths_{title, "x [m]", "y [m]", "z [m]", {}} {
  err_.logy = true;
}

void SweepPlot::Begin(const std::string& label, int hunters,
                      double clip_radius_m) {
  label_ = label;
  clip_ = clip_radius_m;
  flew_off_ = false;
  mean_ = {label, {}, {}, "lines", 1, Colour(results_.size())};
  hunter_.assign(hunters, {});
}

void SweepPlot::Sample(double t, const std::vector<double>& errors,
                       const HuntView& view) {
  double mean = 0;
  for (double x : errors) mean += x / static_cast<double>(errors.size());
  mean_.x.push_back(t);
  mean_.y.push_back(mean);
  // paths while hunting (NaN errors before), drawn while within the clip
  // radius of the target so a run that flies off does not shrink the
  // others to a dot
  if (std::isnan(mean)) return;
  const Eigen::Vector3d target = view.Position(view.hunters());
  for (size_t i = 0; i < hunter_.size(); ++i) {
    const Eigen::Vector3d p = view.Position(static_cast<int>(i));
    if ((p - target).norm() > clip_) {
      flew_off_ = true;
      continue;
    }
    hunter_[i].x.push_back(p.x());
    hunter_[i].y.push_back(p.y());
    hunter_[i].z.push_back(p.z());
  }
}

void SweepPlot::End(const HuntSummary& summary) {
  const std::string colour = Colour(results_.size());
  const std::string label = label_ + (flew_off_ ? " (flies off, clipped)" : "");
  double length = 0;
  for (size_t i = 0; i < hunter_.size(); ++i) {
    AddPathLength(hunter_[i], length);
    // one key entry per variant
    paths_.series.push_back({i == 0 ? label : "", hunter_[i].x, hunter_[i].y,
                             hunter_[i].z, "lines", 1, colour});
  }
  results_.push_back(
      {{"label", label_},
       {"encircle_time_s", summary.encircle_time_s},
       {"final_vertex_error_mean_m", summary.final_error_mean_m},
       {"flew_off", flew_off_},
       {"mean_path_length_m", length / static_cast<double>(hunter_.size())}});
  err_.series.push_back(std::move(mean_));
}

void SweepPlot::Save(
    const std::string& name,
    const std::function<std::string(const std::string&)>& path_of) const {
  SavePlot(err_, path_of("plots/" + name + "_error.png"));
  SavePlot3(paths_, path_of("plots/" + name + "_3d.png"));
}

}  // namespace pg::hunt
