#include "experiments/formation/scenario.h"

#include <cmath>
#include <functional>
#include <tuple>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/formation/bearing.h"
#include "controllers/formation/henneberg.h"
#include "src/io/provenance.h"
#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg::formation_exp {
namespace {

using formation::Point2;

// the leaders' polygon: a squashed regular polygon (a regular triangle's
// two Gauss-Lucas roots coincide, so the ellipse keeps them apart)
std::vector<Point2> LeaderPolygon(int n, double radius) {
  std::vector<Point2> p;
  for (int k = 0; k < n; ++k) {
    const double a = 0.3 + 2 * M_PI * k / n;
    p.push_back({radius * std::cos(a), 0.7 * radius * std::sin(a)});
  }
  return p;
}

ParamBinding<formation::LeaderMotion> MotionBinding() {
  using M = formation::LeaderMotion;
  ParamBinding<M> b;
  b.Bind("containment.turn_rate_rad_s", &M::turn_rate_rad_s, "rad/s",
         {-1.0, 1.0}, "leaders' polygon rotation");
  b.Bind("containment.breathe_fraction", &M::breathe_fraction, "", {0.0, 0.5},
         "leaders' polygon scale 1 + f sin(w t)");
  b.Bind("containment.breathe_rate_rad_s", &M::breathe_rate_rad_s, "rad/s",
         {0.0, 2.0}, "w of the breathing");
  b.Bind("containment.drift_m_s", &M::drift_m_s, "m/s",
         "leaders' polygon drift velocity (x, y)");
  return b;
}

ParamBinding<formation::DoubleIntegratorGains> GainsBinding() {
  using G = formation::DoubleIntegratorGains;
  ParamBinding<G> b;
  b.Bind("accel.kp_m_s2", &G::kp_m_s2, "m/s^2", {0.0, 20.0},
         "k_p of law (5.6)");
  b.Bind("accel.kv_m_s", &G::kv_m_s, "m/s", {0.0, 20.0}, "k_v of law (5.6)");
  return b;
}

ParamBinding<formation::AccelAgentConfig> AccelBinding() {
  using A = formation::AccelAgentConfig;
  ParamBinding<A> b;
  b.Include(&A::gains, GainsBinding());
  b.Bind("accel.disk_m", &A::disk_m, "m", {0.0, 1.0},
         "radius of the leader's virtual disk (0: none)");
  b.BindVector(
      "accel.leader_velocity_m_s", "m/s",
      "the leader's constant velocity (x, y)",
      [](const A& a) {
        return std::vector<double>{a.leader_velocity.x(),
                                   a.leader_velocity.y()};
      },
      [](A& a, const std::vector<double>& v) {
        if (v.size() != 2) {
          throw Error("accel.leader_velocity_m_s: needs 2 numbers (x, y)");
        }
        a.leader_velocity = {v[0], v[1]};
      });
  b.Bind("accel.velocity_lead_s", &A::velocity_lead_s, "s", {0.01, 2.0},
         "velocity controller: v_ref = v + lead * u");
  b.Bind("accel.max_m_s2", &A::max_accel_m_s2, "m/s^2", {0.1, 9.0},
         "commanded accelerations are clipped to this norm");
  return b;
}

ParamBinding<cf::NdiParams> NdiBinding() {
  using N = cf::NdiParams;
  ParamBinding<N> b;
  b.Bind("ndi.k_1_s", &N::k_1_s, "1/s", {0.0, 2000.0},
         "first-order NDI gain K (eq. 5.21)");
  b.Bind("ndi.kp_1_s2", &N::kp_1_s2, "1/s^2", {0.0, 1e6},
         "second-order NDI Kp (eq. 5.27; seed 99000)");
  b.Bind("ndi.kd_1_s", &N::kd_1_s, "1/s", {0.0, 1e4},
         "second-order NDI Kd (seed 100)");
  b.Bind("ndi.r_rates", &N::r_rates, "", {1e-12, 1e6},
         "R's weight on the rate changes (seed 1e-5)");
  b.Bind("ndi.r_inputs", &N::r_inputs, "", {1e-12, 1e6},
         "R's weight on the attitude and thrust changes (seed 1e-6)");
  b.Bind("ndi.acc_lpf_hz", &N::acc_lpf_hz, "Hz", {0.0, 400.0},
         "accelerometer low-pass before the law (0: none; firmware 30)");
  b.Bind("ndi.altitude_hold", &N::altitude_hold,
         "seed remark 1: the firmware's z loop gives the thrust, the NDI "
         "thrust is ignored");
  b.Bind("ndi.average_rates", &N::average_rates,
         "seed step 4: NDI rates averaged with the attitude PID's");
  return b;
}

ParamBinding<cf::ImuNoiseConfig> ImuBinding() {
  using I = cf::ImuNoiseConfig;
  ParamBinding<I> b;
  b.Bind("imu.noise", &I::noise, "accelerometer white noise (BMI088)");
  b.Bind("imu.noise_density_ug", &I::density_ug, "", {0.0, 1e5},
         "accelerometer noise density [ug/sqrt(Hz)] (BMI088: 175)");
  b.Bind("imu.vibration", &I::vibration, "frame vibration from the rotors");
  b.Bind("imu.vibration_m_s2", &I::vibration_m_s2, "m/s^2", {0.0, 200.0},
         "vibration amplitude per rotor at hover");
  return b;
}

ParamBinding<formation::FormationSchedule> ScheduleBinding() {
  using S = formation::FormationSchedule;
  ParamBinding<S> b;
  b.Bind("schedule.height_m", &S::height_m, "m", {0.3, 3.0},
         "take-off height (planar formations fly at it)");
  b.Bind("schedule.takeoff_s", &S::takeoff_s, "s", {0.5, 10.0},
         "take-off duration");
  b.Bind("schedule.move_s", &S::move_s, "s", {0.5, 20.0},
         "move to the start positions");
  b.Bind("schedule.settle_s", &S::settle_s, "s", {0.0, 10.0},
         "hover before the law starts");
  b.Bind("schedule.land_s", &S::land_s, "s", {0.5, 10.0}, "landing duration");
  return b;
}

ParamBinding<cf::TelemetryConfig> TelemetryBinding() {
  using T = cf::TelemetryConfig;
  ParamBinding<T> b;
  b.Bind("telemetry.period_s", &T::period_s, "s", {0.001, 0.5},
         "log period of each drone's estimate to the host");
  b.Bind("telemetry.latency_s", &T::latency_s, "s", {0.0, 1.0},
         "downlink latency (fixed part)");
  b.Bind("telemetry.jitter_s", &T::jitter_s, "s", {0.0, 1.0},
         "downlink latency, uniform extra");
  b.Bind("telemetry.loss", &T::loss, "", {0.0, 0.99},
         "probability a log report is lost");
  return b;
}

ParamBinding<cf::RadioConfig> RadioBinding() {
  using R = cf::RadioConfig;
  ParamBinding<R> b;
  b.Bind("radio.latency_s", &R::latency_s, "s", {0.0, 1.0},
         "uplink (commands) latency, fixed part");
  b.Bind("radio.jitter_s", &R::jitter_s, "s", {0.0, 1.0},
         "uplink latency, uniform extra");
  b.Bind("radio.loss", &R::loss, "", {0.0, 0.99},
         "probability a command packet is lost");
  return b;
}

}  // namespace

