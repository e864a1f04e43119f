#include "experiments/cf_attitude_analysis/analysis.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/crazyflie/mixer.h"
#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/thrust_map.h"
#include "src/io/csv_log.h"
#include "src/linsys/state_space.h"
#include "src/linsys/step_metrics.h"
#include "src/sim/error.h"

namespace pg::att {
namespace {

using linsys::StateSpace;
using linsys::TransferFunction;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(),
                                           static_cast<Eigen::Index>(v.size()));
}

// the seed's first-order averaged model phi' = -a (phi - u)
StateSpace Averaged(double a) {
  StateSpace s;
  s.a = Eigen::MatrixXd::Constant(1, 1, -a);
  s.b = Eigen::MatrixXd::Constant(1, 1, a);
  s.c = Eigen::MatrixXd::Ones(1, 1);
  s.d = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

// step metrics against the model's own final value, NaN-filled if the
// response never reaches 90 %
linsys::StepMetrics SafeStepInfo(const StateSpace& s) {
  try {
    return linsys::StepInfo(s);
  } catch (const pg::Error&) {
    linsys::StepMetrics m;
    m.rise_time = m.overshoot_pct = m.settling_time = NAN;
    return m;
  }
}

}  // namespace

namespace {

// gains.<loop>_kp, _ki, _kd, _ilimit_<unit> of one PID (firmware units)
ParamBinding<linsys::PidGains> PidBlock(const std::string& loop,
                                        const std::string& what,
                                        const std::string& ilimit_unit,
                                        const std::string& seed) {
  using G = linsys::PidGains;
  const std::string k = "gains." + loop + "_";
  ParamBinding<G> b;
  b.Bind(k + "kp", &G::kp, "", {0}, what + " PID kp (" + seed + ")");
  b.Bind(k + "ki", &G::ki, "", {0}, what + " PID ki");
  b.Bind(k + "kd", &G::kd, "", {0}, what + " PID kd");
  b.Bind(k + "ilimit_" + UnitSuffix(ilimit_unit), &G::integral_limit,
         ilimit_unit, {0}, what + " PID integral limit");
  b.Renamed(k + "ilimit", k + "ilimit_" + UnitSuffix(ilimit_unit));
  return b;
}

ParamBinding<linsys::AttitudeChainParams> ChainBlock() {
  using C = linsys::AttitudeChainParams;
  ParamBinding<C> b;
  b.Include(&C::rate, PidBlock("rate", "roll/pitch rate", "deg",
                               "seed 250, 500, 2.5; limit: firmware 33.3, "
                               "seed OCR 33.0"));
  b.Include(&C::attitude, PidBlock("att", "roll/pitch angle", "deg s",
                                   "seed 6, 3, 0; limit 20"));
  b.Bind("analysis.plant_gain", &C::plant_gain, "", {1e-6},
         "seed plant: rate = plant_gain / s * PID output (seed 1)");
  b.Bind("analysis.gravity_m_s2", &C::gravity, "m/s^2", {0.1, 100.0},
         "g in the translational models (seed's 0.001665 needs 9.81)");
  b.Bind("analysis.dt_s", &C::dt, "s", {1e-5, 1.0},
         "ZOH sample time of the 6/8-state models");
  b.Bind("analysis.seed_rounding", &C::seed_rounding,
         "round Tr, Mp, wn, zeta to 4 decimals as the seed did (37.2808)");
  auto vec = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  b.BindVector(
      "lqr.q_diag", "", "LQR Q diagonal on (x, y, xd, yd, phi, theta)",
      [=](const C& c) { return vec(c.q_diag); },
      [](C& c, const std::vector<double>& v) { c.q_diag = ToEigen(v); });
  b.BindVector(
      "lqr.r_diag", "", "LQR R diagonal on (u_phi, u_theta)",
      [=](const C& c) { return vec(c.r_diag); },
      [](C& c, const std::vector<double>& v) { c.r_diag = ToEigen(v); });
  b.Renamed("analysis.gravity", "analysis.gravity_m_s2")
      .Renamed("analysis.dt", "analysis.dt_s");
  return b;
}

}  // namespace

