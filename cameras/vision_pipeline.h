// The vision half of the ping-pong loop as one object: frames (cv::Mat)
// with their sim timestamps in, ball detections (pixels and world) out,
// and on request a prediction of the flight (Ceres fit of the flight model
// to every detection so far, or seed 004's polynomial + Euler baseline).
// Call AddFrames at the camera rate (seed 004: 1920x1200 at 165 fps).
//
// World positions come from one camera through seed 004's plane mapping
// (kPlaneScale) or the back-projected ray cut with the flight plane
// (kRayPlane), or from two cameras triangulating (kStereo). Pixels are
// OpenCV pixel-centre coordinates (u right, v down); world is MuJoCo's
// (z up), metres; times are seconds of simulated time.
#ifndef PG_CAMERAS_VISION_PIPELINE_H_
#define PG_CAMERAS_VISION_PIPELINE_H_

#include <opencv2/core.hpp>
#include <vector>

#include "cameras/ball_tracker.h"
#include "cameras/pinhole.h"
#include "cameras/world_mapping.h"
#include "controllers/ball/flight_fit.h"
#include "controllers/ball/seed_estimator.h"

namespace pg {

struct CameraSpec {
  int width = 1920;    // px
  int height = 1200;   // px
  double fps = 165.0;  // frames per second
  double frame_period() const { return 1.0 / fps; }
};

struct PipelineOptions {
  enum class Mapping { kPlaneScale, kRayPlane, kStereo };
  Mapping mapping = Mapping::kPlaneScale;
  double plane_y = 0;  // m, the vertical flight plane y = plane_y
  // reference marks of the plane mapping, in the plane (m)
  double mark_x_lo = -1.0, mark_x_hi = 1.0, mark_z_lo = 0.5, mark_z_hi = 1.5;
  double pixel_sigma = 0.5;          // px, centroid noise assumed by the fit
  double plane_sigma = 0.005;        // m, spread of the ball about the plane
  double max_reprojection_px = 4.0;  // stereo pairs worse than this are dropped
  int min_detections = 6;            // before a prediction is made
  TrackerOptions tracker;
  FlightFitOptions fit;  // fit_spin: (0, 1, 0) in a plane; all for stereo
};

struct VisionDetection {
  double t = 0;                     // s
  std::vector<TrackResult> tracks;  // one per camera
  bool found = false;               // a world position was made
  cv::Vec3d world{NAN, NAN, NAN};   // m
  cv::Vec3d sigma{NAN, NAN, NAN};   // m per axis, as given to the fit
};

class VisionPipeline {
 public:
  // cameras: the calibrated cameras (one for the plane mappings, two for
  // stereo), in the order frames are passed.
  VisionPipeline(std::vector<PinholeCamera> cameras, PipelineOptions options);

  // The frames of all cameras at time t (s), strictly increasing.
  const VisionDetection& AddFrames(double t,
                                   const std::vector<cv::Mat>& frames);

  // Fits the flight to every world detection so far (warm-started from the
  // previous fit) and integrates it to `target`; ok = false before
  // min_detections.
  BallPrediction Predict(const PredictionTarget& target);

  // Seed 004's estimator on the same detections.
  BallPrediction PredictSeed(const PredictionTarget& target,
                             const SeedEstimatorOptions& seed = {}) const;

  // Starts a new flight: forgets detections, tracks and the fit.
  void Reset();

  std::vector<BallObservation> Observations() const;
  const std::vector<VisionDetection>& detections() const { return detections_; }
  const FlightFitResult& last_fit() const { return fit_; }
  const PlaneScaleMapping& plane_mapping() const { return plane_map_; }
  const std::vector<PinholeCamera>& cameras() const { return cameras_; }
  const PipelineOptions& options() const { return o_; }

 private:
  std::vector<PinholeCamera> cameras_;
  PipelineOptions o_;
  std::vector<BallTracker> trackers_;
  PlaneScaleMapping plane_map_;
  std::vector<VisionDetection> detections_;
  FlightFitResult fit_;
};

}  // namespace pg

#endif  // PG_CAMERAS_VISION_PIPELINE_H_
