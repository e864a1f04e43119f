// A scene for vision work on a thrown ball: the table-tennis ball on a free
// joint flying with seed 004's drag and Magnus force (BallAerodynamics),
// no table in its path, a floor, optionally an orange-ish distractor box on
// a stand, and two cameras: "side" (the seed's view, normal to the flight
// plane y = 0) and "end" (behind the thrower, for triangulation), both at
// the poses of mjcf/ball_throw.xml.
//
// Units: m, s, rad/s; world frame z up. Renders are top-down BGR.
#ifndef PG_CAMERAS_FLIGHT_SCENE_H_
#define PG_CAMERAS_FLIGHT_SCENE_H_

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "cameras/pinhole.h"
#include "controllers/ball/ball_aerodynamics.h"
#include "src/render/renderer.h"
#include "src/sim/free_body.h"
#include "src/sim/simulation.h"

namespace pg {

struct FlightSceneOptions {
  bool distractor = true;
  cv::Vec3d distractor_pos{0.95, 0.45, 1.05};  // m, centre of the box
  double distractor_half = 0.03;               // m, half edge
  BallAeroParams aero;
  double timestep = 0.0005;  // s
  bool shadows = false;
  int msaa = 0;
};

struct Throw {
  cv::Vec3d start{-1.5, 0.0, 1.2};      // m
  cv::Vec3d velocity{3.55, 0.0, 3.55};  // m/s (5 m/s at 45 deg)
  cv::Vec3d spin{0.0, -100.0, 0.0};     // rad/s, world; -y: backspin
};

std::string FlightSceneXml(const FlightSceneOptions& o);

class FlightScene {
 public:
  // Renders up to max_width x max_height (the offscreen buffer size).
  FlightScene(const FlightSceneOptions& options, int max_width, int max_height);

  // Resets time to 0 and launches the ball.
  void Launch(const Throw& th);
  void StepUntil(double t) { sim_->StepUntil(t); }
  void Step() { sim_->Step(); }
  double time() const { return sim_->time(); }
  cv::Vec3d BallPosition() const;
  cv::Vec3d BallVelocity() const;

  // Renders `camera` (an MJCF camera name) in the current state.
  cv::Mat Render(const std::string& camera, int width, int height);

  // One exposure of several cameras centred on t_mid (>= time()): steps
  // through the sub-frame times (to the nearest physics step) and averages
  // one render per camera per sub-frame. Leaves the state at the last
  // sub-frame.
  struct Exposure {
    std::vector<cv::Mat> frames;  // one per camera, in the order asked
    double t = 0;                 // s, mean of the sub-frames' sim times
    cv::Vec3d ball;               // m, mean ball position over them
  };
  Exposure RenderExposure(const std::vector<std::string>& cameras, int width,
                          int height, double t_mid, double exposure_s,
                          int subframes);

  // The ideal pinhole the MJCF camera implies at width x height.
  PinholeCamera TrueCamera(const std::string& camera, int width, int height);

  const mjModel* model() const { return sim_->model(); }
  mjData* data() { return sim_->data(); }

 private:
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Renderer> renderer_;
  FreeJoint ball_;
};

}  // namespace pg

#endif  // PG_CAMERAS_FLIGHT_SCENE_H_