ParamBinding<Config> ConfigBinding() {
  using C = Config;
  ParamBinding<C> b;
  b.Bind("formation.mode", &C::mode, {"bearing", "containment", "accel"},
         "bearing: law (3.6) on a rigid graph; containment: Gauss-Lucas; "
         "accel: law (5.6) on the seed's square through an acceleration "
         "controller");
  b.Bind("accel.controller", &C::accel_controller,
         {"tilt", "velocity", "ndi1", "ndi2"},
         "tilt: the seed's approach 1 (open loop); velocity: ours, closed on "
         "the velocity; ndi1, ndi2: the seed's NDI as firmware entries");
  b.Bind("accel.study", &C::accel_study, {"none", "causes", "sweep"},
         "none: one flight; causes: the cause table (each cause off in "
         "turn); sweep: vibration x latency, where the formation fails");
  b.Bind("accel.sweep_vibration_m_s2", &C::sweep_vibration_m_s2, "m/s^2",
         "sweep: range of imu.vibration_m_s2 (lo, hi)");
  b.Bind("accel.sweep_latency_s", &C::sweep_latency_s, "s",
         "sweep: range of telemetry.latency_s (lo, hi)");
  b.Bind("accel.sweep_points", &C::sweep_points, "", {2, 32},
         "sweep: values per range (the grid is points x points)");
  b.Bind("accel.study_seeds", &C::study_seeds, "", {1, 64},
         "studies: seeds per configuration (seed, seed + 1, ...)");
  b.Include(&C::ndi, NdiBinding());
  b.Include(&C::imu, ImuBinding());
  b.Include(&C::aero, cf::AeroParamBlock());
  b.Include(&C::engine, cf::EngineParamBlock());
  b.Bind("accel.side_m", &C::accel_side_m, "m", {0.3, 3.0},
         "side of the seed's square (d_21)");
  b.Include(&C::accel, AccelBinding());
  b.Bind("formation.shape", &C::shape,
         {"pair", "triangle", "square", "square_cycle", "tetrahedron",
          "octahedron", "cube", "cube_edges", "sphere"},
         "target formation (bearing mode)");
  b.Bind("formation.agents", &C::agents, "", {2, 64},
         "drones of the sphere formation (other shapes fix their count)");
  b.Bind("formation.size_m", &C::size_m, "m", {0.2, 5.0},
         "target size: farthest agent from the centroid");
  b.Bind("formation.gain_m_s", &C::gain_m_s, "m/s", {0.01, 1.0},
         "speed per unit of law (3.6): |v_i| <= gain |N_i|");
  b.Bind("formation.start_spread_m", &C::start_spread_m, "m", {0.2, 5.0},
         "random start positions within +-spread of the origin");
  b.Bind("formation.start", &C::start, {"random", "perturbed"},
         "random: uniform in +-spread; perturbed: the target scaled to the "
         "spread plus noise");
  b.Bind("formation.start_noise_m", &C::start_noise_m, "m", {0.0, 1.0},
         "perturbed starts: uniform noise per axis");
  b.Bind("formation.allow_nonrigid", &C::allow_nonrigid,
         "fly a graph that is not bearing rigid (Fig. 3.1's ambiguity)");
  b.Bind("containment.leaders", &C::leaders, "", {3, 12}, "leader drones");
  b.Bind("containment.followers", &C::followers, "", {1, 60},
         "follower drones");
  b.Bind("containment.levels", &C::levels, "", {1, 3},
         "placement levels (level k+1 splits each full triangle in 5)");
  b.Bind("containment.leader_radius_m", &C::leader_radius_m, "m", {0.3, 5.0},
         "leaders' polygon radius (x; y is 0.7 of it)");
  b.Bind("containment.root_choice", &C::root_choice, {"seed", "continuous"},
         "seed: root nearer the follower; continuous: nearer the last "
         "set-point");
  b.Include(&C::motion, MotionBinding());
  b.Include(&C::schedule, ScheduleBinding());
  b.Include(&C::telemetry, TelemetryBinding());
  b.Include(&C::radio, RadioBinding());
  b.Include(&C::positioning, cf::PositioningParamBlock());
  b.Include(&C::sim, SimParamBlock().Only({"sim.timestep_s"}));
  b.Include(&C::log, LogParamBlock());
  return b;
}