ParamBinding<AnalysisSetup> AnalysisParams() {
  using A = AnalysisSetup;
  ParamBinding<A> b;
  b.Include(&A::chain, ChainBlock());
  b.Include(&A::crazyflie, cf::PlantParamBlock().Only(
                               {"crazyflie.mass_kg", "crazyflie.motor_tau_s"}));
  b.Bind("analysis.loop_delay_s", &A::loop_delay, "s", {0.0, 0.1},
         "loop delay of the plant-informed model (500 Hz ZOH + sensor)");
  b.Bind("plot.w_min_rad_s", &A::w_min, "rad/s", {1e-4, 1e3},
         "Bode lowest frequency");
  b.Bind("plot.w_max_rad_s", &A::w_max, "rad/s", {1e-2, 1e6},
         "Bode highest frequency");
  b.Bind("plot.bode_points", &A::bode_points, "", {10, 100000},
         "Bode frequency points (log-spaced)");
  b.Bind("plot.step_length_s", &A::step_t_final, "s", {0.1, 100.0},
         "analytic step length");
  b.Bind("plot.step_dt_s", &A::step_dt, "s", {1e-5, 0.1},
         "analytic step sample time");
  b.Renamed("plant.mass", "crazyflie.mass_kg")
      .Renamed("plant.motor_tau", "crazyflie.motor_tau_s")
      .Renamed("plant.loop_delay", "analysis.loop_delay_s")
      .Renamed("plot.w_min", "plot.w_min_rad_s")
      .Renamed("plot.w_max", "plot.w_max_rad_s")
      .Renamed("plot.step_t_final", "plot.step_length_s")
      .Renamed("plot.step_dt", "plot.step_dt_s");
  return b;
}

AnalysisSetup AnalysisSetupFromParams(const ParamSet& p) {
  const AnalysisSetup s = AnalysisParams().Read(p);
  if (!(s.w_max > s.w_min)) {
    throw pg::Error("parameter 'plot.w_min_rad_s': " + FormatDouble(s.w_min) +
                    " rad/s must be below plot.w_max_rad_s (" +
                    FormatDouble(s.w_max) + " rad/s)");
  }
  return s;
}

cf::CascadeGains FirmwareGains(const AnalysisSetup& setup) {
  cf::CascadeGains g = cf::DefaultGains();
  const auto set = [](cf::PidGains& pid, const linsys::PidGains& v) {
    pid.kp = v.kp;
    pid.ki = v.ki;
    pid.kd = v.kd;
    pid.i_limit = v.integral_limit;
  };
  set(g.roll_rate, setup.chain.rate);
  set(g.pitch_rate, setup.chain.rate);
  set(g.roll, setup.chain.attitude);
  set(g.pitch, setup.chain.attitude);
  return g;
}

RollPlant CrazyflieRollPlant(double mass) {
  RollPlant r;
  r.hover_pwm = cf::HoverPwm(mass, cf::kGravity);
  r.thrust_slope = 2.0 * cf::kThrustA * r.hover_pwm + cf::kThrustB;
  // mixer: motor k gets +-roll/2; the torque about x is sum y_k dF_k
  const auto pos = cf::MotorPositions();
  cf::Control unit;
  unit.roll = 1.0;
  const auto dm = cf::MixUncapped(unit);
  for (int k = 0; k < 4; ++k)
    r.torque_per_pwm += pos[k][1] * dm[k] * r.thrust_slope;
  Eigen::Matrix3d inertia;
  inertia << cf::kIxx, cf::kIxy, cf::kIxz, cf::kIxy, cf::kIyy, cf::kIyz,
      cf::kIxz, cf::kIyz, cf::kIzz;
  r.inv_inertia_xx = inertia.inverse()(0, 0);
  r.gain_deg = r.torque_per_pwm * r.inv_inertia_xx * kRadToDeg;
  return r;
}

TransferFunction PlantInformedInner(const linsys::AttitudeChainParams& c,
                                    double gain, double motor_tau,
                                    double loop_delay) {
  const TransferFunction one = TransferFunction::Gain(1.0);
  TransferFunction plant(Eigen::VectorXd::Constant(1, gain),
                         Eigen::Vector2d(1.0, 0.0));
  if (motor_tau > 0) {
    plant = Series(TransferFunction(Eigen::VectorXd::Ones(1),
                                    Eigen::Vector2d(motor_tau, 1.0)),
                   plant);
  }
  if (loop_delay > 0) {
    // first-order Pade (1 - sT/2) / (1 + sT/2)
    const double h = 0.5 * loop_delay;
    plant = Series(
        TransferFunction(Eigen::Vector2d(-h, 1.0), Eigen::Vector2d(h, 1.0)),
        plant);
  }
  const TransferFunction rate_pid =
      TransferFunction::Pid(c.rate.kp, c.rate.ki, c.rate.kd);
  return Feedback(Series(rate_pid, plant), one).Normalized();
}

TransferFunction PlantInformedLoop(const linsys::AttitudeChainParams& c,
                                   double gain, double motor_tau,
                                   double loop_delay) {
  const TransferFunction one = TransferFunction::Gain(1.0);
  const TransferFunction inner =
      PlantInformedInner(c, gain, motor_tau, loop_delay);
  const TransferFunction att_pid =
      TransferFunction::Pid(c.attitude.kp, c.attitude.ki, c.attitude.kd);
  return Feedback(
             Series(Series(att_pid, inner), TransferFunction::Integrator()),
             one)
      .Normalized();
}

std::string ModelName(int index) {
  if (index == kPlantInformed)
    return "cascade with CF plant gain, motor lag, delay";
  return linsys::AttitudeModelName(index);
}

