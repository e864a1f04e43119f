#include "experiments/cf_sysid/flights.h"

#include <cmath>
#include <numbers>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/pwm_motors.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/io/interrupt.h"
#include "src/sim/model.h"
#include "src/sim/simulation.h"

namespace pg::sysid {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// PWM of a per-motor thrust `f` [N] on the map {a, b, c}: the positive
// root of a p^2 + b p + c = f, in 0..65535
double PwmForThrust(const std::array<double, 3>& map, double f) {
  const double disc = map[1] * map[1] - 4.0 * map[0] * (map[2] - f);
  const double p = (-map[1] + std::sqrt(std::max(disc, 0.0))) / (2.0 * map[0]);
  return std::clamp(p, 0.0, cf::kPwmMax);
}

// the drone on `plant` at `z` through the swarm builder: the full plant,
// the firmware `fc` (its seeds as given) driving the PWM motors, the
// motors' lag states at the model's hover thrust; `truth` gets the plant
// as compiled
std::unique_ptr<cf::Swarm> MakeFlight(double z, const cf::FirmwareConfig& fc,
                                      const cf::PlantParams& plant,
                                      cf::PlantParams* truth) {
  cf::SwarmSpec spec;
  spec.name = "cf_sysid_flight";
  cf::ApplyPlantParams(plant, spec.model);
  spec.model.drones = {cf::DroneSpec{}};
  spec.model.drones[0].pos = {0.0, 0.0, z};
  spec.model.timestep = fc.period_s;
  spec.plant = cf::PlantKind::kFull;
  spec.firmware = fc;
  spec.stream_seeds = false;
  auto swarm = std::make_unique<cf::Swarm>(spec);
  const cf::CrazyflieFirmware* fw = &swarm->firmware(0);
  swarm->AddAfterFirmware(std::make_shared<cf::PwmMotorDriver>(
      0, fc.period_s, [fw] { return fw->motor_pwm(); }));
  swarm->Start();
  const mjModel* m = swarm->model();
  mjData* d = swarm->sim().data();
  *truth = cf::ModelPlantParams(m, 0);
  // the simulated world's initial state (not the host's knowledge)
  const double hover =
      PwmForThrust({truth->thrust_a, truth->thrust_b, truth->thrust_c},
                   truth->mass_kg * cf::kGravity / 4.0);
  const cf::PwmMotors motors(m, 0);
  motors.Command(d, {hover, hover, hover, hover});
  motors.Settle(m, d);
  mj_forward(m, d);
  return swarm;
}

double RollDeg(const mjData* d) {
  const double* q = d->qpos + 3;
  return cf::QuatToEulerDeg(q)[0];
}

}  // namespace

double AttitudeFlightConfig::ChirpLength() const {
  const double len = duration - chirp_tail - chirp_start;
  return len >= 2.0 * chirp_taper + 1.0 ? len : 0.0;
}

double AttitudeFlightConfig::SetpointAt(double t) const {
  if (t < chirp_start) {
    if (t >= step_times[3]) return 0.0;
    if (t >= step_times[2]) return -step_deg;
    if (t >= step_times[1]) return 0.0;
    if (t >= step_times[0]) return step_deg;
    return 0.0;
  }
  const double len = ChirpLength();
  const double tc = t - chirp_start;
  if (len <= 0.0 || tc >= len) return 0.0;
  // linear sweep f0 -> f1 with cosine fades at both ends
  const double phase =
      2.0 * std::numbers::pi *
      (chirp_f0 * tc + 0.5 * (chirp_f1 - chirp_f0) * tc * tc / len);
  double env = 1.0;
  if (tc < chirp_taper)
    env = 0.5 - 0.5 * std::cos(std::numbers::pi * tc / chirp_taper);
  if (len - tc < chirp_taper) {
    env = 0.5 - 0.5 * std::cos(std::numbers::pi * (len - tc) / chirp_taper);
  }
  return chirp_deg * env * std::sin(phase);
}