void Declare(ParamSet& p) {
  ConfigBinding().Declare(p);
  VideoParamBlock().Declare(p, VideoParams{true, 1280, 480});
  DebugParamBlock().Declare(p);
}

namespace {

// The formation a bearing run flies (throws naming the key).
formation::Formation TargetFormation(const Config& c) {
  formation::Formation f = formation::MakeFormation(
      c.shape, c.shape == "sphere" ? c.agents : 0, c.size_m);
  if (!c.allow_nonrigid) {
    formation::RequireBearingRigid(f.graph, f.target, f.dimension,
                                   "formation.shape");
  }
  return f;
}

}  // namespace

void Validate(const ParamSet& p) {
  const Config c = ConfigBinding().Read(p);
  const formation::FormationSchedule& s = c.schedule;
  const double law_s = p.GetDouble("run.duration_s") - s.Overhead();
  if (law_s < 1.0) {
    throw Error(
        "run.duration_s: " + FormatReadable(p.GetDouble("run.duration_s")) +
        " s leaves " + FormatReadable(law_s) +
        " s for the law after take-off, moves, settling and landing (" +
        FormatReadable(s.Overhead()) + " s); needs at least 1 s");
  }
  const double ticks = 0.001 / c.sim.timestep_s;
  if (std::abs(ticks - std::round(ticks)) > 1e-9) {
    throw Error("sim.timestep_s: " + FormatReadable(c.sim.timestep_s) +
                " s does not divide the firmware's 1 ms tick");
  }
  if (c.accel_study != "none" && c.mode != "accel") {
    throw Error("accel.study: '" + c.accel_study +
                "' needs formation.mode = accel (got '" + c.mode + "')");
  }
  for (const auto& [key, range, hi] :
       {std::tuple{"accel.sweep_vibration_m_s2", c.sweep_vibration_m_s2, 200.0},
        std::tuple{"accel.sweep_latency_s", c.sweep_latency_s, 1.0}}) {
    if (!(range[0] >= 0.0 && range[0] <= range[1] && range[1] <= hi)) {
      throw Error(std::string(key) + ": needs 0 <= lo <= hi <= " +
                  FormatReadable(hi) + ", got (" + FormatReadable(range[0]) +
                  ", " + FormatReadable(range[1]) + ")");
    }
  }
  if (c.mode == "bearing") {
    TargetFormation(c);
  } else if (c.mode == "accel") {
    if (c.accel.disk_m >= c.accel_side_m) {
      throw Error("accel.disk_m: the disk (" + FormatReadable(c.accel.disk_m) +
                  " m) must be smaller than accel.side_m (" +
                  FormatReadable(c.accel_side_m) + " m)");
    }
  } else {
    const int cap = formation::ContainmentCapacity(c.leaders, c.levels);
    const int below = formation::ContainmentCapacity(c.leaders, c.levels - 1);
    if (c.followers > cap || (c.levels > 1 && c.followers <= below)) {
      throw Error("containment.followers: " + std::to_string(c.followers) +
                  " followers do not fit containment.levels = " +
                  std::to_string(c.levels) + " over " +
                  std::to_string(c.leaders) + " leaders (" +
                  std::to_string(below + 1) + ".." + std::to_string(cap) + ")");
    }
  }
}

