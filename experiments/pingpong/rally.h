// One throw of seed 004's closed loop, in simulated time at the camera
// rate: the launcher throws the ball, every camera frame of cam_main is
// rendered, tracked and mapped to the flight plane, the flight is fitted
// and predicted to the arm's plane (continuously, and for planning at
// t1 = 0.3 s and t2 = 0.7 s into the flight), the hit is planned with the
// seed's IK and a sigmoid reference (retargeted at t2), and the arm follows
// it under the manufacturer's PD or computed torque until the paddle meets
// the ball.
#ifndef PG_EXPERIMENTS_PINGPONG_RALLY_H_
#define PG_EXPERIMENTS_PINGPONG_RALLY_H_

#include <array>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "cameras/calibration.h"
#include "cameras/pinhole.h"
#include "cameras/vision_pipeline.h"
#include "controllers/arm/hit_planner.h"
#include "controllers/arm/kinematics.h"
#include "controllers/arm/tracking_metrics.h"
#include "experiments/pingpong/setup.h"
#include "experiments/pingpong/video.h"
#include "src/render/renderer.h"
#include "src/sim/free_body.h"

namespace pg {

using Vec3d = std::array<double, 3>;

struct FrameRecord {
  double t = 0;
  Vec3d truth{};         // m, ball centre (MuJoCo)
  bool in_view = false;  // counts for the detection rate
  bool found = false;
  cv::Point2d px{NAN, NAN};    // detected centroid
  Vec3d world{NAN, NAN, NAN};  // m, mapped detection
  cv::Rect window;             // searched region
  bool windowed = false;
  BallPrediction prediction;  // continuous prediction (fit), if made
};

struct ArmRecord {
  double t = 0;
  arm::ArmVector q_ref = arm::ArmVector::Zero(), q = arm::ArmVector::Zero();
  Vec3d paddle{}, ball{};
};

struct PlanningPoint {
  arm::HitPlan plan;                 // made from the chosen predictor
  BallPrediction fit, seed;          // both estimators at the same instant
  std::vector<BallState> fit_path;   // the fitted flight to the crossing
  std::vector<BallState> plan_path;  // and on, as given to the planner
  double fit_drag = NAN;             // C_D the fit estimated
  Vec3d fit_spin{NAN, NAN, NAN};     // rad/s, its spin (at its own C_L)
};

struct ThrowResult {
  ThrowSpec spec;
  ThrowClass kind = ThrowClass::kNoCrossing;  // from the true flight
  double reach_error = NAN;  // m, seed IK error at the true crossing
  bool crosses = false;      // the free flight reaches the arm's plane
  BallState truth_cross;     // its crossing (independent integrator)
  std::vector<BallState> truth_path;
  std::vector<FrameRecord> frames;
  std::vector<ArmRecord> arm;
  std::vector<PlanningPoint> planning;  // at t1 and t2 (those that worked)
  arm::TrackingRmse rmse;               // over [first plan, arrival]
  int frames_in_view = 0, detections = 0;
  bool hit = false;
  double hit_time = NAN;
  double contact_offset = NAN;  // m, paddle centre to ball at first contact
  double distance_at_predicted = NAN;  // m, paddle centre to free-flight ball
  double min_distance = NAN;     // m, paddle centre to ball before contact
  Vec3d out_vel{NAN, NAN, NAN};  // m/s, ball leaving the paddle
  bool lands_on_table = false;
  Vec3d landing{NAN, NAN, NAN};  // m, first table touch after the hit
  std::int64_t saturated_ticks = 0;
  double t_end = 0;             // s, simulated time the throw reached
  bool interrupted = false;     // Ctrl-C stopped the throw before its end
  std::exception_ptr diverged;  // the DivergenceError that stopped it
};

// Where a throw's records go as it runs: each camera frame and each arm
// sample (every log.decimation-th step) is handed to `frame` / `arm` (with
// the throw index) when set, and kept in the ThrowResult while it holds
// fewer than keep_max of that kind (memory flat with run length when
// streamed).
struct ThrowLog {
  std::function<void(int, const FrameRecord&)> frame;
  std::function<void(int, const ArmRecord&)> arm;
  std::size_t keep_max = std::numeric_limits<std::size_t>::max();
};

class ThrowRunner;

class PingpongRig {
 public:
  // render_w/h: the largest image rendered besides the camera's (video)
  PingpongRig(const PingpongSetup& setup, GlBackend backend, int render_w,
              int render_h, bool shadows);

  // One throw on the run loop (src/run/run_loop.h): Ctrl-C stops it at a
  // step (interrupted), a divergence is kept in `diverged`.
  ThrowResult RunThrow(const ThrowSpec& spec, std::uint64_t seed,
                       PingpongVideo* video = nullptr, double t_offset = 0,
                       const ThrowLog& log = {});

  // the cameras in use (cam_main, and cam_top for stereo)
  const std::vector<PinholeCamera>& cameras() const { return cams_; }
  const PinholeCamera& camera() const { return cams_[0]; }
  // errors of the calibrations in use (focal_error 0 when not calibrated)
  const std::vector<CalibrationResult>& calibrations() const {
    return calibrations_;
  }
  const CalibrationResult& calibration() const { return calibrations_[0]; }
  arm::ArmKinematics& kinematics() { return kin_; }
  // What the throw allows, from its true free flight (see ThrowClass);
  // reach_error: the seed IK's error at the true crossing (m), NaN if none.
  ThrowClass Classify(const ThrowSpec& spec, double* reach_error = nullptr);
  const mjModel* model() const { return model_.get(); }

 private:
  friend class ThrowRunner;
  PipelineOptions VisionOptions(const ThrowSpec& spec) const;

  PingpongSetup setup_;
  ModelPtr model_;
  std::unique_ptr<Renderer> renderer_;
  arm::ArmKinematics kin_;
  std::vector<std::string> cam_names_;
  std::vector<PinholeCamera> cams_;
  std::vector<CalibrationResult> calibrations_;
  FreeJoint ball_;
  int ball_geom_ = -1, blade_geom_ = -1, key_ready_ = -1;
  double table_top_ = 0.76;
};

}  // namespace pg

#endif  // PG_EXPERIMENTS_PINGPONG_RALLY_H_
