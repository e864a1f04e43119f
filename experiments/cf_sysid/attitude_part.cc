// cf_sysid part in free flight: first- and second-order models of the roll
// attitude loop from set-point steps (time domain) and a chirp (frequency
// domain), against the seed's analytic reductions; the MP4 of the flight.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>

#include "controllers/crazyflie/identify.h"
#include "experiments/cf_sysid/flights.h"
#include "experiments/cf_sysid/parts.h"
#include "experiments/cf_sysid/report.h"
#include "src/fit/noise.h"
#include "src/io/csv_log.h"
#include "src/io/plot.h"
#include "src/render/recorder.h"

namespace pg::sysid {
namespace {

constexpr double kPi = std::numbers::pi;

// the three attitude models: order, free delay, label
struct ModelKind {
  int order;
  bool delay;
  const char* label;
};
constexpr ModelKind kModels[4] = {{1, false, "1st order K/(tau s+1)"},
                                  {1, true, "1st order + delay"},
                                  {2, false, "2nd order (wn, zeta)"},
                                  {2, true, "2nd order + delay"}};

// model response of a fit to the step input at each t
std::vector<double> StepModel(const fit::FitResult& r, int order,
                              const std::shared_ptr<const fit::StepInput>& in,
                              const std::vector<double>& t) {
  std::vector<double> y;
  const double d[1] = {r.value[r.Index("delay")]};
  for (double ti : t) {
    double v = 0.0;
    if (order == 1) {
      fit::FirstOrderStepResidual(in, ti, 0.0, 1.0)(r.value.data(), d, &v);
    } else {
      fit::SecondOrderStepResidual(in, ti, 0.0, 1.0)(r.value.data(), d, &v);
    }
    y.push_back(v);
  }
  return y;
}

double Rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return a.empty() ? 0.0 : std::sqrt(s / a.size());
}

// magnitude [dB] and phase [deg] of a model at w
void ModelBode(const fit::FitResult& r, int order, double w, double* db,
               double* deg) {
  double re = 0.0, im = 0.0;
  const double d = r.value[r.Index("delay")];
  if (order == 1) {
    fit::FirstOrderFrequency(w, r.value[0], r.value[1], d, &re, &im);
  } else {
    fit::SecondOrderFrequency(w, r.value[0], r.value[1], r.value[2], d, &re,
                              &im);
  }
  *db = 20.0 * std::log10(std::hypot(re, im));
  *deg = std::atan2(im, re) * 180.0 / kPi;
}

// unwrapped phase in degrees (continuous from the first point)
void Unwrap(std::vector<double>& deg) {
  for (size_t i = 1; i < deg.size(); ++i) {
    while (deg[i] - deg[i - 1] > 180.0) deg[i] -= 360.0;
    while (deg[i] - deg[i - 1] < -180.0) deg[i] += 360.0;
  }
}

// the flight's roll with white noise and with outliers (the "roll" stream)
struct Corrupted {
  std::vector<double> noisy, spikes;
};

Corrupted Corrupt(const AttitudeRecord& rec, const SysidConfig& p,
                  std::uint64_t seed) {
  const double sig = p.roll_sigma_deg;
  const fit::NoiseSpec white{sig, 0.0, 0.0};
  const fit::NoiseSpec spiky{sig, p.outlier_fraction, sig * p.outlier_sigmas};
  Corrupted c{rec.roll, rec.roll};
  Rng a(StreamSeed(seed, "roll")), b(StreamSeed(seed, "roll"));
  fit::Corrupt(c.noisy, white, a);
  fit::Corrupt(c.spikes, spiky, b);
  return c;
}

void LogFlight(RunContext& ctx, const SysidConfig& p, const AttitudeRecord& rec,
               const Corrupted& c, double dt) {
  CsvLog log(ctx.folder.Path("attitude_flight.csv"),
             {"t_s", "roll_sp_deg", "roll_deg", "roll_noisy_deg",
              "roll_outliers_deg", "x_m", "y_m", "z_m"},
             p.log.decimation);
  for (size_t i = 0; i < rec.t.size(); ++i) {
    log.Log({LoggedTime(rec.t[i], dt), rec.roll_sp[i], rec.roll[i], c.noisy[i],
             c.spikes[i], rec.x[i], rec.y[i], rec.z[i]});
  }
}

// the step part of the flight, decimated: clean, noisy, with outliers
struct StepData {
  std::shared_ptr<fit::StepInput> input;
  std::vector<double> ts, yc, yn, yo;
};

StepData StepPart(const AttitudeRecord& rec, const Corrupted& c,
                  double steps_end, int dec) {
  StepData d;
  d.input = StepsFromRecord(rec, 0.0, steps_end);
  for (size_t i = 0; i < rec.t.size() && rec.t[i] < steps_end; i += dec) {
    d.ts.push_back(rec.t[i]);
    d.yc.push_back(rec.roll[i]);
    d.yn.push_back(c.noisy[i]);
    d.yo.push_back(c.spikes[i]);
  }
  return d;
}

// empirical frequency response of the chirp segment (noise-free, noisy);
// frequency_response.csv
void ChirpResponse(RunContext& ctx, const AttitudeFlightConfig& ac,
                   const AttitudeRecord& rec, const Corrupted& c, double sig,
                   std::vector<fit::FrequencyPoint>& fc,
                   std::vector<fit::FrequencyPoint>& fn) {
  std::vector<double> tt, u, y, y_noisy;
  double y0 = 0.0;
  for (size_t i = 0; i < rec.t.size(); ++i) {
    if (rec.t[i] < ac.chirp_start) {
      y0 = rec.roll[i];
      continue;
    }
    tt.push_back(rec.t[i]);
    u.push_back(rec.roll_sp[i]);
    y.push_back(rec.roll[i] - y0);
    y_noisy.push_back(c.noisy[i] - y0);
  }
  const double f_hi = std::min(4.0, 0.8 * ac.chirp_f1);
  const auto w = fit::LogSpace(2.0 * kPi * 0.3, 2.0 * kPi * f_hi, 24);
  fc = fit::EmpiricalFrequencyResponse(tt, u, y, w, sig);
  fn = fit::EmpiricalFrequencyResponse(tt, u, y_noisy, w, sig);
  CsvLog log(
      ctx.folder.Path("frequency_response.csv"),
      {"w_rad_s", "re", "im", "sigma", "re_noisy", "im_noisy", "sigma_noisy"});
  for (size_t k = 0; k < fc.size(); ++k) {
    log.Log({fc[k].w, fc[k].re, fc[k].im, fc[k].sigma, fn[k].re, fn[k].im,
             fn[k].sigma});
  }
}

// every model on the steps (four data sets) and on the chirp (two)
struct Fits {
  std::vector<fit::FitResult> step[4], chirp[2];
  bool has_chirp = false;
};

Fits FitModels(RunContext& ctx, const StepData& d, const LossSpec& robust,
               double sig, const std::vector<fit::FrequencyPoint>* fc,
               const std::vector<fit::FrequencyPoint>* fn) {
  Fits f;
  f.has_chirp = fc != nullptr;
  const char* col[4] = {"steps_noise_free", "steps_noisy",
                        "steps_outliers_plain", "steps_outliers_robust"};
  for (const ModelKind& mk : kModels) {
    const std::string key = std::to_string(mk.order) + (mk.delay ? "d" : "");
    const auto fit_on = [&](const std::vector<double>& y, LossSpec loss) {
      return FitStepModel(mk.order, mk.delay, d.input, d.ts, y, sig, loss);
    };
    f.step[0].push_back(fit_on(d.yc, {}));
    f.step[1].push_back(fit_on(d.yn, {}));
    f.step[2].push_back(fit_on(d.yo, {}));
    f.step[3].push_back(fit_on(d.yo, robust));
    for (int c = 0; c < 4; ++c) {
      PutFit(ctx.metrics, std::string("attitude_") + key + "_" + col[c],
             f.step[c].back(), c == 0);
    }
    if (f.has_chirp) {
      f.chirp[0].push_back(FitFrequencyModel(mk.order, mk.delay, *fc));
      f.chirp[1].push_back(FitFrequencyModel(mk.order, mk.delay, *fn));
      PutFit(ctx.metrics, "attitude_" + key + "_chirp_noise_free",
             f.chirp[0].back(), true);
      PutFit(ctx.metrics, "attitude_" + key + "_chirp_noisy", f.chirp[1].back(),
             false);
    }
  }
  return f;
}

// the seed's value of parameter n of model mk, as the table shows it
std::string SeedCell(const ModelKind& mk, const std::string& n,
                     const SeedModels& seed) {
  auto g4 = [](double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.4g", v);
    return std::string(b);
  };
  if (mk.order == 1) {
    return n == "K"     ? g4(seed.k1) + " (avg. 1)"
           : n == "tau" ? g4(seed.tau1) + " (avg. " + g4(seed.tau1_avg) + ")"
                        : "0";
  }
  return n == "K"      ? "1"
         : n == "wn"   ? FormatDouble(seed.wn)
         : n == "zeta" ? FormatDouble(seed.zeta)
                       : "0";
}

// table rows: one per model parameter
void TableRows(Tables& tables, const Fits& f, const SeedModels& seed) {
  for (int m = 0; m < 4; ++m) {
    const ModelKind& mk = kModels[m];
    std::vector<std::string> names =
        mk.order == 1 ? std::vector<std::string>{"K", "tau"}
                      : std::vector<std::string>{"K", "wn", "zeta"};
    if (mk.delay) names.push_back("delay");
    for (const std::string& n : names) {
      std::vector<std::string> row{std::string(mk.label) + " " + n,
                                   SeedCell(mk, n, seed)};
      for (int c = 0; c < 4; ++c) row.push_back(Cell(f.step[c][m], n, c == 0));
      for (int c = 0; c < 2; ++c) {
        row.push_back(f.has_chirp ? Cell(f.chirp[c][m], n, c == 0) : "-");
      }
      tables.attitude.push_back(row);
    }
  }
}

// the seed's models as fit results (first order averaged, second order)
struct SeedFits {
  fit::FitResult first_avg, second;
};

SeedFits SeedAsFits(const SeedModels& seed) {
  SeedFits s;
  s.first_avg.names = {"K", "tau", "delay"};
  s.first_avg.value = {seed.k1_avg, seed.tau1_avg, 0.0};
  s.second.names = {"K", "wn", "zeta", "delay"};
  s.second.value = {1.0, seed.wn, seed.zeta, 0.0};
  return s;
}

// model responses on the steps' samples, for the metrics and the plot
struct StepCurves {
  std::vector<double> seed1, seed2, full, fit1, fit2d;
};

StepCurves SeedComparison(RunContext& ctx, Tables& tables, const StepData& d,
                          const Fits& f, const SeedModels& seed,
                          const SeedFits& sf) {
  StepCurves c;
  c.seed1 = StepModel(sf.first_avg, 1, d.input, d.ts);
  c.seed2 = StepModel(sf.second, 2, d.input, d.ts);
  c.full = SimulateTransferFunction(seed.num, seed.den, *d.input, d.ts);
  c.fit1 = StepModel(f.step[0][0], 1, d.input, d.ts);
  c.fit2d = StepModel(f.step[0][3], 2, d.input, d.ts);
  ctx.metrics["rms_deg_seed_first_order_avg"] = Rms(c.seed1, d.yc);
  ctx.metrics["rms_deg_seed_second_order"] = Rms(c.seed2, d.yc);
  ctx.metrics["rms_deg_seed_full_4th_order"] = Rms(c.full, d.yc);
  ctx.metrics["rms_deg_fit_first_order"] = Rms(c.fit1, d.yc);
  ctx.metrics["rms_deg_fit_second_order_delay"] = Rms(c.fit2d, d.yc);
  ctx.metrics["rms_deg_outliers_plain"] =
      Rms(StepModel(f.step[2][0], 1, d.input, d.ts), d.yc);
  ctx.metrics["rms_deg_outliers_robust"] =
      Rms(StepModel(f.step[3][0], 1, d.input, d.ts), d.yc);
  char note[256];
  std::snprintf(
      note, sizeof(note),
      "roll steps, RMS model - noise-free data [deg]: seed 4th-order loop "
      "%.3f, "
      "seed 1st order (avg.) %.3f, seed 2nd order %.3f; fitted 1st order %.3f, "
      "fitted 2nd order + delay %.3f",
      Rms(c.full, d.yc), Rms(c.seed1, d.yc), Rms(c.seed2, d.yc),
      Rms(c.fit1, d.yc), Rms(c.fit2d, d.yc));
  tables.notes.push_back(note);
  return c;
}

void PlotSteps(RunContext& ctx, const AttitudeRecord& rec, double steps_end,
               const StepData& d, const Fits& f, const StepCurves& c,
               const LossSpec& robust) {
  std::vector<double> sp_t, sp_y;
  for (size_t i = 0; i < rec.t.size() && rec.t[i] < steps_end; ++i) {
    sp_t.push_back(rec.t[i]);
    sp_y.push_back(rec.roll_sp[i]);
  }
  SavePlot({"Roll set-point steps (firmware cascade on the MuJoCo plant)",
            "t [s]",
            "roll [deg]",
            {{"set-point", sp_t, sp_y, "lines", 2},
             {"roll (plant)", d.ts, d.yc, "lines"},
             {"fit: 1st order", d.ts, c.fit1, "lines"},
             {"fit: 2nd order + delay", d.ts, c.fit2d, "lines"},
             {"seed: 4th-order loop", d.ts, c.full, "lines", 3},
             {"seed: 1st order (avg.)", d.ts, c.seed1, "lines", 3},
             {"seed: 2nd order", d.ts, c.seed2, "lines", 3}}},
           ctx.folder.Path("plots/attitude_steps.png"));
  SavePlot({"Roll steps with outliers: 1st-order fits",
            "t [s]",
            "roll [deg]",
            {{"noisy with outliers", d.ts, d.yo, "points"},
             {"plain least squares", d.ts,
              StepModel(f.step[2][0], 1, d.input, d.ts), "lines"},
             {std::string(LossName(robust.loss)) + " loss", d.ts,
              StepModel(f.step[3][0], 1, d.input, d.ts), "lines", 2}}},
           ctx.folder.Path("plots/attitude_outliers.png"));
}

// the measured chirp points: magnitude and unwrapped phase against f [Hz]
void ChirpPoints(const std::vector<fit::FrequencyPoint>& fp,
                 const std::string& label, std::vector<PlotSeries>& mags,
                 std::vector<PlotSeries>& phases) {
  PlotSeries mag{label, {}, {}, "points"}, ph = mag;
  for (const auto& p : fp) {
    const double f = p.w / (2 * kPi);
    mag.x.push_back(f);
    mag.y.push_back(20 * std::log10(p.Magnitude()));
    ph.x.push_back(f);
    ph.y.push_back(p.PhaseRad() * 180 / kPi);
  }
  Unwrap(ph.y);
  mags.push_back(mag);
  phases.push_back(ph);
}

void PlotBode(RunContext& ctx, const std::vector<fit::FrequencyPoint>& fc,
              const std::vector<fit::FrequencyPoint>& fn, const Fits& f,
              const SeedModels& seed, const SeedFits& sf) {
  std::vector<PlotSeries> mags, phases;
  ChirpPoints(fc, "chirp, noise-free", mags, phases);
  ChirpPoints(fn, "chirp, noisy", mags, phases);
  const auto w = fit::LogSpace(2 * kPi * 0.2, 2 * kPi * 6.0, 120);
  auto add = [&](const std::string& label, int dash, auto eval) {
    PlotSeries a{label, {}, {}, "lines", dash}, b = a;
    for (double wi : w) {
      double db, deg;
      eval(wi, &db, &deg);
      a.x.push_back(wi / (2 * kPi));
      a.y.push_back(db);
      b.x.push_back(wi / (2 * kPi));
      b.y.push_back(deg);
    }
    Unwrap(b.y);
    mags.push_back(a);
    phases.push_back(b);
  };
  add("fit: 1st order", 1, [&](double wi, double* db, double* deg) {
    ModelBode(f.chirp[0][0], 1, wi, db, deg);
  });
  add("fit: 2nd order + delay", 1, [&](double wi, double* db, double* deg) {
    ModelBode(f.chirp[0][3], 2, wi, db, deg);
  });
  add("seed: 4th-order loop", 3, [&](double wi, double* db, double* deg) {
    double mag, ph;
    TransferFunctionAt(seed.num, seed.den, wi, &mag, &ph);
    *db = 20 * std::log10(mag);
    *deg = ph * 180 / kPi;
  });
  add("seed: 2nd order", 3, [&](double wi, double* db, double* deg) {
    ModelBode(sf.second, 2, wi, db, deg);
  });
  PlotFigure fm{"Roll / roll set-point from the chirp", "f [Hz]", "|G| [dB]",
                mags};
  PlotFigure fp{"", "f [Hz]", "phase [deg]", phases};
  fm.logx = fp.logx = true;
  SavePlots({fm, fp}, ctx.folder.Path("plots/attitude_bode.png"));
}

AttitudeFlightConfig FlightConfig(RunContext& ctx, const SysidConfig& p,
                                  double mass_kg,
                                  const std::array<double, 3>& map) {
  AttitudeFlightConfig ac;
  ac.plant = p.crazyflie;
  ac.trim_mass_kg = mass_kg;
  ac.trim_map = map;
  ac.duration = ctx.duration;
  ac.step_deg = p.step_deg;
  ac.chirp_deg = p.chirp_deg;
  return ac;
}

}  // namespace