namespace {

// n start positions drawn by `draw(k, rng)` from the "starts" stream of the
// seed, each redrawn until it is 0.3 m from the earlier ones and 0.2 m
// from them in the horizontal (the drones take off from below their starts
// and land there: 0.2 m clears two 0.13 m rotor spans).
std::vector<std::array<double, 3>> Starts(
    int n, std::uint64_t seed, const char* key,
    const std::function<std::array<double, 3>(int, Rng&)>& draw) {
  Rng rng(StreamSeed(seed, "starts"));
  std::vector<std::array<double, 3>> p;
  for (int tries = 0; static_cast<int>(p.size()) < n; ++tries) {
    if (tries > 100000) {
      throw Error(std::string(key) + ": no start positions 0.3 m apart for " +
                  std::to_string(n) + " drones; enlarge it");
    }
    const std::array<double, 3> q = draw(static_cast<int>(p.size()), rng);
    bool apart = true;
    for (const auto& o : p) {
      apart &= std::hypot(q[0] - o[0], q[1] - o[1], q[2] - o[2]) >= 0.3 &&
               std::hypot(q[0] - o[0], q[1] - o[1]) >= 0.2;
    }
    if (apart) p.push_back(q);
  }
  return p;
}

}  // namespace

std::vector<std::array<double, 3>> Flight::BearingStarts(std::uint64_t seed) {
  const bool planar = formation_->dimension == 2;
  const double h = cfg_.schedule.height_m, spread = cfg_.start_spread_m;
  const double noise = cfg_.start_noise_m, scale = spread / cfg_.size_m;
  const formation::Positions& target = formation_->target;
  const bool random = cfg_.start == "random";
  return Starts(formation_->graph.agents(), seed, "formation.start_spread_m",
                [&](int k, Rng& rng) -> std::array<double, 3> {
                  if (random) {
                    const double z = rng.Uniform(-0.5, 0.5) * spread;
                    return {rng.Uniform(-spread, spread),
                            rng.Uniform(-spread, spread),
                            planar ? h : std::max(0.3, h + z)};
                  }
                  const Eigen::Vector3d& t = target[k];
                  const double z = scale * t.z() + rng.Uniform(-noise, noise);
                  return {scale * t.x() + rng.Uniform(-noise, noise),
                          scale * t.y() + rng.Uniform(-noise, noise),
                          planar ? h : std::max(0.3, h + z)};
                });
}

