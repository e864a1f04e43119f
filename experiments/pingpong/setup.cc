#include "experiments/pingpong/setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/ball/param_blocks.h"
#include "src/io/csv_log.h"
#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ParamBinding<LauncherSpec> LauncherParams() {
  using L = LauncherSpec;
  ParamBinding<L> b;
  b.Bind("launcher.start_m", &L::start, "m", "launch position (world)");
  b.Bind("launcher.speed_m_s", &L::speed, "m/s", {0.5, 30.0},
         "nominal launch speed");
  b.Bind("launcher.elevation_deg", &L::elevation_deg, "deg", {-89.0, 89.0},
         "nominal angle above horizontal");
  b.Bind("launcher.azimuth_deg", &L::azimuth_deg, "deg", {-30.0, 30.0},
         "direction from +x towards +y");
  b.Bind("launcher.spin_rad_s", &L::spin, "rad/s",
         "nominal spin (world); -y is backspin");
  b.Bind("launcher.speed_sigma_m_s", &L::speed_sigma, "m/s", {0.0, 5.0},
         "per-throw speed spread");
  b.Bind("launcher.elevation_sigma_deg", &L::elevation_sigma_deg, "deg",
         {0.0, 20.0}, "per-throw elevation spread");
  b.Bind("launcher.azimuth_sigma_deg", &L::azimuth_sigma_deg, "deg",
         {0.0, 20.0}, "per-throw lateral (azimuth) spread");
  b.Bind("launcher.spin_sigma_rad_s", &L::spin_sigma, "rad/s", {0.0, 500.0},
         "per-throw spread of spin y");
  b.Bind("launcher.sidespin_sigma_rad_s", &L::sidespin_sigma, "rad/s",
         {0.0, 500.0}, "per-throw spread of spin z (sidespin)");
  b.Renamed("launcher.start", "launcher.start_m")
      .Renamed("launcher.speed", "launcher.speed_m_s")
      .Renamed("launcher.spin", "launcher.spin_rad_s")
      .Renamed("launcher.speed_sigma", "launcher.speed_sigma_m_s")
      .Renamed("launcher.spin_sigma", "launcher.spin_sigma_rad_s")
      .Renamed("launcher.sidespin_sigma", "launcher.sidespin_sigma_rad_s");
  return b;
}

// the simulated ball: the shared ball.* block is the centre of the draws
ParamBinding<AeroSpread> BallParams() {
  using A = AeroSpread;
  ParamBinding<A> b;
  b.Include(&A::centre, BallAeroParamBlock());
  b.Bind("ball.drag_spread", &A::drag_spread, "", {0.0, 0.5},
         "per-throw C_D uniform in ball.drag_coefficient +- this");
  b.Bind("ball.lift_spread", &A::lift_spread, "", {0.0, 0.5},
         "per-throw C_L uniform in ball.lift_coefficient +- this");
  b.Renamed("aero.drag_coefficient", "ball.drag_coefficient")
      .Renamed("aero.drag_spread", "ball.drag_spread")
      .Renamed("aero.lift_coefficient", "ball.lift_coefficient")
      .Renamed("aero.lift_spread", "ball.lift_spread")
      .Renamed("aero.air_density", "ball.air_density_kg_m3");
  return b;
}

ParamBinding<EstimatorBelief> BeliefParams() {
  using E = EstimatorBelief;
  ParamBinding<E> b;
  b.Bind("fit.air_density_kg_m3", &E::air_density, "kg/m^3", {0.5, 2.0},
         "estimator's air density (20 C, sea level)");
  b.Bind("fit.drag_start", &E::drag_start, "", {0.05, 2.0},
         "estimator's start value of C_D");
  b.Bind("fit.lift_coefficient", &E::lift, "", {0.01, 2.0},
         "estimator's C_L (it fits the spin; only C_L x spin shows)");
  b.Bind("fit.spin_prior_sigma_rad_s", &E::spin_prior, "rad/s", {1.0, 1e4},
         "estimator's weak prior on the spin around 0");
  b.Renamed("fit.air_density", "fit.air_density_kg_m3")
      .Renamed("fit.spin_prior_sigma", "fit.spin_prior_sigma_rad_s");
  return b;
}

