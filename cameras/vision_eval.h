// End-to-end evaluation of the vision pipeline on a simulated throw: the
// flight scene renders each camera frame (with the chosen image realism),
// the pipeline tracks and maps it, and at given times into the flight both
// estimators predict where the ball crosses the hitting plane x = plane_x.
// Figures: detection rate, tracking error (px, mm), prediction errors (mm).
#ifndef PG_CAMERAS_VISION_EVAL_H_
#define PG_CAMERAS_VISION_EVAL_H_

#include <cstdint>
#include <string>
#include <vector>

#include "cameras/flight_scene.h"
#include "cameras/image_effects.h"
#include "cameras/vision_pipeline.h"

namespace pg {

struct EvalOptions {
  CameraSpec camera;     // seed 004: 1920x1200 at 165 fps
  ImageRealism realism;  // none by default
  Throw flight;
  double plane_x = 1.37;  // m, the hitting plane (the table's far end)
  std::vector<double> predict_at{0.3, 0.7};  // s into the flight
  std::vector<std::string> cameras{"side"};  // MJCF cameras, pipeline order
  double stop_after = 0;  // s; > 0 ends the run early (shorter tests)
  std::uint64_t seed = 1;
  // a detection farther than this from the true projection is false
  double false_px = 4.0;
  SeedEstimatorOptions seed_estimator;
};

struct EvalPrediction {
  double at = 0;               // s, time of the last frame used
  int detections = 0;          // used by the fit
  double seed_error_mm = NAN;  // |predicted - true crossing|, seed estimator
  double ours_error_mm = NAN;  // ours
  double ours_sigma_mm = NAN;  // ours, sqrt(trace of the covariance)
  double fit_ms = NAN;         // wall time of the fit and prediction
};

struct EvalResult {
  int frames = 0;      // frames until the ball crossed the plane
  int detections = 0;  // correct ones (camera 0 within false_px)
  int false_detections = 0;
  double detection_rate = 0;
  double px_rms = 0, px_max = 0;   // camera 0, correct detections
  double mm_rms = 0, mm_max = 0;   // world, frames with a world position
  double track_ms = 0;             // mean wall time of AddFrames per frame
  double cross_t = NAN;            // s, true crossing
  cv::Vec3d cross{NAN, NAN, NAN};  // m
  std::vector<EvalPrediction> predictions;
};

// Runs one throw. The scene must render at least camera.width x height.
EvalResult EvaluateFlight(FlightScene& scene, VisionPipeline& pipeline,
                          const EvalOptions& options);

}  // namespace pg

#endif  // PG_CAMERAS_VISION_EVAL_H_
