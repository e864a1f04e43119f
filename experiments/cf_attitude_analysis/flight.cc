#include "experiments/cf_attitude_analysis/flight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <numbers>
#include <utility>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "controllers/crazyflie/thrust_map.h"
#include "experiments/cf_attitude_analysis/analysis.h"
#include "src/io/csv_log.h"
#include "src/linsys/step_stream.h"
#include "src/render/recorder.h"
#include "src/run/run_loop.h"
#include "src/sim/error.h"
#include "src/sim/model.h"
#include "src/sim/simulation.h"

namespace pg::att {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// the host's command for the current phase (streamed by the radio)
void SendRoll(cf::Commander& cmd, const FlightSetup& s, double roll_deg) {
  if (s.path == "thrust") {
    // feed-forward thrust that keeps the vertical force at m g when tilted
    const double f =
        s.mass * cf::kGravity / (4.0 * std::cos(roll_deg * kDegToRad));
    cmd.send_setpoint(roll_deg, 0.0, 0.0, cf::ThrustToPwm(f));
  } else {
    cmd.send_zdistance_setpoint(roll_deg, 0.0, 0.0, s.hover_z);
  }
}

}  // namespace

ParamBinding<FlightSetup> FlightParams() {
  using F = FlightSetup;
  ParamBinding<F> b;
  b.Bind("flight.hover_z_m", &F::hover_z, "m", {0.1, 5.0},
         "hover height (start and held)");
  b.Bind("flight.step_time_s", &F::step_time, "s", {0.0, 1e4},
         "time of the roll set-point step");
  b.Bind("flight.roll_step_deg", &F::roll_step_deg, "deg", {-20.0, 20.0},
         "roll set-point step");
  b.Include(&F::sim, SimParamBlock().Only({"sim.timestep_s"}));
  b.Bind("flight.setpoint_path", &F::path, {"zdistance", "thrust"},
         "zdistance: send_zdistance_setpoint (height held); thrust: "
         "send_setpoint with feed-forward hover thrust");
  b.Include(&F::positioning, cf::PositioningParamBlock());
  b.Include(&F::log, LogParamBlock());
  b.Bind("camera.distance_m", &F::camera_distance, "m", {0.1, 10.0},
         "tracking camera distance");
  b.Bind("camera.azimuth_deg", &F::camera_azimuth, "deg", {-360.0, 360.0},
         "tracking camera azimuth (0 looks along +x: roll is seen)");
  b.Bind("camera.elevation_deg", &F::camera_elevation, "deg", {-90.0, 90.0},
         "tracking camera elevation");
  b.Renamed("flight.hover_z", "flight.hover_z_m")
      .Renamed("flight.step_time", "flight.step_time_s")
      .Renamed("flight.timestep", "sim.timestep_s")
      .Renamed("flight.positioning_noise", "positioning.noise")
      .Renamed("camera.distance", "camera.distance_m")
      .Renamed("camera.azimuth", "camera.azimuth_deg")
      .Renamed("camera.elevation", "camera.elevation_deg");
  return b;
}

FlightSetup FlightSetupFromParams(const ParamSet& p, const cf::CascadeGains& g,
                                  double mass, double motor_tau) {
  FlightSetup s = FlightParams().Read(p);
  if (s.roll_step_deg == 0.0)
    throw pg::Error("parameter 'flight.roll_step_deg': must not be 0");
  // the firmware runs its 1 ms tick in whole physics steps
  const double ticks = 0.001 / s.sim.timestep_s;
  if (std::abs(ticks - std::round(ticks)) > 1e-9 * ticks) {
    throw pg::Error(
        "parameter 'sim.timestep_s': " + FormatDouble(s.sim.timestep_s) +
        " s does not divide the firmware's 1 ms tick; use 0.001, "
        "0.0005, 0.00025, ...");
  }
  s.gains = g;
  s.mass = mass;
  s.motor_tau = motor_tau;
  return s;
}