std::vector<std::array<double, 3>> Flight::ContainmentStarts(
    std::uint64_t seed) {
  const double h = cfg_.schedule.height_m;
  std::vector<std::array<double, 3>> p;
  for (const Point2& q : LeaderPolygon(cfg_.leaders, cfg_.leader_radius_m))
    p.push_back({q.x(), q.y(), h});
  // followers outside the polygon (as in the seed), beyond the middle of an
  // edge (edge k mod N, 0.6 m out, 0.35 m further per round), so that they
  // fly in between two leaders; the seed jitters each along its edge
  const std::vector<Point2> poly =
      LeaderPolygon(cfg_.leaders, cfg_.leader_radius_m);
  Rng rng(StreamSeed(seed, "starts"));
  for (int k = 0; k < cfg_.followers; ++k) {
    const int e = k % cfg_.leaders, round = k / cfg_.leaders;
    const Point2 a = poly[e], b = poly[(e + 1) % cfg_.leaders];
    const Point2 along = (b - a).normalized();
    const Point2 out(along.y(), -along.x());  // counter-clockwise polygon
    const Point2 q = 0.5 * (a + b) + (0.6 + 0.35 * round) * out +
                     rng.Uniform(-0.15, 0.15) * (b - a).norm() * along;
    p.push_back({q.x(), q.y(), h});
  }
  return p;
}

// The seed's square (Fig. 5.1, 0-indexed): leader 0, first follower 1 at
// g*_10 = [1, 0] (d_21 = side), 2 and 3 above them.
std::vector<formation::Vec2> SeedSquare(double side) {
  return {{side, 0}, {0, 0}, {0, side}, {side, side}};
}

std::vector<std::array<double, 3>> Flight::AccelStarts(std::uint64_t seed) {
  const std::vector<formation::Vec2> square = SeedSquare(cfg_.accel_side_m);
  const double noise = cfg_.start_noise_m, h = cfg_.schedule.height_m;
  return Starts(4, seed, "formation.start_noise_m",
                [&](int k, Rng& rng) -> std::array<double, 3> {
                  return {square[k].x() + rng.Uniform(-noise, noise),
                          square[k].y() + rng.Uniform(-noise, noise), h};
                });
}