// camera cam_main (and cam_top for stereo), vision, prediction, planning
void BindVision(ParamBinding<PingpongSetup>& b) {
  using S = PingpongSetup;
  b.Bind("camera.width", &S::cam_width, "", {64, 1920},
         "camera frame width, px (seed: 1920)");
  b.Bind("camera.height", &S::cam_height, "", {40, 1200},
         "camera frame height, px (seed: 1200)");
  b.Bind("camera.fps", &S::cam_fps, "", {10.0, 1000.0},
         "camera frames per simulated second (seed: 165)");
  b.Bind("camera.calibrate", &S::calibrate,
         "calibrate cam_main on rendered chessboard views and use the "
         "calibration (false: the MJCF camera's exact intrinsics)");
  b.Bind("camera.noise_sigma_dn", &S::noise_sigma, "DN", {0.0, 50.0},
         "sensor noise per pixel");
  b.Bind("vision.mapping", &S::mapping, {"stereo", "plane_scale", "ray_plane"},
         "pixel -> world: cam_main and cam_top triangulated, or cam_main "
         "alone with the seed's plane scales or a ray cut with the launch "
         "plane");
  b.Bind("predict.t1_s", &S::predict_t1, "s", {0.02, 5.0},
         "first planning prediction, into the flight");
  b.Bind("predict.t2_s", &S::predict_t2, "s", {0.02, 5.0},
         "second planning prediction (retarget)");
  b.Bind("predict.every_frames", &S::predict_every, "", {1, 1000},
         "continuous prediction every n-th frame");
  b.Bind("predict.predictor", &S::predictor, {"fit", "seed"},
         "estimator that drives the arm: Ceres flight fit or seed 004's");
  b.Renamed("camera.noise_sigma", "camera.noise_sigma_dn")
      .Renamed("predict.t1", "predict.t1_s")
      .Renamed("predict.t2", "predict.t2_s");
}

}  // namespace

ParamBinding<PingpongSetup> PingpongParams() {
  using S = PingpongSetup;
  ParamBinding<S> b;
  b.Bind("throws.n", &S::throws, "", {1, 1000}, "number of throws");
  b.Include(&S::launcher, LauncherParams());
  b.Include(&S::aero, BallParams());
  b.Include(&S::belief, BeliefParams());
  b.Include(&S::sim, SimParamBlock().Only({"sim.timestep_s"}));
  b.Renamed("sim.timestep", "sim.timestep_s");
  BindVision(b);
  b.Bind("plan.paddle_theta_deg", &S::paddle_theta_deg, "deg", {-60.0, 60.0},
         "paddle tilt in the flight plane (0: square to +x flight)");
  b.Bind("plan.arrive_early_s", &S::arrive_early, "s", {0.0, 0.5},
         "paddle arrives this early");
  b.Bind("plan.exact_ends", &S::exact_ends,
         "sigmoid reaches its goal exactly at t_end");
  b.Bind("arm.forearm_mass_factor", &S::forearm_mass_factor, "", {0.5, 3.0},
         "simulated forearm (link4 and beyond) mass and inertia factor");
  b.Bind("arm.friction_factor", &S::friction_factor, "", {0.0, 10.0},
         "simulated joint dry friction factor");
  b.Bind("control.design", &S::design, {"pd", "ct", "lpv"},
         "joint controller: manufacturer's PD, computed torque or the "
         "gain-scheduled LPV design (docs/LPV.md)");
  b.Include(&S::log, LogParamBlock());
  b.Include(&S::debug, DebugParamBlock());
  return b;
}