std::string ModelKey(int index) {
  static const char* kKeys[kModelCount] = {
      "full",          "first_truncated", "first_averaged",
      "second_design", "second_balanced", "plant_informed"};
  if (index < 0 || index >= kModelCount) throw pg::Error("ModelKey: bad index");
  return kKeys[index];
}

namespace {
void StepMetricsAndDelays(Analysis& a);
}  // namespace

Analysis RunAnalysis(const AnalysisSetup& setup) {
  Analysis a;
  a.setup = setup;
  a.chain = linsys::ComputeAttitudeChain(setup.chain);
  a.plant = CrazyflieRollPlant(setup.crazyflie.mass_kg);
  const linsys::AttitudeChainParams& c = setup.chain;
  a.plant_informed = linsys::ControllableCanonical(PlantInformedLoop(
      c, a.plant.gain_deg, setup.crazyflie.motor_tau_s, setup.loop_delay));
  a.plant_inner_poles =
      PlantInformedInner(c, a.plant.gain_deg, setup.crazyflie.motor_tau_s,
                         setup.loop_delay)
          .Poles();
  // which effect matters: gain, lag, both
  a.gain_only = SafeStepInfo(linsys::ControllableCanonical(
      PlantInformedLoop(c, a.plant.gain_deg, 0.0, 0.0)));
  a.lag_only = SafeStepInfo(linsys::ControllableCanonical(
      PlantInformedLoop(c, c.plant_gain, setup.crazyflie.motor_tau_s, 0.0)));
  a.gain_and_lag = SafeStepInfo(linsys::ControllableCanonical(PlantInformedLoop(
      c, a.plant.gain_deg, setup.crazyflie.motor_tau_s, 0.0)));

  // bode and step data of the five chain models and the plant-informed one
  a.w = linsys::LogSpace(setup.w_min, setup.w_max, setup.bode_points);
  a.bode = linsys::AttitudeBode(a.chain, a.w).bode;
  a.bode.push_back(linsys::Bode(a.plant_informed, a.w));
  const linsys::AttitudeModelSeries st =
      linsys::AttitudeStep(a.chain, setup.step_t_final, setup.step_dt);
  a.t = st.t;
  a.step = st.y;
  const linsys::StepData sp =
      linsys::StepResponse(a.plant_informed, setup.step_t_final, setup.step_dt);
  a.step.emplace_back(sp.y.col(0).data(), sp.y.col(0).data() + sp.y.rows());

  StepMetricsAndDelays(a);
  return a;
}

namespace {

// step metrics of every model (exact and sampled) and the seed's delay
// measure
void StepMetricsAndDelays(Analysis& a) {
  const AnalysisSetup& setup = a.setup;
  // the models as AttitudeStep builds them
  const linsys::AttitudeChain& ch = a.chain;
  StateSpace second = ch.second_design_output;
  second.c = second.c.topRows(1).eval();
  second.d = second.d.topRows(1).eval();
  StateSpace bal = ch.second_balanced;
  bal.c = bal.c.topRows(1).eval();
  bal.d = bal.d.topRows(1).eval();
  for (const StateSpace& m :
       {ch.outer_ss, ch.first_balanced, Averaged(ch.first_avg), second, bal,
        a.plant_informed}) {
    a.step_metrics.push_back(SafeStepInfo(m));
  }

  // MATLAB's stepinfo on the sampled step() response
  const linsys::StepData sd =
      linsys::StepResponse(ch.outer_ss, 12.0, setup.stepinfo_sample_dt);
  std::vector<double> y(sd.t.size());
  for (size_t i = 0; i < y.size(); ++i)
    y[i] = sd.y(static_cast<Eigen::Index>(i), 0);
  a.outer_step_sampled = linsys::StepMetricsFromSamples(sd.t, y, 1.0);

  // the seed's delay measure on a fine grid (independent of plot.bode_points)
  const std::vector<double> wf = linsys::LogSpace(1e-2, 1e3, 5001);
  const linsys::AttitudeModelSeries bf = linsys::AttitudeBode(ch, wf);
  a.delay_truncated = linsys::MaxDelayDifference(bf.bode[0], bf.bode[1]);
  a.delay_averaged = linsys::MaxDelayDifference(bf.bode[0], bf.bode[2]);
  a.delay_second = linsys::MaxDelayDifference(bf.bode[0], bf.bode[3]);
}

}  // namespace

double ModelStepAt(const Analysis& a, int i, double x) {
  const std::vector<double>& t = a.t;
  const std::vector<double>& y = a.step[i];
  if (x <= t.front()) return y.front();
  if (x >= t.back()) return y.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const size_t k = static_cast<size_t>(it - t.begin());
  const double u = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + u * (y[k] - y[k - 1]);
}

double CrossingTime(const std::vector<double>& t, const std::vector<double>& y,
                    double level) {
  for (size_t k = 1; k < t.size() && k < y.size(); ++k) {
    if (y[k] >= level && y[k - 1] < level) {
      return t[k - 1] +
             (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]);
    }
  }
  return NAN;
}

}  // namespace pg::att
