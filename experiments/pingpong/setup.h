// Parameters of the ping-pong experiment (seed 004's closed loop), declared
// once (PingpongParams(), src/io/param_binding.h), and the launcher that
// turns them into N throws: a nominal launch (position, speed, direction,
// spin) perturbed per throw by Gaussian draws from the run's "launcher"
// random stream. Units: m, s, rad/s, deg where named.
#ifndef PG_EXPERIMENTS_PINGPONG_SETUP_H_
#define PG_EXPERIMENTS_PINGPONG_SETUP_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/ball/ball_aerodynamics.h"
#include "controllers/ball/ball_flight.h"
#include "src/io/param_binding.h"
#include "src/io/params.h"
#include "src/io/shared_params.h"

namespace pg {

struct LauncherSpec {
  std::array<double, 3> start{-1.3, 0.0, 0.95};  // m, world
  double speed = 6.6;                            // m/s
  double elevation_deg = 52.0;                   // above horizontal
  double azimuth_deg = 0.0;                      // from +x towards +y
  std::array<double, 3> spin{0.0, -50.0, 0.0};   // rad/s, world (-y: backspin)
  double speed_sigma = 0.1;                      // m/s, per throw
  double elevation_sigma_deg = 1.0;              // deg, per throw
  double azimuth_sigma_deg = 2.0;                // deg, per throw (lateral)
  double spin_sigma = 20.0;                      // rad/s, on the y component
  double sidespin_sigma = 20.0;                  // rad/s, on the z component
};

// The simulated ball's aerodynamics, drawn per throw (uniform in
// centre +- spread), unknown to the estimator (docs/BALL.md).
// The centre is the shared ball.* block (controllers/ball/param_blocks.h).
struct AeroSpread {
  // C_D 0.50 in [0.40, 0.60], C_L (seed form) 0.15 in [0.05, 0.25], the
  // seed's air density 1.29 kg/m^3; the radius is not drawn
  BallAeroParams centre{1.29, 0.50, 0.15};
  double drag_spread = 0.10, lift_spread = 0.10;
};

// What the estimator believes: its own constants, never the simulator's.
struct EstimatorBelief {
  double air_density = 1.204;  // kg/m^3, dry air at 20 C, 101.325 kPa
  double mass = 0.0027;        // kg, ITTF ball
  double radius = 0.020;       // m
  double drag_start = 0.45;    // C_D start of the fit (seed: 0.4-0.5)
  double lift = 0.10;          // C_L: only C_L x spin is observable
  double spin_prior = 300.0;   // rad/s, weak Gaussian prior around 0
};

struct PingpongSetup {
  LauncherSpec launcher;
  int throws = 3;
  double throw_duration = 1.3;  // s of simulated time per throw
  // > 0: end a throw this long after the ball's true crossing (batch runs)
  double stop_after_crossing = 0;
  AeroSpread aero;
  EstimatorBelief belief;
  SimParams sim{0.0005};  // physics step [s] (sim.timestep_s)
  // camera cam_main, rendered and processed at every frame
  int cam_width = 640, cam_height = 400;
  double cam_fps = 165.0;
  double noise_sigma = 2.0;  // DN of sensor noise per pixel
  // calibrate cam_main on rendered chessboard views and map detections
  // through the calibration (false: the MJCF camera's exact intrinsics)
  bool calibrate = true;
  // stereo (cam_main + cam_top triangulated) | plane_scale | ray_plane
  std::string mapping = "stereo";
  // prediction: the two planning predictions (s into the flight) and the
  // continuous ones (every n-th camera frame, logged and drawn)
  double predict_t1 = 0.3, predict_t2 = 0.7;
  int predict_every = 3;
  std::string predictor = "fit";  // fit (Ceres) | seed (polynomial + Euler)
  // planning
  double paddle_theta_deg = 0.0;  // paddle tilt in the flight plane
  double arrive_early = 0.03;     // s, the paddle arrives this much early
  bool exact_ends = true;         // sigmoid hits the goal at t_end exactly
  // control
  // the simulated arm off its MJCF (robustness): forearm and beyond this
  // much heavier, joint dry friction times this (the designs keep theirs)
  double forearm_mass_factor = 1.0, friction_factor = 1.0;
  std::string design = "pd";  // pd (manufacturer's) | ct (computed torque)
                              // | lpv (gain-scheduled, docs/LPV.md)
  LogParams log{4};           // arm log every n-th physics step
  // debug.nan_at_s: declared here, honoured by every Simulation through
  // the common switch (src/sim/fault_injection.h)
  DebugParams debug;
};

struct ThrowSpec {
  int index = 0;
  BallState start;               // t = 0, position and velocity
  std::array<double, 3> spin{};  // rad/s, world
  BallAeroParams aero;           // the simulated ball's, drawn per throw
};

// What a throw allows, from its true free flight (classified before it
// runs; reported apart from misses).
enum class ThrowClass {
  kReachable,    // crosses the arm's plane where and when the paddle can be
  kUnreachable,  // the crossing is beyond the paddle's reach (seed IK)
  kLate,         // reachable, but not in time from the ready pose at t1
  kBounced,      // touches the table before the arm's plane
  kNoCrossing,   // never reaches the arm's plane in flight
};
const char* ThrowClassName(ThrowClass c);

// Every parameter of the experiment, one line each (defaults from
// PingpongSetup{}), with the old spellings declared renamed; throw_duration
// is --duration and stop_after_crossing is not a parameter.
ParamBinding<PingpongSetup> PingpongParams();
// The checks the keys' own bounds do not make (the shared sim.timestep_s
// allows more than the 0.1-1 ms the arm's control is tuned for); throws
// pg::Error naming the key.
void CheckPingpongSetup(const PingpongSetup& s);
PingpongSetup PingpongSetupFromParams(const ParamSet& p, double duration);

// The throws of a run: the nominal one perturbed by the "launcher" stream
// of `seed` (all sigmas zero: N identical nominal throws).
std::vector<ThrowSpec> MakeThrows(const PingpongSetup& s, std::uint64_t seed);

// The true free-flight model of a throw (no paddle, no table).
BallFlightModel TrueFlightModel(const PingpongSetup& s, const ThrowSpec& t);

// The estimator's flight model: its belief's constants, C_D at its start
// value, zero spin.
BallFlightModel EstimatorModel(const PingpongSetup& s);

// Whether the free flight touches the table top (z of the surface, m;
// table half extents 1.37 x 0.7625 m) before x reaches plane_x.
bool BouncesBefore(const BallFlightModel& m, const BallState& start,
                   double plane_x, double table_top, double radius);

}  // namespace pg

#endif  // PG_EXPERIMENTS_PINGPONG_SETUP_H_
