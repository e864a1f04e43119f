#include "experiments/pingpong/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "src/io/csv_log.h"
#include "src/io/plot.h"

namespace pg {
namespace {

// "q<i>"; a helper rather than "q" + std::to_string(i), which trips a
// false -Wrestrict in GCC 12's std::string (GCC bug 105329)
std::string JointLabel(int i) {
  std::string s(1, 'q');
  s.append(std::to_string(i));
  return s;
}

constexpr double kRad2Deg = 180.0 / std::numbers::pi;

double Mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  }
  return n ? s / n : NAN;
}

double Max(const std::vector<double>& v) {
  double m = NAN;
  for (double x : v) {
    if (std::isfinite(x) && !(x <= m)) m = x;
  }
  return m;
}

// 95th percentile (nearest rank) of the finite values
double P95(const std::vector<double>& v) {
  std::vector<double> f;
  for (double x : v) {
    if (std::isfinite(x)) f.push_back(x);
  }
  if (f.empty()) return NAN;
  std::sort(f.begin(), f.end());
  const size_t k = static_cast<size_t>(std::ceil(0.95 * f.size())) - 1;
  return f[k];
}

// a flight the predictions can be judged on: it crosses the arm's plane
// without touching the table first
bool Judged(const ThrowResult& r) {
  return r.crosses && r.kind != ThrowClass::kBounced;
}

const BallPrediction* PlanPrediction(const ThrowResult& r, size_t i,
                                     bool seed) {
  if (i >= r.planning.size()) return nullptr;
  return seed ? &r.planning[i].seed : &r.planning[i].fit;
}

// throws.csv: the columns and one throw's row
std::vector<std::string> ThrowColumns() {
  return {"throw",
          "vx0_mps",
          "vz0_mps",
          "spin_y_radps",
          "cross_t_s",
          "cross_z_m",
          "err_fit_t1_m",
          "err_fit_t2_m",
          "err_seed_t1_m",
          "err_seed_t2_m",
          "detection_rate",
          "hit",
          "hit_t_s",
          "contact_offset_m",
          "distance_at_predicted_m",
          "rmse_combined_deg",
          "out_vx_mps",
          "out_vz_mps",
          "lands_on_table",
          "landing_x_m",
          "ik_error_m",
          "late",
          "class",
          "reach_error_m",
          "vy0_mps",
          "spin_z_radps",
          "cross_y_m",
          "true_cd",
          "true_cl",
          "fit_cd_t2",
          "err_fit_t1_y_m",
          "err_fit_t2_y_m"};
}

std::vector<double> ThrowRow(const ThrowResult& r) {
  auto err = [&](size_t i, bool seed) {
    const BallPrediction* p = PlanPrediction(r, i, seed);
    return p ? ErrorOf(r, *p).position : NAN;
  };
  auto err_y = [&](size_t i) {
    const BallPrediction* p = PlanPrediction(r, i, false);
    return p && p->ok && r.crosses ? p->pos[1] - r.truth_cross.pos[1] : NAN;
  };
  return {double(r.spec.index),
          r.spec.start.vel[0],
          r.spec.start.vel[2],
          r.spec.spin[1],
          r.truth_cross.t,
          r.truth_cross.pos[2],
          err(0, false),
          err(1, false),
          err(0, true),
          err(1, true),
          r.frames_in_view ? double(r.detections) / r.frames_in_view : NAN,
          r.hit ? 1.0 : 0.0,
          r.hit_time,
          r.contact_offset,
          r.distance_at_predicted,
          r.rmse.Combined(3) * kRad2Deg,
          r.out_vel[0],
          r.out_vel[2],
          r.lands_on_table ? 1.0 : 0.0,
          r.landing[0],
          r.planning.empty() ? NAN : r.planning.back().plan.ik.position_error,
          r.planning.empty() ? NAN : double(r.planning.back().plan.stretched),
          double(static_cast<int>(r.kind)),
          r.reach_error,
          r.spec.start.vel[1],
          r.spec.spin[2],
          r.truth_cross.pos[1],
          r.spec.aero.drag_coefficient,
          r.spec.aero.lift_coefficient,
          r.planning.size() > 1 ? r.planning[1].fit_drag : NAN,
          err_y(0),
          err_y(1)};
}

}  // namespace

PredictionError ErrorOf(const ThrowResult& r, const BallPrediction& p) {
  PredictionError e;
  if (!r.crosses || !p.ok) return e;
  const auto& c = r.truth_cross;
  e.position =
      std::hypot(p.pos[0] - c.pos[0], p.pos[1] - c.pos[1], p.pos[2] - c.pos[2]);
  e.time = p.t - c.t;
  return e;
}

std::vector<std::string> FrameColumns() {
  return {"throw",    "t_s",      "ball_x_m", "ball_y_m", "ball_z_m", "in_view",
          "found",    "u_px",     "v_px",     "det_x_m",  "det_y_m",  "det_z_m",
          "win_x_px", "win_y_px", "win_w_px", "win_h_px", "windowed", "pred_ok",
          "pred_t_s", "pred_x_m", "pred_y_m", "pred_z_m"};
}

