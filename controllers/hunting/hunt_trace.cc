#include "controllers/hunting/hunt_trace.h"

#include <cmath>

#include "src/io/plot.h"

namespace pg::hunt {

using Vec = Eigen::Vector3d;
namespace {

std::string Name(int i, int n) {
  if (i >= n) return "target";
  std::string s = "h";
  s += std::to_string(i);
  return s;
}

}  // namespace

HuntTrace::HuntTrace(int hunters)
    : n_(hunters), drones_(hunters + 1, BoundedTrace(5)) {}

std::vector<std::string> HuntTrace::Columns() const {
  std::vector<std::string> c = {"t_s", "hunting", "formed", "min_dist_m"};
  for (const char* s : {"x_m", "y_m", "z_m"}) {
    c.push_back(std::string("target_") + s);
  }
  for (int i = 0; i < n_; ++i) {
    const std::string d = Name(i, n_) + "_";
    for (const char* s :
         {"x_m", "y_m", "z_m", "ref_x_m", "ref_y_m", "ref_z_m", "vertex",
          "vertex_x_m", "vertex_y_m", "vertex_z_m", "err_m"}) {
      c.push_back(d + s);
    }
  }
  return c;
}

void HuntTrace::Row(const HuntView& world, const HuntMetrics& metrics, double t,
                    std::vector<double>& row) {
  const HuntPlanner& planner = world.planner();
  const bool hunting = world.hunting();
  const Vec target = world.Position(n_);
  row = {t,
         hunting ? 1.0 : 0.0,
         metrics.formed_now() ? 1.0 : 0.0,
         hunting ? metrics.current_min_distance() : NAN,
         target.x(),
         target.y(),
         target.z()};
  const std::vector<Vec> vertices = planner.Vertices(target);
  for (int i = 0; i < n_; ++i) {
    const Vec p = world.Position(i);
    row.insert(row.end(), {p.x(), p.y(), p.z()});
    if (hunting) {
      const Vec& r = planner.references()[i].p;
      const int v = planner.assignment()[i];
      row.insert(row.end(),
                 {r.x(), r.y(), r.z(), static_cast<double>(v), vertices[v].x(),
                  vertices[v].y(), vertices[v].z(), metrics.errors()[i]});
    } else {
      row.insert(row.end(), 8, NAN);
    }
  }
  series_.Add({t, row[3]});
  for (int i = 0; i <= n_; ++i) {
    const Vec p = world.Position(i);
    drones_[i].Add(
        {t, p.x(), p.y(), p.z(), i < n_ ? metrics.errors()[i] : NAN});
  }
}

void HuntTrace::SavePlots(
    const HuntView& world,
    const std::function<std::string(const std::string&)>& path_of) const {
  PlotFigure top{"Top view (x-y)", "x [m]", "y [m]", {}, true};
  PlotFigure side{"Side view (x-z)", "x [m]", "z [m]", {}, true};
  PlotFigure err{"Vertex error", "t [s]", "[m]", {}};
  PlotFigure3 persp{"Trajectories (3D)", "x [m]", "y [m]", "z [m]", {}};
  const int shown = std::min(n_, 12);
  auto col = [this](int i, int c) -> const std::vector<double>& {
    return drones_[i].column(c);
  };
  for (int i = 0; i < shown; ++i) {
    top.series.push_back({Name(i, n_), col(i, 1), col(i, 2)});
    side.series.push_back({Name(i, n_), col(i, 1), col(i, 3)});
    persp.series.push_back({Name(i, n_), col(i, 1), col(i, 2), col(i, 3)});
    err.series.push_back({Name(i, n_), col(i, 0), col(i, 4)});
  }
  top.series.push_back({"target", col(n_, 1), col(n_, 2), "lines", 2, "black"});
  side.series.push_back(
      {"target", col(n_, 1), col(n_, 3), "lines", 2, "black"});
  persp.series.push_back(
      {"target", col(n_, 1), col(n_, 2), col(n_, 3), "lines", 2, "black"});
  // final vertices as points
  const std::vector<Vec> v = world.planner().Vertices(world.Position(n_));
  PlotSeries vx{"vertices", {}, {}, "points"}, vz{"vertices", {}, {}, "points"};
  PlotSeries3 v3{"vertices", {}, {}, {}, "points"};
  for (const Vec& p : v) {
    vx.x.push_back(p.x());
    vx.y.push_back(p.y());
    vz.x.push_back(p.x());
    vz.y.push_back(p.z());
    v3.x.push_back(p.x());
    v3.y.push_back(p.y());
    v3.z.push_back(p.z());
  }
  top.series.push_back(vx);
  side.series.push_back(vz);
  persp.series.push_back(v3);
  ::pg::SavePlot(top, path_of("plots/top_view.png"));
  ::pg::SavePlot(side, path_of("plots/side_view.png"));
  ::pg::SavePlot3(persp, path_of("plots/trajectories_3d.png"));
  ::pg::SavePlots({err,
                   {"Minimum pairwise distance",
                    "t [s]",
                    "[m]",
                    {{"min distance", series_.column(0), series_.column(1)}}}},
                  path_of("plots/error_distance.png"));
}

}  // namespace pg::hunt
