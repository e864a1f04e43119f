// The analytic side of cf_attitude_analysis: the seed 000 attitude chain
// (src/linsys/attitude_chain.h) built from the experiment's parameters, its
// Bode and step data, and a "plant-informed" variant of the same cascade
// that keeps what the seed abstracts away (the Crazyflie's PWM-to-angular-
// acceleration gain, the 72 ms motor lag and the loop delay).
#ifndef PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_ANALYSIS_H_
#define PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_ANALYSIS_H_

#include <complex>
#include <string>
#include <vector>

#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/param_blocks.h"
#include "src/io/param_binding.h"
#include "src/linsys/attitude_chain.h"

namespace pg::att {

struct AnalysisSetup {
  // the seed's chain, with the seed's hand-carried rounding
  linsys::AttitudeChainParams chain = [] {
    linsys::AttitudeChainParams c;
    c.seed_rounding = true;
    return c;
  }();
  // plant-informed model (and the flight): mass for the hover PWM, motor lag
  cf::PlantParams crazyflie;
  double loop_delay = 0.002;  // s, first-order Pade
  // plot grids
  double w_min = 0.01, w_max = 1000.0;  // rad/s
  int bode_points = 400;
  double step_t_final = 3.0, step_dt = 0.001;  // s
  // MATLAB step() sample time used for the "sampled" stepinfo rows
  double stepinfo_sample_dt = 0.0075;  // s
};

// gains.*, analysis.*, lqr.*, crazyflie.mass_kg / motor_tau_s, plot.*
ParamBinding<AnalysisSetup> AnalysisParams();
// AnalysisParams().Read(p), checking the Bode range
AnalysisSetup AnalysisSetupFromParams(const ParamSet& p);

// The firmware gains of `setup` put into the cascade the flight runs.
cf::CascadeGains FirmwareGains(const AnalysisSetup& setup);

// Roll dynamics of the real airframe around hover, linearised:
// roll acceleration [deg/s^2] per roll-PID output count [PWM].
struct RollPlant {
  double hover_pwm = 0;       // PWM per motor at hover
  double thrust_slope = 0;    // dF/dPWM at hover, N per count
  double torque_per_pwm = 0;  // roll torque per roll-PID count, N m
  double inv_inertia_xx = 0;  // (I^-1)_xx of the full tensor, 1/(kg m^2)
  double gain_deg = 0;        // deg/s^2 per count (the seed assumes 1)
};
RollPlant CrazyflieRollPlant(double mass);

// Rate / rate set-point (inner loop) and angle / angle set-point (outer
// loop) of the cascade with rate = gain/s * lag * delay * u.
linsys::TransferFunction PlantInformedInner(
    const linsys::AttitudeChainParams& c, double gain, double motor_tau,
    double loop_delay);
linsys::TransferFunction PlantInformedLoop(const linsys::AttitudeChainParams& c,
                                           double gain, double motor_tau,
                                           double loop_delay);

// Models plotted: the five of AttitudeBode/AttitudeStep, then the
// plant-informed loop.
inline constexpr int kModelCount = linsys::kAttitudeModelCount + 1;
inline constexpr int kPlantInformed = linsys::kAttitudeModelCount;
std::string ModelName(int index);
// a short column name for CSVs
std::string ModelKey(int index);

struct Analysis {
  AnalysisSetup setup;
  linsys::AttitudeChain chain;
  RollPlant plant;
  linsys::StateSpace plant_informed;  // angle / set-point, canonical form
  std::vector<std::complex<double>> plant_inner_poles;  // rate loop poles
  // step metrics of each model (exact, StepInfo)
  std::vector<linsys::StepMetrics> step_metrics;
  // MATLAB-like stepinfo of the outer loop on the sampled response
  linsys::StepMetrics outer_step_sampled;
  // which missing effect moves the step: gain only, lag only, gain and lag
  linsys::StepMetrics gain_only, lag_only, gain_and_lag;
  // the seed's "max difference in time delay" (s) of the 1st-order models
  double delay_truncated = 0, delay_averaged = 0, delay_second = 0;
  // plot data, one entry per model
  std::vector<double> w;
  std::vector<linsys::BodeData> bode;
  std::vector<double> t;
  std::vector<std::vector<double>> step;
};

Analysis RunAnalysis(const AnalysisSetup& setup);

// Model i's unit step (Analysis::step[i]) at time t: linear interpolation,
// held at the ends.
double ModelStepAt(const Analysis& a, int i, double t);

// First time y crosses `level` (linear interpolation), NaN if never.
double CrossingTime(const std::vector<double>& t, const std::vector<double>& y,
                    double level);

}  // namespace pg::att

#endif  // PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_ANALYSIS_H_