void FrameRow(int throw_index, const FrameRecord& f, std::vector<double>& row) {
  const BallPrediction& p = f.prediction;
  row = {double(throw_index),
         f.t,
         f.truth[0],
         f.truth[1],
         f.truth[2],
         f.in_view ? 1.0 : 0.0,
         f.found ? 1.0 : 0.0,
         f.px.x,
         f.px.y,
         f.world[0],
         f.world[1],
         f.world[2],
         double(f.window.x),
         double(f.window.y),
         double(f.window.width),
         double(f.window.height),
         f.windowed ? 1.0 : 0.0,
         p.ok ? 1.0 : 0.0,
         p.t,
         p.pos[0],
         p.pos[1],
         p.pos[2]};
}

std::vector<std::string> ArmColumns() {
  std::vector<std::string> cols = {"throw", "t_s"};
  for (int i = 1; i <= arm::kNumJoints; ++i) {
    cols.push_back(JointLabel(i) + "_ref_rad");
    cols.push_back(JointLabel(i) + "_rad");
  }
  for (const char* c : {"paddle_x_m", "paddle_y_m", "paddle_z_m", "ball_x_m",
                        "ball_y_m", "ball_z_m"}) {
    cols.push_back(c);
  }
  return cols;
}

void ArmRow(int throw_index, const ArmRecord& a, std::vector<double>& row) {
  row = {double(throw_index), a.t};
  for (int i = 0; i < arm::kNumJoints; ++i) {
    row.push_back(a.q_ref[i]);
    row.push_back(a.q[i]);
  }
  row.insert(row.end(), {a.paddle[0], a.paddle[1], a.paddle[2], a.ball[0],
                         a.ball[1], a.ball[2]});
}

void WriteThrowsCsv(const std::string& path,
                    const std::vector<ThrowResult>& rs) {
  CsvLog log(path, ThrowColumns());
  for (const auto& r : rs) log.Log(ThrowRow(r));
  log.Close();
}

namespace {

// what the figures need of the throws, accumulated throw by throw
struct Tally {
  int hits = 0, in_view = 0, found = 0, on_table = 0;
  int classes[5] = {}, hits_reachable = 0;
  // planning prediction errors [t1, t2][fit, seed]: position, |time|
  std::vector<double> e[2][2], te[2][2], dist, offset;
  nlohmann::json per = nlohmann::json::array();

  void Add(const ThrowResult& r) {
    hits += r.hit;
    ++classes[static_cast<int>(r.kind)];
    if (r.kind == ThrowClass::kReachable) hits_reachable += r.hit;
    on_table += r.lands_on_table;
    in_view += r.frames_in_view;
    found += r.detections;
    for (size_t i = 0; i < 2; ++i) {
      for (int s = 0; s < 2; ++s) {
        const BallPrediction* p = PlanPrediction(r, i, s == 1);
        const PredictionError pe =
            p && Judged(r) ? ErrorOf(r, *p) : PredictionError{};
        e[i][s].push_back(pe.position);
        te[i][s].push_back(std::abs(pe.time));
      }
    }
    dist.push_back(r.distance_at_predicted);
    offset.push_back(r.contact_offset);
    per.push_back(
        {{"throw", r.spec.index},
         {"class", ThrowClassName(r.kind)},
         {"hit", r.hit},
         {"distance_at_predicted_m", r.distance_at_predicted},
         {"err_fit_t1_m", e[0][0].back()},
         {"err_fit_t2_m", e[1][0].back()},
         {"rmse_combined_deg", r.rmse.Combined(3) * kRad2Deg},
         {"late", !r.planning.empty() && r.planning.back().plan.stretched},
         {"ik_error_m", r.planning.empty()
                            ? NAN
                            : r.planning.back().plan.ik.position_error}});
  }
};

// the overall RMSE from the per-throw sums (equal weight per sample)
nlohmann::json OverallRmse(const std::vector<ThrowResult>& rs) {
  double sum_sq[arm::kNumJoints] = {};
  int samples = 0;
  for (const auto& r : rs) {
    const arm::ArmVector v = r.rmse.PerJoint();
    for (int j = 0; j < arm::kNumJoints; ++j)
      sum_sq[j] += v[j] * v[j] * r.rmse.samples();
    samples += r.rmse.samples();
  }
  nlohmann::json rmse = nlohmann::json::object();
  double combined = 0;
  for (int j = 0; j < 4; ++j) {
    const double v = samples ? std::sqrt(sum_sq[j] / samples) * kRad2Deg : NAN;
    rmse[JointLabel(j + 1)] = v;
    if (j < 3) combined += v * v;
  }
  rmse["combined_q1_q3"] = std::sqrt(combined);
  return rmse;
}

void PutPredictionErrors(const Tally& t, nlohmann::json& metrics) {
  const char* names[2] = {"fit", "seed"};
  for (int s = 0; s < 2; ++s) {
    for (int i = 0; i < 2; ++i) {
      const std::string k =
          std::string("prediction_") + names[s] + "_t" + std::to_string(i + 1);
      metrics[k + "_mean_error_m"] = Mean(t.e[i][s]);
      metrics[k + "_max_error_m"] = Max(t.e[i][s]);
      metrics[k + "_p95_error_m"] = P95(t.e[i][s]);
      metrics[k + "_mean_time_error_s"] = Mean(t.te[i][s]);
    }
  }
  metrics["paddle_ball_distance_at_predicted_mean_m"] = Mean(t.dist);
  metrics["paddle_ball_distance_at_predicted_max_m"] = Max(t.dist);
  metrics["contact_offset_mean_m"] = Mean(t.offset);
}

}  // namespace

