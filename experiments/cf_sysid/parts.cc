#include "experiments/cf_sysid/parts.h"

#include <cstdio>

#include "experiments/cf_sysid/report.h"

namespace pg::sysid {

void DeclareSysidParams(ParamSet& p) {
  p.AddDouble("stand.dt", 0.00025, "physics step of the stands [s]", 1e-5,
              0.001);
  p.AddDouble("stand.hold_s", 0.5,
              "time each thrust-stand PWM level is held [s]", 0.1, 5.0);
  p.AddDouble("hover.duration", 12.0,
              "hover flight length [s]; the second half is averaged", 1.0,
              120.0);
  p.AddDouble("attitude.step_deg", 3.0,
              "roll set-point step [deg] (small keeps the D-kick unsaturated)",
              0.1, 10.0);
  p.AddDouble("attitude.chirp_deg", 2.0, "roll chirp amplitude [deg]", 0.1,
              10.0);
  p.AddDouble("noise.force_sigma_n", 0.001, "force sensor white noise [N]",
              1e-6, 0.1);
  p.AddDouble("noise.gyro_sigma_rad_s", 0.01, "gyro white noise [rad/s]", 1e-6,
              1.0);
  p.AddDouble("noise.roll_sigma_deg", 0.1, "roll measurement white noise [deg]",
              1e-6, 5.0);
  p.AddDouble("noise.positioning_sigma_m", 0.001,
              "positioning noise in the firmware loop of the noisy hover [m]",
              0.0, 0.1);
  p.AddDouble("noise.outlier_fraction", 0.01, "share of samples made outliers",
              0.0, 0.5);
  p.AddDouble("noise.outlier_sigmas", 30.0,
              "outlier size: +-(1..2) times this many noise sigmas", 0.0,
              1000.0);
  p.AddChoice("fit.robust_loss", "huber", {"huber", "cauchy"},
              "robust loss of the outlier fits");
  p.AddDouble("fit.robust_scale", 2.0, "robust loss scale, in noise sigmas",
              0.1, 100.0);
  p.AddInt("fit.step_decimation", 5,
           "fit every n-th 1 ms sample of the roll steps", 1, 100);
  p.AddInt("log.decimation", 5, "attitude_flight.csv: every n-th 1 ms step", 1,
           1000);
}

std::string TableMarkdown(const Tables& tables, const ParamSet& p) {
  char buf[512];
  std::string s = "# Crazyflie 2.1 system identification (cf_sysid)\n\n";
  std::snprintf(
      buf, sizeof(buf),
      "Noise: force %g N, gyro %g rad/s, roll %g deg, positioning %g m; "
      "outliers "
      "%g of the samples, +-(1..2) x %g sigma; robust loss %s (scale %g "
      "sigma).\n"
      "Cells are estimate ± standard deviation. Noise-free columns: the "
      "a-posteriori sigma (covariance x reduced chi^2, i.e. the misfit); "
      "other columns: the covariance sigma with residuals scaled by the "
      "noise sigma.\n\n",
      p.GetDouble("noise.force_sigma_n"), p.GetDouble("noise.gyro_sigma_rad_s"),
      p.GetDouble("noise.roll_sigma_deg"),
      p.GetDouble("noise.positioning_sigma_m"),
      p.GetDouble("noise.outlier_fraction"),
      p.GetDouble("noise.outlier_sigmas"),
      p.GetString("fit.robust_loss").c_str(), p.GetDouble("fit.robust_scale"));
  s += buf;
  s += "## Physical parameters (thrust stand, yaw bearing, hover)\n\n";
  s += MarkdownTable({"parameter", "model truth", "noise-free", "noisy",
                      "outliers, plain LSQ", "outliers, robust"},
                     tables.physical);
  s += "\n## Roll attitude loop (roll / roll set-point, deg/deg)\n\n";
  s += MarkdownTable(
      {"model parameter", "seed 000 analytic", "steps noise-free",
       "steps noisy", "steps outliers, plain", "steps outliers, robust",
       "chirp noise-free", "chirp noisy"},
      tables.attitude);
  if (!tables.notes.empty()) {
    s += "\n## Notes\n\n";
    for (const auto& n : tables.notes) s += "* " + n + "\n";
  }
  return s;
}

}  // namespace pg::sysid