std::shared_ptr<formation::AgentLaw> Flight::MakeBearingLaw(
    std::uint64_t seed, std::vector<std::array<double, 3>>& starts) {
  formation_ = std::make_unique<formation::Formation>(TargetFormation(cfg_));
  starts = BearingStarts(seed);
  formation::BearingAgentConfig bc;
  bc.gain_m_s = cfg_.gain_m_s;
  bc.planar = formation_->dimension == 2;
  bc.height_m = cfg_.schedule.height_m;
  bearing_ = std::make_shared<formation::BearingAgents>(
      formation_->graph,
      formation::TargetBearings(formation_->graph, formation_->target), bc);
  return bearing_;
}

std::shared_ptr<formation::AgentLaw> Flight::MakeAccelLaw(
    std::uint64_t seed, std::vector<std::array<double, 3>>& starts) {
  starts = AccelStarts(seed);
  formation::AccelAgentConfig ac = cfg_.accel;
  using AC = formation::AccelerationController;
  ac.controller = cfg_.accel_controller == "tilt"       ? AC::kTilt
                  : cfg_.accel_controller == "velocity" ? AC::kVelocity
                                                        : AC::kFirmware;
  ac.height_m = cfg_.schedule.height_m;
  accel_ = std::make_shared<formation::AccelAgents>(
      formation::HennebergGraph(formation::SeedSquareSteps()),
      SeedSquare(cfg_.accel_side_m), ac);
  return accel_;
}

std::shared_ptr<formation::AgentLaw> Flight::MakeContainmentLaw(
    std::uint64_t seed, std::vector<std::array<double, 3>>& starts) {
  starts = ContainmentStarts(seed);
  std::vector<Point2> leaders, followers;
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) {
    (i < cfg_.leaders ? leaders : followers)
        .push_back({starts[i][0], starts[i][1]});
  }
  containment_ = std::make_shared<formation::ContainmentAgents>(
      leaders, formation::PlanContainment(leaders, followers, cfg_.levels),
      cfg_.root_choice == "seed" ? formation::RootChoice::kNearestToSelf
                                 : formation::RootChoice::kContinuous,
      cfg_.motion, cfg_.schedule.height_m);
  return containment_;
}

Flight::Flight(const Config& cfg, double duration_s, std::uint64_t seed,
               bool visuals)
    : cfg_(cfg) {
  cfg_.schedule.law_s = duration_s - cfg_.schedule.Overhead();
  std::vector<std::array<double, 3>> starts;
  const std::shared_ptr<formation::AgentLaw> law =
      cfg_.mode == "bearing" ? MakeBearingLaw(seed, starts)
      : cfg_.mode == "accel" ? MakeAccelLaw(seed, starts)
                             : MakeContainmentLaw(seed, starts);
  cf::SwarmSpec spec;
  spec.name = "formation";
  spec.plant = cf::PlantKind::kLean;
  spec.model.timestep = cfg_.sim.timestep_s;
  spec.model.visuals = visuals;
  for (size_t i = 0; i < starts.size(); ++i) {
    cf::DroneSpec d;
    d.pos = {starts[i][0], starts[i][1], cf::kRestHeight};
    d.led_rgba = cf::LedColour(static_cast<int>(i));
    spec.model.drones.push_back(d);
  }
  spec.firmware.period_s = cfg_.sim.timestep_s;
  spec.firmware.positioning = cfg_.positioning;
  spec.firmware.radio = cfg_.radio;
  spec.firmware.imu_noise = cfg_.imu;
  if (cfg_.mode == "accel" && cfg_.accel_controller.starts_with("ndi")) {
    spec.firmware.controller = cfg_.accel_controller;
    spec.firmware.ndi = cfg_.ndi;
  }
  spec.aero = cfg_.aero;
  spec.seed = seed;
  cf::ApplyEngine(cfg_.engine, spec);
  swarm_ = std::make_unique<cf::Swarm>(spec);
  host_ = std::make_shared<formation::FormationHost>(
      cfg_.schedule, starts, swarm_->firmwares(), law, cfg_.telemetry, seed);
  swarm_->sim().AddController(host_);
  swarm_->Start();
}

}  // namespace pg::formation_exp