void RunAttitudePart(RunContext& ctx, Tables& tables, double mass_kg,
                     const std::array<double, 3>& map) {
  const SysidConfig p = SysidParams().Read(ctx.params);
  AttitudeFlightConfig ac = FlightConfig(ctx, p, mass_kg, map);
  const VideoOptions vo = VideoOptionsFromParams(ctx.params);
  if (ctx.video) {
    ac.video = &vo;
    ac.video_path = ctx.folder.Path("cf_sysid_attitude.mp4");
  }
  const AttitudeRecord rec = RunAttitudeFlight(ac);
  ctx.metrics["video_frames"] = rec.video_frames;
  const double sig = p.roll_sigma_deg;
  const Corrupted noisy = Corrupt(rec, p, ctx.seed);
  LogFlight(ctx, p, rec, noisy, ac.timestep);
  // time domain: the step part, decimated
  const double steps_end = std::min(ac.StepsEnd(), ac.duration);
  const StepData steps = StepPart(rec, noisy, steps_end, p.step_decimation);
  if (steps.input->times.empty()) {
    tables.notes.push_back("attitude: the flight is too short for a roll step");
    return;
  }
  const LossSpec robust{LossFromName(p.robust_loss), p.robust_scale};
  const bool chirp = ac.ChirpLength() > 0.0;
  std::vector<fit::FrequencyPoint> fc, fn;
  if (chirp) {
    ChirpResponse(ctx, ac, rec, noisy, sig, fc, fn);
  } else {
    tables.notes.push_back(
        "attitude: no chirp (flight shorter than the chirp needs)");
  }
  const SeedModels seed;
  const Fits fits = FitModels(ctx, steps, robust, sig, chirp ? &fc : nullptr,
                              chirp ? &fn : nullptr);
  TableRows(tables, fits, seed);
  const SeedFits sf = SeedAsFits(seed);
  const StepCurves curves = SeedComparison(ctx, tables, steps, fits, seed, sf);
  PlotSteps(ctx, rec, steps_end, steps, fits, curves, robust);
  if (chirp) PlotBode(ctx, fc, fn, fits, seed, sf);
}

}  // namespace pg::sysid