AttitudeRecord RunAttitudeFlight(const AttitudeFlightConfig& cfg) {
  cf::FirmwareConfig fc;
  fc.period_s = cfg.timestep;
  fc.positioning.noise = false;  // attitude mode: positions are not used
  AttitudeRecord r;
  const auto swarm = MakeFlight(1.0, fc, cfg.plant, &r.truth);
  Simulation* sim = &swarm->sim();
  cf::CrazyflieFirmware* fw = &swarm->firmware(0);
  const mjModel* m = sim->model();
  mjData* d = sim->data();
  std::unique_ptr<Recorder> video;
  if (cfg.video != nullptr) {
    video =
        std::make_unique<Recorder>(m, cfg.video_path, *cfg.video,
                                   std::vector<CameraView>{CameraView::Tracking(
                                       "cf0", 0.6, 180.0, -10.0)});
  }
  const double weight = cfg.trim_mass_kg * cf::kGravity;
  const double steps_end = std::min(cfg.StepsEnd(), cfg.duration);
  while (sim->time() < cfg.duration - 0.5 * sim->timestep()) {
    if (Interrupted()) break;
    const double t = sim->time();
    // host: roll set-point, thrust trimmed so that the vertical thrust
    // stays the weight
    const double sp = cfg.SetpointAt(t);
    const double thrust =
        PwmForThrust(cfg.trim_map, weight / (4.0 * std::cos(sp * kDeg)));
    fw->commander().send_setpoint(sp, 0.0, 0.0, thrust);
    // row: the state at t and the set-point the firmware used from t on
    r.t.push_back(t);
    r.roll.push_back(RollDeg(d));
    r.x.push_back(d->qpos[0]);
    r.y.push_back(d->qpos[1]);
    r.z.push_back(d->qpos[2]);
    sim->Step();
    r.roll_sp.push_back(fw->setpoint().roll_deg);
    if (video && sim->time() <= steps_end + 1e-9) {
      char line[96];
      std::snprintf(line, sizeof(line),
                    "roll set-point %+.2f deg, roll %+.2f deg",
                    r.roll_sp.back(), RollDeg(d));
      video->Observe(m, d, {line});
    }
  }
  if (video) {
    video->Close();
    r.video_frames = video->frames();
  }
  return r;
}

std::shared_ptr<fit::StepInput> StepsFromRecord(const AttitudeRecord& r,
                                                double t_lo, double t_hi) {
  auto in = std::make_shared<fit::StepInput>();
  double prev = 0.0;
  bool first = true;
  for (size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < t_lo || r.t[i] >= t_hi) continue;
    if (first) {
      in->u0 = prev = r.roll_sp[i];
      first = false;
    } else if (r.roll_sp[i] != prev) {
      in->times.push_back(r.t[i]);
      in->levels.push_back(r.roll_sp[i]);
      prev = r.roll_sp[i];
    }
  }
  return in;
}

HoverRecord RunHoverFlight(const HoverFlightConfig& cfg) {
  cf::FirmwareConfig fc;
  fc.period_s = cfg.timestep;
  fc.positioning.noise = cfg.positioning_noise;
  fc.positioning.noise_std_m = cfg.positioning_sigma;
  fc.positioning.seed = cfg.seed;
  HoverRecord r;
  const auto swarm = MakeFlight(1.0, fc, cfg.plant, &r.truth);
  Simulation* sim = &swarm->sim();
  cf::CrazyflieFirmware* fw = &swarm->firmware(0);
  const mjData* d = sim->data();
  fw->commander().send_position_setpoint(0.0, 0.0, 1.0, 0.0);
  const auto every = static_cast<long>(std::llround(0.01 / cfg.timestep));
  long n = 0;
  while (sim->time() < cfg.duration - 0.5 * sim->timestep() && !Interrupted()) {
    sim->Step();
    if (++n % every == 0) {
      r.t.push_back(sim->time());
      r.pwm.push_back(fw->motor_pwm());
      r.z.push_back(d->qpos[2]);
    }
  }
  return r;
}

}  // namespace pg::sysid
