#include "experiments/cf_attitude_analysis/report.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "experiments/cf_attitude_analysis/seed_table.h"

namespace pg::att {
namespace {

using nlohmann::json;

json Vec(const Eigen::VectorXd& v) {
  json j = json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

json Mat(const Eigen::MatrixXd& m) {
  json j = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    j.push_back(row);
  }
  return j;
}

json Tf(const linsys::TransferFunction& g) {
  return {{"num", Vec(g.num())}, {"den", Vec(g.den())}};
}

json Poles(const std::vector<std::complex<double>>& p) {
  json j = json::array();
  for (const auto& z : p) j.push_back({z.real(), z.imag()});
  return j;
}

json PolesOf(const Eigen::VectorXcd& p) {
  return Poles(
      std::vector<std::complex<double>>(p.data(), p.data() + p.size()));
}

json Ss(const linsys::StateSpace& s) {
  json j = {{"A", Mat(s.a)}, {"B", Mat(s.b)}, {"C", Mat(s.c)}, {"D", Mat(s.d)}};
  if (s.is_discrete()) j["ts"] = s.ts;
  return j;
}

json Step(const linsys::StepMetrics& m) {
  return {{"rise_time_s", m.rise_time},
          {"overshoot_pct", m.overshoot_pct},
          {"settling_time_s", m.settling_time},
          {"peak_time_s", m.peak_time}};
}

std::string F(double v, int d) {
  return std::isfinite(v) ? Fixed(v, d) : "n/a";
}

// poles as "a, b +- c j" text
std::string PoleText(const std::vector<std::complex<double>>& p) {
  std::string out;
  for (const auto& z : p) {
    if (z.imag() < 0) continue;
    if (!out.empty()) out += ", ";
    out += Fixed(z.real(), 2);
    if (z.imag() > 0) out += " +- " + Fixed(z.imag(), 2) + "j";
  }
  return out;
}

// the fastest complex pair as natural frequency and damping, or NaN
void FastestPair(const std::vector<std::complex<double>>& p, double& wn,
                 double& zeta) {
  wn = zeta = NAN;
  for (const auto& z : p) {
    if (z.imag() > 0 && !(std::abs(z) < wn)) {
      wn = std::abs(z);
      zeta = -z.real() / wn;
    }
  }
}

void WhyTheyDiffer(const Analysis& a, std::ostream& md);

void WriteRealPlantSection(const Analysis& a, const FlightSetup& s,
                           const FlightResult& f, std::ostream& md) {
  md << "\n## Real plant (MuJoCo, firmware cascade) vs the analysis\n\n"
     << "A " << Fixed(s.roll_step_deg, 1) << " deg roll set-point step ("
     << (s.path == "thrust" ? "send_setpoint, feed-forward thrust"
                            : "send_zdistance_setpoint, height held")
     << ") from hover at " << Fixed(s.hover_z, 2)
     << " m. Time from the first firmware tick with the new set-point. Rise "
        "time 10-90 %, overshoot and 2 % settling as MATLAB stepinfo (against "
        "the set-point for the flight, the model's own final value for the "
        "models; n/a: not reached within the flight); t10 and t90 are the "
        "times of 10 % and 90 % of the set-point.\n\n"
     << "| response | t10 [s] | t90 [s] | rise time [s] | overshoot [%] | "
        "peak time [s] | settling [s] |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  const auto row = [&md](const std::string& name, double t10, double t90,
                         const linsys::StepMetrics& m) {
    md << "| " << name << " | " << F(t10, 4) << " | " << F(t90, 4) << " | "
       << F(m.rise_time, 4) << " | " << F(m.overshoot_pct, 2) << " | "
       << F(m.peak_time, 3) << " | " << F(m.settling_time, 3) << " |\n";
  };
  row("**MuJoCo flight (measured roll)**", f.t10, f.t90, f.metrics);
  for (int i = 0; i < kModelCount; ++i) {
    row(ModelName(i), CrossingTime(a.t, a.step[i], 0.1),
        CrossingTime(a.t, a.step[i], 0.9), a.step_metrics[i]);
  }
  const double nan = NAN;
  row("seed cascade with the CF plant gain only", nan, nan, a.gain_only);
  row("seed cascade with the motor lag only", nan, nan, a.lag_only);
  row("seed cascade with gain and motor lag", nan, nan, a.gain_and_lag);
  WhyTheyDiffer(a, md);
}

// the plant's effects the seed's chain leaves out, with their numbers
void WhyTheyDiffer(const Analysis& a, std::ostream& md) {
  double wn = NAN, zeta = NAN;
  FastestPair(a.plant_inner_poles, wn, zeta);
  md << "\nWhy they differ. The seed's chain takes the plant as rate = (1/s) "
        "u: "
        "unit gain, no motors, continuous loops. The airframe gives "
     << Fixed(a.plant.gain_deg, 4)
     << " deg/s^2 per roll-PID count (thrust slope "
     << Fixed(a.plant.thrust_slope * 1e6, 4) << " uN per PWM at the hover PWM "
     << Fixed(a.plant.hover_pwm, 1) << ", arm and mixer, (I^-1)_xx "
     << Fixed(a.plant.inv_inertia_xx, 1) << " 1/(kg m^2)), the thrust lags by "
     << Fixed(a.setup.crazyflie.motor_tau_s * 1e3, 1)
     << " ms, and the firmware runs the loops at 500 Hz on sensors one physics "
        "step old (modelled as a "
     << Fixed(a.setup.loop_delay * 1e3, 1)
     << " ms Pade delay). These change the inner rate loop: its poles move "
        "from "
     << PoleText(a.chain.inner_poles) << " (seed plant) to "
     << PoleText(a.plant_inner_poles) << " 1/s";
  if (std::isfinite(wn)) {
    md << ", an underdamped pair at " << Fixed(wn, 1) << " rad/s with damping "
       << Fixed(zeta, 2);
  }
  md << ". The roll step is dominated by the slow poles of the outer loop "
        "(seed plant: "
     << PoleText(a.chain.outer_poles)
     << " 1/s), set by the attitude PID and several times slower than the "
        "rate loop, so the step changes little: the lag delays the start "
        "(t10), the "
        "less damped rate loop then pushes the middle of the rise, and the "
        "overshoot moves by a fraction of a percent. The plant-informed row is "
        "the seed's cascade with all three effects. What the linear models "
        "still leave out: the discrete 500 Hz loops and their phase, the "
        "quadratic thrust map (linearised at hover), the height loop raising "
        "the thrust as the drone tilts, and the cross terms of the inertia "
        "tensor coupling roll into pitch and yaw.\n";
}

}  // namespace

