// The real-plant check of cf_attitude_analysis: one Crazyflie in MuJoCo with
// the firmware cascade (motor lag, full inertia, 500 Hz loops), hovering,
// then given a roll set-point step through the commander; built with the
// swarm builder (controllers/crazyflie/swarm_builder.h). Logs the measured
// roll to flight.csv and films the flight.
#ifndef PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_FLIGHT_H_
#define PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_FLIGHT_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/estimator.h"
#include "src/io/experiment.h"
#include "src/io/param_binding.h"
#include "src/io/shared_params.h"
#include "src/io/trace.h"
#include "src/linsys/step_metrics.h"

namespace pg::att {

struct FlightSetup {
  double hover_z = 1.0;    // m, start and held height
  double step_time = 0.5;  // s, when the roll step is sent
  double roll_step_deg = 10.0;
  SimParams sim;             // physics step (Euler)
  double mass = 0.027;       // kg
  double motor_tau = 0.072;  // s
  // "zdistance": send_zdistance_setpoint (roll set-point, height held);
  // "thrust": send_setpoint with the hover PWM over cos(roll) (no height loop)
  std::string path = "zdistance";
  cf::PositioningConfig positioning;  // its seed comes from --seed
  cf::CascadeGains gains;
  LogParams log;
  double camera_distance = 0.35, camera_azimuth = 0.0, camera_elevation = -10.0;
};

// flight.*, sim.timestep_s, positioning.*, log.*, camera.*
ParamBinding<FlightSetup> FlightParams();
FlightSetup FlightSetupFromParams(const ParamSet& p, const cf::CascadeGains& g,
                                  double mass, double motor_tau);

struct FlightSample {
  double t = 0;
  double roll_sp = 0;  // firmware attitude set-point in use, deg
  double roll = 0, pitch = 0, yaw = 0;  // true attitude, deg (right-handed)
  double roll_rate = 0;                 // gyro x, deg/s
  double x = 0, y = 0, z = 0;           // m
  std::array<double, 4> pwm{};
};

// What the analysis needs of a flight, in memory bounded whatever its
// length: the samples go to flight.csv (and the step response to
// step_comparison.csv) as they come; the step metrics are streamed
// (linsys::StepMetricsStream) and the plots keep a BoundedTrace.
struct FlightResult {
  std::int64_t samples = 0;  // physics steps flown
  double step_onset = NAN;  // s, first tick the firmware used the new set-point
  double hover_pwm = 0;
  bool completed = false;  // false if interrupted
  std::int64_t video_frames = 0;
  // roll response after the onset, normalised by the step (t from onset):
  // t10, t90 (first crossings of 0.1 and 0.9) and the step metrics
  double t10 = NAN, t90 = NAN;
  linsys::StepMetrics metrics;  // NaN when the step was not reached
  double final_roll_deg = NAN;  // mean over the last 0.1 s
  double max_z_error = NAN;     // m, over the whole flight
  // for the plots: {t since onset, normalised roll} and {t, roll set-point,
  // roll, pitch, y, z} (every row of a short flight)
  BoundedTrace step{2};
  BoundedTrace trace{6};
};

struct Analysis;

// Flies `setup` for ctx.duration seconds on the run loop; writes
// flight.csv, step_comparison.csv (the flight's roll after the onset beside
// every model of `analysis`) and (unless --no-video) cf_attitude_step.mp4
// into ctx.folder.
FlightResult FlyRollStep(const FlightSetup& setup, const Analysis& analysis,
                         RunContext& ctx);

}  // namespace pg::att

#endif  // PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_FLIGHT_H_
