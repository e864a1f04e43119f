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

ParamBinding<cf::FormationSchedule> ScheduleParams() {
  using F = cf::FormationSchedule;
  ParamBinding<F> b;
  b.Bind("schedule.takeoff_s", &F::takeoff_s, "s", {0.5, 10.0},
         "take-off duration");
  b.Bind("schedule.move_s", &F::move_s, "s", {0.0, 60.0},
         "transfer to the formation (0: longest path at 0.5 m/s, >= 2 s)");
  b.Bind("schedule.land_s", &F::land_s, "s", {0.5, 10.0}, "landing duration");
  return b;
}

}  // namespace

ParamBinding<SwarmSetup> SwarmParams() {
  using S = SwarmSetup;
  ParamBinding<S> b;
  b.Include(&S::formation, FormationParams());
  b.Include(&S::plant, cf::PlantParamBlock().Only({"crazyflie.mass_kg"}));
  b.Include(&S::schedule, ScheduleParams());
  b.Include(&S::positioning, cf::PositioningParamBlock());
  b.Include(&S::radio, RadioParams());
  b.Include(&S::aero, cf::AeroParamBlock());
  b.Include(&S::engine, cf::EngineParamBlock());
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

SwarmFlight::SwarmFlight(const SwarmSetup& setup)
    : setup_(setup), formation_(setup.formation) {
  setup_.schedule.move_s = cf::TransferTime(setup.schedule, formation_);
  const int n = setup.formation.n;
  const std::vector<Vec3> floor = cf::FloorGrid(n, setup.formation.spacing);
  std::vector<cf::DroneSpec> drones(n);
  for (int i = 0; i < n; ++i) {
    drones[i].pos = {floor[i][0], floor[i][1], cf::kRestHeight};
    drones[i].led_rgba = cf::WheelColour(i, n);  // told apart in the video
  }
  cf::SwarmSpec spec =
      cf::LeanFirmwareSwarm("swarm", drones, setup.plant.mass_kg,
                            setup.sim.timestep_s, setup.visuals);
  spec.firmware.positioning = setup.positioning;
  spec.firmware.radio = setup.radio;
  spec.seed = setup.seed;
  spec.aero = setup.aero;
  cf::ApplyEngine(setup.engine, spec);
  swarm_ = std::make_unique<cf::Swarm>(spec);
  // the host script runs before the firmware
  script_ = std::make_shared<cf::FormationScript>(setup_.schedule, formation_,
                                                  swarm_->firmwares());
  swarm_->sim().AddController(script_);
  swarm_->Start();
}

}  // namespace pg
