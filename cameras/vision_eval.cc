#include "cameras/vision_eval.h"

#include <chrono>
#include <cmath>

namespace pg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t0)
      .count();
}

// the sim's first crossing of x = plane (linear between physics steps)
void TrueCrossing(FlightScene& scene, const Throw& th, double plane, double* t,
                  cv::Vec3d* p) {
  scene.Launch(th);
  cv::Vec3d prev = scene.BallPosition();
  double t_prev = scene.time();
  while (scene.time() < 5.0) {
    scene.Step();
    const cv::Vec3d cur = scene.BallPosition();
    if (cur[0] >= plane) {
      const double f = (plane - prev[0]) / (cur[0] - prev[0]);
      *t = t_prev + f * (scene.time() - t_prev);
      *p = prev + f * (cur - prev);
      return;
    }
    prev = cur;
    t_prev = scene.time();
  }
}

}  // namespace

EvalResult EvaluateFlight(FlightScene& scene, VisionPipeline& pipeline,
                          const EvalOptions& o) {
  EvalResult r;
  TrueCrossing(scene, o.flight, o.plane_x, &r.cross_t, &r.cross);
  scene.Launch(o.flight);
  pipeline.Reset();
  Rng rng(o.seed);
  const auto target = PredictionTarget::AtPlane(0, o.plane_x);
  size_t next_prediction = 0;
  double px2 = 0, mm2 = 0;
  int world_found = 0;
  const int w = o.camera.width, h = o.camera.height;
  for (int k = 0;; ++k) {
    const double t_mid = k * o.camera.frame_period();
    if (t_mid > r.cross_t) break;
    if (o.stop_after > 0 && t_mid > o.stop_after) break;
    FlightScene::Exposure e = scene.RenderExposure(
        o.cameras, w, h, t_mid, o.realism.exposure_s, o.realism.subframes);
    for (cv::Mat& f : e.frames) {
      ApplyGain(f, FrameGain(o.realism, e.t, rng));
      AddSensorNoise(f, o.realism.noise_sigma, rng);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const VisionDetection& d = pipeline.AddFrames(e.t, e.frames);
    r.track_ms += MsSince(t0);
    ++r.frames;
    // score camera 0 against the projection of the mean exposure position
    const cv::Point2d truth_px = pipeline.cameras()[0].Project(e.ball);
    if (d.tracks[0].found) {
      const double err = cv::norm(d.tracks[0].blob.centroid - truth_px);
      if (err <= o.false_px) {
        ++r.detections;
        px2 += err * err;
        r.px_max = std::max(r.px_max, err);
      } else {
        ++r.false_detections;
      }
    }
    if (d.found) {
      const double mm = 1000 * cv::norm(d.world - e.ball);
      mm2 += mm * mm;
      r.mm_max = std::max(r.mm_max, mm);
      ++world_found;
    }
    // predictions once the flight is `at` seconds old
    while (next_prediction < o.predict_at.size() &&
           e.t >= o.predict_at[next_prediction] - 1e-9) {
      EvalPrediction p;
      p.at = e.t;
      p.detections = static_cast<int>(pipeline.Observations().size());
      const BallPrediction seed =
          pipeline.PredictSeed(target, o.seed_estimator);
      const auto tf = std::chrono::steady_clock::now();
      const BallPrediction ours = pipeline.Predict(target);
      p.fit_ms = MsSince(tf);
      auto err = [&](const BallPrediction& b) {
        return b.ok ? 1000 * std::hypot(b.pos[0] - r.cross[0],
                                        b.pos[1] - r.cross[1],
                                        b.pos[2] - r.cross[2])
                    : NAN;
      };
      p.seed_error_mm = err(seed);
      p.ours_error_mm = err(ours);
      if (ours.ok)
        p.ours_sigma_mm =
            1000 * std::sqrt(ours.cov[0] + ours.cov[4] + ours.cov[8]);
      r.predictions.push_back(p);
      ++next_prediction;
    }
  }
  r.detection_rate =
      r.frames ? static_cast<double>(r.detections) / r.frames : 0;
  r.px_rms = r.detections ? std::sqrt(px2 / r.detections) : NAN;
  r.mm_rms = world_found ? std::sqrt(mm2 / world_found) : NAN;
  r.track_ms /= std::max(r.frames, 1);
  return r;
}

}  // namespace pg