namespace {

// One Crazyflie at the hover height through the swarm builder: the full
// plant (filter actuators, sensors), the firmware with the experiment's
// own positioning and radio seeds, the motors' lag states at hover thrust.
cf::SwarmSpec FlightSpec(const FlightSetup& s, std::uint64_t seed) {
  cf::SwarmSpec spec;
  spec.name = "cf_attitude_analysis";
  spec.model.drones = {
      cf::DroneSpec{{0.0, 0.0, s.hover_z}, 0.0, cf::LedColour(0)}};
  spec.model.mass = s.mass;
  spec.model.timestep = s.sim.timestep_s;
  spec.model.motor_tau = s.motor_tau;
  spec.plant = cf::PlantKind::kFull;
  spec.firmware.period_s = s.sim.timestep_s;
  spec.firmware.gains = s.gains;
  spec.firmware.positioning = s.positioning;
  spec.firmware.positioning.seed = seed * 2 + 1;
  spec.firmware.radio.seed = seed * 2 + 2;
  spec.stream_seeds = false;
  return spec;
}

void SpinUp(cf::Swarm& swarm, double mass) {
  const mjModel* m = swarm.model();
  mjData* d = swarm.sim().data();
  if (m->na == 0) return;
  for (int k = 1; k <= 4; ++k) {
    const int a = RequireId(m, mjOBJ_ACTUATOR, cf::MotorName(0, k), "flight");
    d->act[a - (m->nu - m->na)] = mass * cf::kGravity / 4.0;
  }
}

// After every step: the sample (with the set-point that acted during the
// step) to flight.csv, the step response from its onset to
// step_comparison.csv, and the statistics the metrics need.
class FlightObserver : public Observer {
 public:
  FlightObserver(const FlightSetup& s, const Analysis& a, RunContext& ctx,
                 cf::Swarm& swarm, FlightResult& r)
      : s_(s),
        a_(a),
        swarm_(swarm),
        r_(r),
        log_(ctx.folder.Path("flight.csv"),
             {"t_s", "roll_setpoint_deg", "roll_deg", "pitch_deg", "yaw_deg",
              "roll_rate_dps", "x_m", "y_m", "z_m", "pwm1", "pwm2", "pwm3",
              "pwm4"},
             s.log.decimation),
        step_log_(ctx.folder.Path("step_comparison.csv"), StepColumns()),
        step_(1.0, {0.1, 0.9}) {
    const mjModel* m = swarm.model();
    body_ = RequireId(m, mjOBJ_BODY, "cf0", "flight");
    root_ = m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, "cf0_root", "flight")];
    gyro_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, cf::SensorName(0, "gyro"),
                                    "flight")];
    r_.max_z_error = 0.0;
  }
  void Observe(Simulation& sim) override {
    const FlightSample f = Sample(sim);
    ++r_.samples;
    r_.max_z_error = std::max(r_.max_z_error, std::abs(f.z - s_.hover_z));
    log_.Log({f.t, f.roll_sp, f.roll, f.pitch, f.yaw, f.roll_rate, f.x, f.y,
              f.z, f.pwm[0], f.pwm[1], f.pwm[2], f.pwm[3]});
    r_.trace.Add({f.t, f.roll_sp, f.roll, f.pitch, f.y, f.z});
    Step(f);
    KeepTail(f);
    last_ = f;
  }
  void Finish(Simulation&) override;
  const FlightSample& last() const { return last_; }

 private:
  static std::vector<std::string> StepColumns() {
    std::vector<std::string> cols{"t_since_step_s", "flight_roll_deg"};
    for (int i = 0; i < kModelCount; ++i) cols.push_back(ModelKey(i) + "_deg");
    return cols;
  }
  FlightSample Sample(const Simulation& sim) const;
  void Step(const FlightSample& f);
  void AddStep(const FlightSample& f);
  void KeepTail(const FlightSample& f);

  const FlightSetup& s_;
  const Analysis& a_;
  cf::Swarm& swarm_;
  FlightResult& r_;
  CsvLog log_, step_log_;
  linsys::StepMetricsStream step_;
  int body_ = -1, root_ = -1, gyro_ = -1;
  bool have_prev_ = false;
  FlightSample prev_, last_;
  std::deque<std::pair<double, double>> tail_;  // (t, roll) of the last 0.1 s
  std::vector<double> row_;
};

FlightSample FlightObserver::Sample(const Simulation& sim) const {
  const mjData* d = sim.data();
  const cf::CrazyflieFirmware& fw = swarm_.firmware(0);
  FlightSample f;
  f.t = sim.step_time();
  f.roll_sp = fw.setpoint().roll_deg;
  const auto eul = cf::QuatToEulerDeg(d->qpos + root_ + 3);
  f.roll = eul[0];
  f.pitch = eul[1];
  f.yaw = eul[2];
  f.roll_rate = d->sensordata[gyro_] * kRadToDeg;
  f.x = d->xpos[3 * body_];
  f.y = d->xpos[3 * body_ + 1];
  f.z = d->xpos[3 * body_ + 2];
  f.pwm = fw.motor_pwm();
  return f;
}