void SummarizeThrows(const std::vector<ThrowResult>& rs,
                     const std::string& design, nlohmann::json& metrics) {
  Tally t;
  for (const auto& r : rs) t.Add(r);
  const int n = static_cast<int>(rs.size());
  metrics["throws"] = n;
  metrics["design"] = design;
  metrics["hits"] = t.hits;
  metrics["hit_rate"] = n ? double(t.hits) / n : NAN;
  // throws the arm can reach, the rest reported apart from misses
  nlohmann::json cls = nlohmann::json::object();
  for (int c = 0; c < 5; ++c)
    cls[ThrowClassName(static_cast<ThrowClass>(c))] = t.classes[c];
  metrics["throw_classes"] = cls;
  const int reachable = t.classes[0];
  metrics["hits_reachable"] = t.hits_reachable;
  metrics["misses_reachable"] = reachable - t.hits_reachable;
  metrics["hit_rate_reachable"] =
      reachable ? double(t.hits_reachable) / reachable : NAN;
  metrics["returns_on_table"] = t.on_table;
  metrics["detection_rate"] = t.in_view ? double(t.found) / t.in_view : NAN;
  metrics["frames_in_view"] = t.in_view;
  PutPredictionErrors(t, metrics);
  metrics["joint_rmse_deg"] = OverallRmse(rs);
  metrics["per_throw"] = t.per;
}

namespace {
void SaveJointPlots(const ThrowResult& r, const std::string& joints_png);
}  // namespace

void SavePingpongPlots(const ThrowResult& r, const std::string& predictions_png,
                       const std::string& joints_png) {
  // flight plane: truth, detections, the two planning predictions
  PlotSeries truth{"truth (free flight)", {}, {}};
  for (const auto& s : r.truth_path) {
    truth.x.push_back(s.pos[0]);
    truth.y.push_back(s.pos[2]);
  }
  PlotSeries det{"detections", {}, {}, "points"};
  for (const auto& f : r.frames) {
    if (f.found && f.in_view) {
      det.x.push_back(f.world[0]);
      det.y.push_back(f.world[2]);
    }
  }
  PlotFigure xz{
      "Ball in the flight plane", "x [m]", "z [m]", {truth, det}, true};
  for (size_t i = 0; i < r.planning.size(); ++i) {
    char label[64];
    std::snprintf(label, sizeof(label), "fit at t%zu = %.3f s", i + 1,
                  r.planning[i].plan.t_made);
    PlotSeries p{label, {}, {}, "lines", int(i) + 2};
    for (const auto& s : r.planning[i].fit_path) {
      p.x.push_back(s.pos[0]);
      p.y.push_back(s.pos[2]);
    }
    xz.series.push_back(p);
  }
  // continuous predictions of the crossing height against the truth
  PlotSeries pz{"predicted crossing z (fit)", {}, {}, "linespoints"};
  PlotSeries tz{"true crossing z", {}, {}, "lines", 2};
  for (const auto& f : r.frames) {
    if (!f.prediction.ok) continue;
    pz.x.push_back(f.t);
    pz.y.push_back(f.prediction.pos[2]);
    tz.x.push_back(f.t);
    tz.y.push_back(r.truth_cross.pos[2]);
  }
  SavePlots({xz,
             {"Prediction of the hit height vs time of prediction",
              "t [s]",
              "z at x_arm [m]",
              {pz, tz}}},
            predictions_png);
  SaveJointPlots(r, joints_png);
}

namespace {

// joint tracking q1..q4
void SaveJointPlots(const ThrowResult& r, const std::string& joints_png) {
  std::vector<PlotFigure> figs;
  for (int j = 0; j < 4; ++j) {
    PlotSeries ref{JointLabel(j + 1) + " reference", {}, {}, "lines", 2};
    PlotSeries out{JointLabel(j + 1), {}, {}};
    for (const auto& a : r.arm) {
      ref.x.push_back(a.t);
      ref.y.push_back(a.q_ref[j] * kRad2Deg);
      out.x.push_back(a.t);
      out.y.push_back(a.q[j] * kRad2Deg);
    }
    PlotFigure f{
        "Joint " + std::to_string(j + 1), "t [s]", "[deg]", {ref, out}};
    f.height = 300;
    figs.push_back(f);
  }
  SavePlots(figs, joints_png);
}

}  // namespace
}  // namespace pg