namespace {

// every number of the seed's chain
json ChainJson(const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  json ch;
  ch["rate_pid"] = Tf(c.rate_pid);
  ch["attitude_pid"] = Tf(c.attitude_pid);
  ch["inner_closed_loop"] = Tf(c.inner_closed_loop);
  ch["inner_closed_loop"]["poles"] = Poles(c.inner_poles);
  ch["outer_closed_loop"] = Tf(c.outer_closed_loop);
  ch["outer_closed_loop"]["poles"] = Poles(c.outer_poles);
  ch["hankel_singular_values"] = Vec(c.hsv);
  ch["hankel_singular_values_angle_rate"] = Vec(c.hsv_angle_rate);
  ch["first_order"] = {{"balanced", Ss(c.first_balanced)},
                       {"tf", Tf(c.first_tf)},
                       {"a_hat", -c.first_a},
                       {"b_hat", c.first_b},
                       {"averaged", c.first_avg},
                       {"match_dc", Ss(c.first_match_dc)}};
  ch["second_balanced"] = Ss(c.second_balanced);
  ch["second_balanced"]["angle_tf"] = Tf(c.second_angle_tf);
  ch["second_balanced"]["rate_tf"] = Tf(c.second_rate_tf);
  ch["stepinfo"] = Step(c.outer_step);
  ch["stepinfo_sampled"] = Step(a.outer_step_sampled);
  ch["stepinfo_sampled"]["sample_dt_s"] = a.setup.stepinfo_sample_dt;
  ch["second_design"] = {{"rise_time_used_s", c.rise_time},
                         {"overshoot_used_pct", c.overshoot_pct},
                         {"wn", c.wn},
                         {"zeta", c.zeta},
                         {"tf", Tf(c.second_design_tf)},
                         {"canonical", Ss(c.second_design_canonical)},
                         {"output_coordinates", Ss(c.second_design_output)}};
  ch["six_state"] = {{"continuous", Ss(c.six_state)},
                     {"discrete", Ss(c.six_state_d)}};
  ch["eight_state"] = {{"continuous", Ss(c.eight_state)},
                       {"discrete", Ss(c.eight_state_d)}};
  ch["lqr"] = {
      {"k_seed_convention", Mat(c.k_seed_convention)},
      {"k_continuous", Mat(c.lqr_continuous.k)},
      {"poles_continuous", PolesOf(c.lqr_continuous.closed_loop_poles)},
      {"k_discrete", Mat(c.lqr_discrete.k)},
      {"poles_discrete", PolesOf(c.lqr_discrete.closed_loop_poles)}};
  ch["max_delay_difference_s"] = {{"first_truncated", a.delay_truncated},
                                  {"first_averaged", a.delay_averaged},
                                  {"second_design", a.delay_second}};
  return ch;
}

}  // namespace