// the onset is the first sample with a non-zero set-point; the response
// starts at the sample before it (the state before the new set-point acted)
void FlightObserver::Step(const FlightSample& f) {
  if (std::isnan(r_.step_onset) && f.roll_sp != 0.0) {
    r_.step_onset = f.t - s_.sim.timestep_s;
    if (have_prev_) AddStep(prev_);
  }
  if (!std::isnan(r_.step_onset)) AddStep(f);
  prev_ = f;
  have_prev_ = true;
}

void FlightObserver::AddStep(const FlightSample& f) {
  const double t = f.t - r_.step_onset, y = f.roll / s_.roll_step_deg;
  step_.Add(t, y);
  r_.step.Add({t, y});
  row_ = {t, s_.roll_step_deg * y};
  for (int i = 0; i < kModelCount; ++i) {
    row_.push_back(s_.roll_step_deg * ModelStepAt(a_, i, t));
  }
  step_log_.Log(row_);
}

void FlightObserver::KeepTail(const FlightSample& f) {
  tail_.emplace_back(f.t, f.roll);
  while (!tail_.empty() && !(tail_.front().first > f.t - 0.1)) {
    tail_.pop_front();
  }
}

// the metrics from the streamed statistics, as from the whole record
void FlightObserver::Finish(Simulation&) {
  log_.Close();
  step_log_.Close();
  r_.metrics.rise_time = r_.metrics.overshoot_pct = r_.metrics.settling_time =
      NAN;
  if (!std::isnan(r_.step_onset)) {
    r_.t10 = step_.Crossing(0);
    r_.t90 = step_.Crossing(1);
    try {
      r_.metrics = step_.Metrics();
      // still outside the 2 % band at the end: not settled within the flight
      if (std::abs(step_.last_y() - 1.0) > 0.02) r_.metrics.settling_time = NAN;
    } catch (const pg::Error&) {
      // the flight ended before the roll reached 90 %
    }
  }
  if (std::isnan(r_.step_onset)) return;
  double sum = 0;
  int n = 0;
  for (auto it = tail_.rbegin(); it != tail_.rend(); ++it) {
    sum += it->second;
    ++n;
  }
  if (n > 0) r_.final_roll_deg = sum / n;
}

}  // namespace

FlightResult FlyRollStep(const FlightSetup& s, const Analysis& analysis,
                         RunContext& ctx) {
  cf::Swarm swarm(FlightSpec(s, ctx.seed));
  SpinUp(swarm, s.mass);
  swarm.Start();
  FlightResult r;
  r.hover_pwm = cf::HoverPwm(s.mass, cf::kGravity);
  cf::Commander& cmd = swarm.firmware(0).commander();
  const double half = 0.5 * s.sim.timestep_s;
  bool stepped = s.step_time <= half;  // a step at t = 0 acts from the start
  SendRoll(cmd, s, stepped ? s.roll_step_deg : 0.0);
  RunLoop loop(swarm.sim(),
               {ctx.duration, "cf_attitude_analysis flight", ctx.progress});
  auto obs = std::make_shared<FlightObserver>(s, analysis, ctx, swarm, r);
  loop.Add(obs);
  Recorder* video = nullptr;  // owned by the loop
  if (ctx.video) {
    auto recorder = std::make_unique<Recorder>(
        swarm.model(), ctx.folder.Path("cf_attitude_step.mp4"),
        VideoOptionsFromParams(ctx.params),
        std::vector<CameraView>{CameraView::Tracking(
            "cf0", s.camera_distance, s.camera_azimuth, s.camera_elevation)});
    video = recorder.get();
    loop.Record(std::move(recorder), [obs] {
      char line[96];
      std::snprintf(line, sizeof(line),
                    "roll set-point %.1f deg, roll %.2f deg",
                    obs->last().roll_sp, obs->last().roll);
      return std::vector<std::string>{
          "Crazyflie firmware cascade, MuJoCo plant", line};
    });
  }
  // the host sends the step once its time has come (before the next step)
  loop.Add([&](Simulation& sim) {
    if (!stepped && sim.time() >= s.step_time - half) {
      SendRoll(cmd, s, s.roll_step_deg);
      stepped = true;
    }
  });
  r.completed = !loop.Run().interrupted;
  if (video) r.video_frames = video->frames();
  return r;
}

}  // namespace pg::att