void CheckPingpongSetup(const PingpongSetup& s) {
  // the arm's controllers and the contact with the ball are tuned for
  // 0.1-1 ms steps (wider steps lose the paddle contact)
  const double dt = s.sim.timestep_s;
  if (dt < 1e-4 || dt > 0.001) {
    throw Error("parameter 'sim.timestep_s': " + FormatDouble(dt) +
                " s is outside [0.0001, 0.001] s, the steps pingpong's arm "
                "control is tuned for");
  }
}

PingpongSetup PingpongSetupFromParams(const ParamSet& p, double duration) {
  PingpongSetup s = PingpongParams().Read(p);
  s.throw_duration = duration;
  return s;
}

std::vector<ThrowSpec> MakeThrows(const PingpongSetup& s, std::uint64_t seed) {
  RandomStreams streams(seed);
  Rng& rng = streams.Get("launcher");
  Rng& air = streams.Get("aero");
  const LauncherSpec& l = s.launcher;
  std::vector<ThrowSpec> out;
  for (int i = 0; i < s.throws; ++i) {
    // the same draws per throw always, so throw i does not depend on sigmas
    const double ds = rng.Gaussian(), de = rng.Gaussian(), dw = rng.Gaussian();
    const double da = rng.Gaussian(), dz = rng.Gaussian();
    const double speed = l.speed + l.speed_sigma * ds;
    const double el = (l.elevation_deg + l.elevation_sigma_deg * de) * kDeg;
    const double az = (l.azimuth_deg + l.azimuth_sigma_deg * da) * kDeg;
    ThrowSpec t;
    t.index = i;
    t.start.t = 0;
    t.start.pos = l.start;
    t.start.vel = {speed * std::cos(el) * std::cos(az),
                   speed * std::cos(el) * std::sin(az), speed * std::sin(el)};
    t.spin = l.spin;
    t.spin[1] += l.spin_sigma * dw;
    t.spin[2] += l.sidespin_sigma * dz;
    const double ud = air.Uniform(-1, 1), ul = air.Uniform(-1, 1);
    const BallAeroParams& c = s.aero.centre;
    t.aero.air_density = c.air_density;
    t.aero.drag_coefficient =
        std::max(0.01, c.drag_coefficient + s.aero.drag_spread * ud);
    t.aero.lift_coefficient =
        std::max(0.0, c.lift_coefficient + s.aero.lift_spread * ul);
    out.push_back(t);
  }
  return out;
}

const char* ThrowClassName(ThrowClass c) {
  switch (c) {
    case ThrowClass::kReachable:
      return "reachable";
    case ThrowClass::kUnreachable:
      return "unreachable";
    case ThrowClass::kLate:
      return "late";
    case ThrowClass::kBounced:
      return "bounced";
    case ThrowClass::kNoCrossing:
      return "no_crossing";
  }
  return "?";
}

BallFlightModel TrueFlightModel(const PingpongSetup& /*s*/,
                                const ThrowSpec& t) {
  BallFlightModel m;
  m.aero = t.aero;
  m.spin = t.spin;
  return m;
}

BallFlightModel EstimatorModel(const PingpongSetup& s) {
  BallFlightModel m;
  m.mass = s.belief.mass;
  m.gravity = {0, 0, -9.81};
  m.aero.air_density = s.belief.air_density;
  m.aero.radius = s.belief.radius;
  m.aero.drag_coefficient = s.belief.drag_start;
  m.aero.lift_coefficient = s.belief.lift;
  m.spin = {0, 0, 0};
  return m;
}

bool BouncesBefore(const BallFlightModel& m, const BallState& start,
                   double plane_x, double table_top, double radius) {
  constexpr double kHalfX = 1.37, kHalfY = 0.7625, kDt = 1e-3;
  BallState b = start;
  while (b.pos[0] < plane_x && b.t - start.t < 3.0) {
    if (b.pos[2] - radius <= table_top && b.vel[2] < 0 &&
        std::abs(b.pos[0]) <= kHalfX && std::abs(b.pos[1]) <= kHalfY) {
      return true;
    }
    b = BallFlightStep(m, b, kDt);
  }
  return false;
}

}  // namespace pg
