#include "experiments/swarm_flight/swarm.h"

#include <cmath>

#include "src/io/provenance.h"
#include "src/sim/error.h"

namespace pg {

namespace {

ParamBinding<FormationSpec> FormationParams() {
  using F = FormationSpec;
  ParamBinding<F> b;
  b.Bind("swarm.n", &F::n, "", {1, 256}, "number of Crazyflies");
  b.Bind("formation.pattern", &F::pattern, {"circle", "grid"},
         "circle: rotating ring; grid: swaying grid");
  b.Bind("formation.height_m", &F::height, "m", {0.2, 5.0}, "flight height");
  b.Bind("formation.radius_m", &F::radius, "m", {0.0, 20.0},
         "ring radius (0: smallest safe)");
  b.Bind("formation.spacing_m", &F::spacing, "m", {0.2, 5.0}, "grid spacing");
  b.Bind("formation.speed_m_s", &F::speed, "m/s", {0.0, 1.0},
         "speed along the moving pattern");
  return b;
}

ParamBinding<cf::RadioConfig> RadioParams() {
  ParamBinding<cf::RadioConfig> b;
  b.Bind("radio.latency_s", &cf::RadioConfig::latency_s, "s", {0.0, 0.5},
         "one-way radio latency");
  b.Bind("radio.loss", &cf::RadioConfig::loss, "", {0.0, 1.0},
         "packet loss probability");
  return b;
}

}  // namespace

ParamBinding<SwarmSetup> SwarmParams() {
  using S = SwarmSetup;
  ParamBinding<S> b;
  b.Include(&S::formation, FormationParams());
  b.Include(&S::plant, cf::PlantParamBlock().Only({"crazyflie.mass_kg"}));
  b.Bind("schedule.takeoff_s", &S::takeoff_s, "s", {0.5, 10.0},
         "take-off duration");
  b.Bind("schedule.move_s", &S::move_s, "s", {0.0, 60.0},
         "transfer to the formation (0: longest path at 0.5 m/s, >= 2 s)");
  b.Bind("schedule.land_s", &S::land_s, "s", {0.5, 10.0}, "landing duration");
  b.Include(&S::positioning, cf::PositioningParamBlock());
  b.Include(&S::radio, RadioParams());
  b.Include(&S::aero, cf::AeroParamBlock());
  b.Include(&S::sim, SimParamBlock().Only({"sim.timestep_s"}));
  b.Renamed("swarm.mass", "crazyflie.mass_kg")
      .Renamed("formation.height", "formation.height_m")
      .Renamed("formation.radius", "formation.radius_m")
      .Renamed("formation.spacing", "formation.spacing_m")
      .Renamed("formation.speed", "formation.speed_m_s")
      .Renamed("sim.timestep", "sim.timestep_s");
  return b;
}

void ValidateSwarmParams(const ParamSet& p) {
  // the physics step must divide the firmware's 1 ms tick (and so the
  // 10 ms radio period of the host script)
  const double dt = p.GetDouble("sim.timestep_s");
  const double ratio = 0.001 / dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    throw Error("parameter 'sim.timestep_s': " + FormatReadable(dt, 6) +
                " s does not divide the firmware's 1 ms tick (use 0.001 / k "
                "for a whole k, e.g. 0.0005 or 0.00025)");
  }
}

SwarmScript::SwarmScript(const SwarmSetup& setup, const Formation& formation,
                         std::vector<cf::CrazyflieFirmware*> drones)
    : setup_(setup), formation_(formation), drones_(std::move(drones)) {}

Vec3 SwarmScript::Reference(int i, double t) const {
  // sim time accumulates rounding: phase boundaries get 1 ns of slack
  const double t0 = setup_.formation_start();
  if (t < t0 - 1e-9 || t >= setup_.land_start() - 1e-9) return {NAN, NAN, NAN};
  return formation_.Target(i, std::max(0.0, t - t0));
}

void SwarmScript::Compute(const mjModel*, mjData* d) {
  const double t = d->time;
  const double h = setup_.formation.height;
  const int n = static_cast<int>(drones_.size());
  // phase changes are one-off high-level commands
  if (phase_ == 0) {
    for (auto* f : drones_) f->commander().takeoff(h, setup_.takeoff_s);
    phase_ = 1;
  }
  if (phase_ == 1 && t >= setup_.takeoff_s + 0.5 - 1e-9) {
    for (int i = 0; i < n; ++i) {
      const Vec3 p = formation_.Target(i, 0.0);
      drones_[i]->commander().go_to(p[0], p[1], p[2], 0.0, setup_.move_s);
    }
    phase_ = 2;
  }
  if (phase_ >= 2 && phase_ < 4 && t >= setup_.land_start() - 1e-9) {
    for (auto* f : drones_) {
      f->commander().stop_streaming();
      f->commander().land(0.0, setup_.land_s);
    }
    phase_ = 4;
  }
  // formation phase: stream position set-points like a cflib loop
  if (phase_ >= 2 && phase_ < 4 && t >= setup_.formation_start() - 1e-9) {
    phase_ = 3;
    for (int i = 0; i < n; ++i) {
      const Vec3 p = Reference(i, t);
      drones_[i]->commander().send_position_setpoint(p[0], p[1], p[2], 0.0);
    }
  }
}

double TransferTime(const SwarmSetup& s, const Formation& f) {
  if (s.move_s > 0) return s.move_s;
  const std::vector<Vec3> floor =
      cf::FloorGrid(s.formation.n, s.formation.spacing);
  double longest = 0;
  for (int i = 0; i < s.formation.n; ++i) {
    const Vec3 p = f.Target(i, 0.0);
    longest =
        std::max(longest, std::hypot(p[0] - floor[i][0], p[1] - floor[i][1]));
  }
  return std::max(2.0, longest / 0.5);
}

SwarmFlight::SwarmFlight(const SwarmSetup& setup)
    : setup_(setup), formation_(setup.formation) {
  setup_.move_s = TransferTime(setup, formation_);
  cf::SwarmSpec spec;
  spec.name = "swarm";
  spec.model.mass = setup.plant.mass_kg;
  spec.model.timestep = setup.sim.timestep_s;
  spec.model.visuals = setup.visuals;
  spec.plant = cf::PlantKind::kLean;
  const int n = setup.formation.n;
  const std::vector<Vec3> floor = cf::FloorGrid(n, setup.formation.spacing);
  for (int i = 0; i < n; ++i) {
    cf::DroneSpec d;
    d.pos = {floor[i][0], floor[i][1], cf::kRestHeight};
    // a colour wheel, so drones can be told apart in the video
    const double hue = static_cast<double>(i) / n;
    d.led_rgba = {0.5 + 0.5 * std::cos(6.2832 * hue),
                  0.5 + 0.5 * std::cos(6.2832 * (hue - 1.0 / 3)),
                  0.5 + 0.5 * std::cos(6.2832 * (hue - 2.0 / 3)), 1.0};
    spec.model.drones.push_back(d);
  }
  spec.firmware.period_s = setup.sim.timestep_s;
  spec.firmware.positioning = setup.positioning;
  spec.firmware.radio = setup.radio;
  spec.seed = setup.seed;
  spec.aero = setup.aero;
  swarm_ = std::make_unique<cf::Swarm>(spec);
  // the host script runs before the firmware
  script_ =
      std::make_shared<SwarmScript>(setup_, formation_, swarm_->firmwares());
  swarm_->sim().AddController(script_);
  swarm_->Start();
}

}  // namespace pg
