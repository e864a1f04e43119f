// Parameters of the ping-pong experiment (seed 004's closed loop) and the
// launcher that turns them into N throws: a nominal launch (position,
// speed, direction, spin) perturbed per throw by Gaussian draws from the
// run's "launcher" random stream. Units: m, s, rad/s, deg where named.
#ifndef PG_EXPERIMENTS_PINGPONG_SETUP_H_
#define PG_EXPERIMENTS_PINGPONG_SETUP_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/ball/ball_aerodynamics.h"
#include "controllers/ball/ball_flight.h"
#include "src/io/params.h"

namespace pg {

struct LauncherSpec {
  std::array<double, 3> start{-1.3, 0.0, 0.95};  // m, world
  double speed = 6.6;                            // m/s
  double elevation_deg = 52.0;                   // above horizontal
  double azimuth_deg = 0.0;                      // from +x towards +y
  std::array<double, 3> spin{0.0, -50.0, 0.0};   // rad/s, world (-y: backspin)
  double speed_sigma = 0.1;                      // m/s, per throw
  double elevation_sigma_deg = 1.0;              // deg, per throw
  double spin_sigma = 20.0;                      // rad/s, on the y component
};

struct PingpongSetup {
  LauncherSpec launcher;
  int throws = 3;
  double throw_duration = 1.3;  // s of simulated time per throw
  BallAeroParams aero;
  double timestep = 0.0005;  // s
  // camera cam_main, rendered and processed at every frame
  int cam_width = 640, cam_height = 400;
  double cam_fps = 165.0;
  double noise_sigma = 2.0;  // DN of sensor noise per pixel
  // calibrate cam_main on rendered chessboard views and map detections
  // through the calibration (false: the MJCF camera's exact intrinsics)
  bool calibrate = true;
  std::string mapping = "plane_scale";  // plane_scale | ray_plane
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
  std::string design = "pd";  // pd (manufacturer's) | ct (computed torque)
  int log_decimation = 4;     // arm log every n-th physics step
};

struct ThrowSpec {
  int index = 0;
  BallState start;               // t = 0, position and velocity
  std::array<double, 3> spin{};  // rad/s, world
};

void DeclarePingpongParams(ParamSet& p);
PingpongSetup PingpongSetupFromParams(const ParamSet& p, double duration);

// The throws of a run: the nominal one perturbed by the "launcher" stream
// of `seed` (all sigmas zero: N identical nominal throws).
std::vector<ThrowSpec> MakeThrows(const PingpongSetup& s, std::uint64_t seed);

// The true free-flight model of a throw (no paddle, no table).
BallFlightModel TrueFlightModel(const PingpongSetup& s, const ThrowSpec& t);

}  // namespace pg

#endif  // PG_EXPERIMENTS_PINGPONG_SETUP_H_
