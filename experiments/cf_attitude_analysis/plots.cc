// CSVs and plots of cf_attitude_analysis (declared in report.h).
#include <string>
#include <vector>

#include "experiments/cf_attitude_analysis/report.h"
#include "experiments/cf_attitude_analysis/seed_table.h"
#include "src/io/csv_log.h"
#include "src/io/plot.h"

namespace pg::att {
namespace {

PlotSeries ModelStep(const Analysis& a, int i, double scale, int dash,
                     double t_max) {
  PlotSeries s{ModelName(i), {}, {}, "lines", dash};
  for (size_t k = 0; k < a.t.size() && a.t[k] <= t_max + 1e-12; ++k) {
    s.x.push_back(a.t[k]);
    s.y.push_back(scale * a.step[i][k]);
  }
  return s;
}

}  // namespace

void WriteAnalysisCsvs(const Analysis& a, RunFolder& folder) {
  std::vector<std::string> cols{"w_rad_s"};
  for (int i = 0; i < kModelCount; ++i) {
    cols.push_back(ModelKey(i) + "_mag_db");
    cols.push_back(ModelKey(i) + "_phase_deg");
  }
  CsvLog bode(folder.Path("bode.csv"), cols);
  std::vector<double> row;
  for (size_t k = 0; k < a.w.size(); ++k) {
    row = {a.w[k]};
    for (int i = 0; i < kModelCount; ++i) {
      row.push_back(a.bode[i].mag_db[k]);
      row.push_back(a.bode[i].phase_deg[k]);
    }
    bode.Log(row);
  }
  bode.Close();
  cols = {"t_s"};
  for (int i = 0; i < kModelCount; ++i) cols.push_back(ModelKey(i));
  CsvLog step(folder.Path("step_models.csv"), cols);
  for (size_t k = 0; k < a.t.size(); ++k) {
    row = {a.t[k]};
    for (int i = 0; i < kModelCount; ++i) row.push_back(a.step[i][k]);
    step.Log(row);
  }
  step.Close();
}

namespace {

void BodePlot(const Analysis& a, RunFolder& folder) {
  // seed figure 8: bode of the full loop and the reduced models
  PlotFigure mag{
      "Bode magnitude: full outer loop vs reduced models (seed fig. 8)",
      "omega [rad/s]",
      "|G| [dB]",
      {}};
  PlotFigure ph{"Bode phase", "omega [rad/s]", "phase [deg]", {}};
  mag.logx = ph.logx = true;
  mag.width = ph.width = 1200;
  mag.height = ph.height = 450;
  for (int i = 0; i < linsys::kAttitudeModelCount; ++i) {
    PlotSeries m{ModelName(i), a.w, a.bode[i].mag_db, "lines",
                 i == 0 ? 1 : i + 1};
    PlotSeries p{ModelName(i), a.w, a.bode[i].phase_deg, "lines",
                 i == 0 ? 1 : i + 1};
    mag.series.push_back(m);
    ph.series.push_back(p);
  }
  SavePlots({mag, ph}, folder.Path("plots/bode_full_vs_reduced.png"));
}

void ModelStepPlots(const Analysis& a, RunFolder& folder) {
  // seed figures 10 and 11: unit steps
  const double tf = a.t.empty() ? 0.0 : a.t.back();
  PlotFigure f10{"Step: full loop vs first-order models (seed fig. 10)",
                 "t [s]",
                 "angle / set-point",
                 {ModelStep(a, 0, 1.0, 1, tf), ModelStep(a, 1, 1.0, 2, tf),
                  ModelStep(a, 2, 1.0, 3, tf)}};
  f10.width = 1100;
  SavePlot(f10, folder.Path("plots/step_first_order.png"));
  PlotFigure f11{"Step: full loop vs second-order models (seed fig. 11)",
                 "t [s]",
                 "angle / set-point",
                 {ModelStep(a, 0, 1.0, 1, tf), ModelStep(a, 3, 1.0, 2, tf),
                  ModelStep(a, 4, 1.0, 3, tf)}};
  f11.width = 1100;
  SavePlot(f11, folder.Path("plots/step_second_order.png"));
}

void FlightVsModels(const Analysis& a, const FlightSetup& s,
                    const FlightResult& f, RunFolder& folder) {
  const double tf = a.t.empty() ? 0.0 : a.t.back();
  // the real plant against the models, from the step onset
  const std::vector<double>& step_t = f.step.column(0);
  const double t_end = step_t.empty() ? tf : std::min(tf, step_t.back());
  PlotSeries flight{
      "MuJoCo Crazyflie, firmware cascade (measured roll)", {}, {}, "lines", 1};
  for (size_t k = 0; k < step_t.size(); ++k) {
    flight.x.push_back(step_t[k]);
    flight.y.push_back(s.roll_step_deg * f.step.column(1)[k]);
  }
  PlotSeries sp{"roll set-point",
                {0.0, t_end},
                {s.roll_step_deg, s.roll_step_deg},
                "lines",
                4};
  PlotFigure cmp{"Roll step " + Fixed(s.roll_step_deg, 0) +
                     " deg: real plant vs analytic models",
                 "t since set-point step [s]",
                 "roll [deg]",
                 {flight, ModelStep(a, 0, s.roll_step_deg, 2, t_end),
                  ModelStep(a, 2, s.roll_step_deg, 3, t_end),
                  ModelStep(a, 3, s.roll_step_deg, 5, t_end),
                  ModelStep(a, kPlantInformed, s.roll_step_deg, 6, t_end), sp}};
  cmp.width = 1250;
  SavePlot(cmp, folder.Path("plots/step_flight_vs_models.png"));
}

void FlightPlot(const FlightSetup& s, const FlightResult& f,
                RunFolder& folder) {
  // the whole flight: attitude, then position
  PlotSeries rsp{"roll set-point", {}, {}, "lines", 2};
  PlotSeries roll{"roll", {}, {}}, pitch{"pitch", {}, {}, "lines", 3};
  PlotSeries y{"y", {}, {}}, z{"z - hover height", {}, {}};
  const BoundedTrace& v = f.trace;  // t, roll_sp, roll, pitch, y, z
  rsp.x = roll.x = pitch.x = y.x = z.x = v.column(0);
  rsp.y = v.column(1);
  roll.y = v.column(2);
  pitch.y = v.column(3);
  y.y = v.column(4);
  for (const double zk : v.column(5)) z.y.push_back(1e3 * (zk - s.hover_z));
  PlotFigure att{
      "Flight: attitude", "t [s]", "angle [deg]", {rsp, roll, pitch}};
  PlotFigure side{"Flight: sideways drift (the tilt accelerates the drone)",
                  "t [s]",
                  "y [m]",
                  {y}};
  PlotFigure height{
      "Flight: height error (height loop)", "t [s]", "z error [mm]", {z}};
  att.height = side.height = height.height = 330;
  SavePlots({att, side, height}, folder.Path("plots/flight.png"));
}

}  // namespace

void WritePlots(const Analysis& a, const FlightSetup& s, const FlightResult& f,
                RunFolder& folder) {
  BodePlot(a, folder);
  ModelStepPlots(a, folder);
  FlightVsModels(a, s, f, folder);
  FlightPlot(s, f, folder);
}

}  // namespace pg::att
