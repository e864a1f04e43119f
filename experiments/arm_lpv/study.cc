#include "experiments/arm_lpv/study.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "controllers/arm/lpv_checks.h"
#include "src/io/csv_log.h"
#include "src/io/plot.h"
#include "src/io/provenance.h"
#include "src/sim/error.h"

namespace pg::arm_lpv {
namespace {

using arm::Theta;
constexpr double kDeg = std::numbers::pi / 180.0;

// largest and mean relative error of [A B] from theta_hat over the data
std::pair<double, double> ModelError(const arm::PcaMapping& p,
                                     const Eigen::MatrixXd& data) {
  double worst = 0, sum = 0;
  for (int c = 0; c < data.cols(); ++c) {
    const Theta th = data.col(c);
    const Theta hat = p.ThetaHat(p.Phi(th));
    const double num = (arm::StateMatrix(hat) - arm::StateMatrix(th)).norm() +
                       (arm::InputMatrix(hat) - arm::InputMatrix(th)).norm();
    const double den =
        arm::StateMatrix(th).norm() + arm::InputMatrix(th).norm();
    worst = std::max(worst, num / den);
    sum += num / den;
  }
  return {worst, sum / data.cols()};
}

}  // namespace

void StudyComponents(const arm::LpvArmConstants& b,
                     const arm::LpvDesignOptions& o, RunFolder& folder,
                     nlohmann::json& metrics) {
  const Eigen::MatrixXd data =
      arm::ThetaData(b, arm::SchedulingBounds::Seed(), o.grid_per_axis);
  const arm::PcaMapping all = arm::BuildPca(data, 16);
  CsvLog sv(folder.Path("singular_values.csv"), {"i", "sigma"});
  for (int i = 0; i < 16; ++i) sv.Log({i + 1.0, all.singular_values[i]});
  sv.Close();
  std::ostringstream md;
  md << "| polytope | components | vertices | accuracy (sum sigma) | "
        "variance kept | [A B] error max / mean | gamma | SDPA status | "
        "iterations | time s | LMIs verified |\n| --- | --- | --- | --- | "
        "--- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto poly : {arm::LpvDesignOptions::Polytope::kBox,
                          arm::LpvDesignOptions::Polytope::kDataHull}) {
    const bool hull = poly == arm::LpvDesignOptions::Polytope::kDataHull;
    for (int k = 1; k <= 4; ++k) {
      const arm::PcaMapping p = arm::BuildPca(data, k);
      const auto [worst, mean] = ModelError(p, data);
      nlohmann::json j{{"polytope", hull ? "data_hull" : "box"},
                       {"components", k},
                       {"accuracy", p.accuracy()},
                       {"variance_kept", p.variance_kept()},
                       {"model_error_max", worst},
                       {"model_error_mean", mean}};
      std::string gamma = "-", status, iters = "-", secs = "-", ok = "no",
                  verts = "-";
      arm::LpvDesignOptions ok_o = o;
      ok_o.polytope = poly;
      try {
        const arm::LpvDesign d = arm::SynthesizeOnBox(b, ok_o, p);
        j["gamma"] = d.gamma;
        j["vertices"] = d.vertices;
        j["solve_s"] = d.solve.seconds;
        gamma = FormatReadable(d.gamma, 4);
        status = d.solve.status;
        iters = std::to_string(d.solve.iterations);
        secs = FormatReadable(d.solve.seconds, 3);
        verts = std::to_string(d.vertices);
        ok = "yes";
      } catch (const Error& e) {
        status = e.what();
      }
      while (!status.empty() && status.back() == ' ') status.pop_back();
      j["solver_status"] = status;
      metrics["pca"].push_back(j);
      md << "| " << (hull ? "data hull" : "box") << " | " << k << " | " << verts
         << " | " << FormatReadable(p.accuracy(), 3) << " | "
         << FormatReadable(p.variance_kept(), 3) << " | "
         << FormatReadable(worst, 3) << " / " << FormatReadable(mean, 3)
         << " | " << gamma << " | " << status << " | " << iters << " | " << secs
         << " | " << ok << " |\n";
    }
  }
  folder.WriteText("lmi_report.md", md.str());
  PlotSeries s{"sigma_i of the normalised data matrix", {}, {}, "linespoints"};
  for (int i = 0; i < 10; ++i) {
    s.x.push_back(i + 1);
    s.y.push_back(all.singular_values[i]);
  }
  SavePlot({"PCA of theta over the scheduling set (seed fig. 5)",
            "i",
            "sigma_i",
            {s}},
           folder.Path("plots/pca_singular_values.png"));
}