json AnalysisMetrics(const Analysis& a) {
  json j;
  j["chain"] = ChainJson(a);
  json models;
  for (int i = 0; i < kModelCount; ++i) {
    models[ModelKey(i)] = Step(a.step_metrics[i]);
    models[ModelKey(i)]["name"] = ModelName(i);
    models[ModelKey(i)]["t10_s"] = CrossingTime(a.t, a.step[i], 0.1);
    models[ModelKey(i)]["t90_s"] = CrossingTime(a.t, a.step[i], 0.9);
  }
  j["models_step"] = models;
  j["plant"] = {{"hover_pwm", a.plant.hover_pwm},
                {"thrust_slope_n_per_pwm", a.plant.thrust_slope},
                {"roll_torque_nm_per_pwm", a.plant.torque_per_pwm},
                {"inv_inertia_xx", a.plant.inv_inertia_xx},
                {"roll_gain_deg_s2_per_pwm", a.plant.gain_deg},
                {"motor_tau_s", a.setup.crazyflie.motor_tau_s},
                {"loop_delay_s", a.setup.loop_delay},
                {"plant_informed", Ss(a.plant_informed)},
                {"plant_informed_inner_poles", Poles(a.plant_inner_poles)},
                {"step_gain_only", Step(a.gain_only)},
                {"step_lag_only", Step(a.lag_only)},
                {"step_gain_and_lag", Step(a.gain_and_lag)}};
  return j;
}

json FlightMetrics(const FlightSetup& s, const FlightResult& f) {
  json j = Step(f.metrics);
  j["t10_s"] = f.t10;
  j["t90_s"] = f.t90;
  j["roll_step_deg"] = s.roll_step_deg;
  j["setpoint_path"] = s.path;
  j["step_onset_s"] = f.step_onset;
  j["final_roll_deg"] = f.final_roll_deg;
  j["max_z_error_m"] = f.max_z_error;
  j["hover_pwm"] = f.hover_pwm;
  j["samples"] = f.samples;
  return j;
}

void WriteReport(const Analysis& a, const FlightSetup& s, const FlightResult& f,
                 RunFolder& folder, json& metrics) {
  const std::vector<SeedRow> rows = SeedRows(a);
  int agree = 0;
  for (const SeedRow& r : rows) agree += r.Agrees() ? 1 : 0;
  metrics["seed_comparison"] = SeedRowsJson(rows);
  metrics["seed_numbers"] = rows.size();
  metrics["seed_numbers_agree"] = agree;

  std::ostringstream md;
  md << SeedTableMarkdown(a, rows);
  WriteRealPlantSection(a, s, f, md);
  folder.WriteText("attitude_chain.md", md.str());
}

}  // namespace pg::att