void CheckDesign(const arm::LpvDesign& d, int grid_per_axis,
                 const std::vector<arm::MotionRecord>& runs, RunFolder& folder,
                 nlohmann::json& metrics) {
  nlohmann::json& c = metrics["checks"];
  double re = -1e300, mod = 0, lyap = -1e300, re_hat = -1e300;
  const auto grid =
      arm::SchedulingGrid(arm::SchedulingBounds::Seed(), grid_per_axis);
  for (const auto& rho : grid) {
    const Theta th = arm::AffineParameters(d.constants, rho);
    const arm::FrozenPoles p = arm::ClosedLoopPoles(d, th);
    re = std::max(re, p.max_real);
    mod = std::max(mod, p.max_abs);
    lyap = std::max(lyap, arm::LyapunovRate(d, th));
    const Theta hat = d.pca.ThetaHat(d.ClampedPhi(th));
    re_hat = std::max(re_hat, arm::ClosedLoopPoles(d, hat).max_real);
  }
  c["grid_points"] = grid.size();
  c["grid_max_real_pole"] = re;
  c["grid_max_pole_modulus"] = mod;
  c["grid_max_lyapunov_rate"] = lyap;
  c["grid_reduced_max_real_pole"] = re_hat;
  double tre = -1e300, tly = -1e300;
  int points = 0;
  for (const auto& r : runs) {
    for (const auto& rho : r.rho) {
      const Theta th = arm::AffineParameters(d.constants, rho);
      tre = std::max(tre, arm::ClosedLoopPoles(d, th).max_real);
      tly = std::max(tly, arm::LyapunovRate(d, th));
      ++points;
    }
  }
  c["trajectory_points"] = points;
  c["trajectory_max_real_pole"] = tre;
  c["trajectory_max_lyapunov_rate"] = tly;
  // frozen L2 gain: the reduced model at data points (a 3^5 grid, a subset
  // of the design's data grid for odd grids: guaranteed below gamma) and
  // the full model at the same points
  const auto w = arm::LogFrequencies(0.01, 1e4, 80);
  std::vector<PlotSeries> series;
  double peak_vertex = 0, peak_full = 0;
  int shown = 0;
  for (const auto& rho :
       arm::SchedulingGrid(arm::SchedulingBounds::Seed(), 3)) {
    const Theta th = arm::AffineParameters(d.constants, rho);
    const auto s = arm::SigmaMax(d, d.pca.ThetaHat(d.ClampedPhi(th)), w);
    for (double x : s) peak_vertex = std::max(peak_vertex, x);
    const auto f = arm::SigmaMax(d, th, w);
    for (double x : f) peak_full = std::max(peak_full, x);
    if (shown++ % 60 == 0) {
      series.push_back({"reduced, grid point " + std::to_string(shown), w, s});
    }
  }
  const auto s0 = arm::SigmaMax(
      d, arm::AffineParameters(d.constants, arm::Vector5::Zero()), w);
  series.push_back({"full model, rho = 0", w, s0, "lines", 2, "black"});
  series.push_back({"gamma",
                    {w.front(), w.back()},
                    {d.gamma, d.gamma},
                    "lines",
                    3,
                    "#c00000"});
  c["gamma"] = d.gamma;
  c["l2_gain_reduced_grid"] = peak_vertex;
  c["l2_gain_full_grid"] = peak_full;
  PlotFigure f{"sigma_max of T_wz (frozen parameters)", "omega [rad/s]",
               "sigma_max", series};
  f.logx = f.logy = true;
  SavePlot(f, folder.Path("plots/singular_values.png"));
}

void ReportTracking(const std::vector<TrackingRow>& rows,
                    const arm::LpvDesign& d, RunFolder& folder,
                    nlohmann::json& metrics) {
  std::vector<std::pair<std::string, arm::TrackingRmse>> table;
  for (const auto& r : rows) {
    table.push_back({r.name, r.run.rmse});
    const arm::ArmVector e = r.run.rmse.PerJoint() / kDeg;
    metrics["tracking"][r.name] = {
        {"rmse_deg", {e[0], e[1], e[2]}},
        {"combined_deg", r.run.rmse.Combined(3) / kDeg},
        {"saturated_ticks", r.run.saturated_ticks}};
  }
  std::string md = arm::FormatRmseTable(table);
  md +=
      "| seed PD (its robot) | 0.741 | 0.682 | 1.857 | 2.112 |\n"
      "| seed LPV (its robot) | 0.419 | 0.311 | 1.316 | 1.416 |\n";
  folder.WriteText("tracking.md", md);
  // tracking of q2, q3 and the LPV run's scheduling signals
  std::vector<PlotSeries> q2, q3, sched_a, sched_r, phis;
  const arm::MotionRecord* found = nullptr;
  for (const auto& r : rows)
    if (r.name == "LPV") found = &r.run;
  if (!found) throw Error("arm_lpv: no LPV row");
  const auto& lpv = *found;
  for (const auto& r : rows) {
    PlotSeries a{r.name, r.run.t, {}}, b{r.name, r.run.t, {}};
    for (const auto& q : r.run.q) {
      a.y.push_back(q[1] / kDeg);
      b.y.push_back(q[2] / kDeg);
    }
    q2.push_back(a);
    q3.push_back(b);
  }
  PlotSeries r2{"reference", lpv.t, {}, "lines", 2, "black"}, r3 = r2;
  for (const auto& r : lpv.r) {
    r2.y.push_back(r[1] / kDeg);
    r3.y.push_back(r[2] / kDeg);
  }
  q2.push_back(r2);
  q3.push_back(r3);
  const char* names[] = {"q2", "q3~", "qd1", "qd2", "qd3~"};
  for (int i = 0; i < 5; ++i) {
    PlotSeries s{names[i], lpv.t, {}};
    for (const auto& rho : lpv.rho) s.y.push_back(rho[i] / kDeg);
    (i < 2 ? sched_a : sched_r).push_back(s);
  }
  for (int j = 0; j < d.pca.components(); ++j) {
    PlotSeries s{"phi_" + std::to_string(j + 1), lpv.t, {}};
    for (const auto& rho : lpv.rho)
      s.y.push_back(d.pca.Phi(arm::AffineParameters(d.constants, rho))[j]);
    phis.push_back(s);
  }
  SavePlots({{"q2 on the seed's motion", "t [s]", "q2 [deg]", q2},
             {"q3 on the seed's motion", "t [s]", "q3 [deg]", q3}},
            folder.Path("plots/tracking.png"));
  SavePlots({{"scheduling angles (LPV run)", "t [s]", "[deg]", sched_a},
             {"scheduling rates", "t [s]", "[deg/s]", sched_r},
             {"reduced parameters phi", "t [s]", "phi", phis}},
            folder.Path("plots/scheduling.png"));
}

}  // namespace pg::arm_lpv
