#include "cameras/vision_pipeline.h"

#include <cmath>

#include "src/sim/error.h"

namespace pg {

VisionPipeline::VisionPipeline(std::vector<PinholeCamera> cameras,
                               PipelineOptions options)
    : cameras_(std::move(cameras)), o_(std::move(options)) {
  const size_t need = o_.mapping == PipelineOptions::Mapping::kStereo ? 2 : 1;
  if (cameras_.size() != need) {
    throw Error("vision pipeline: " + std::to_string(need) +
                " camera(s) needed for this mapping, got " +
                std::to_string(cameras_.size()));
  }
  for (size_t i = 0; i < cameras_.size(); ++i)
    trackers_.emplace_back(o_.tracker);
  plane_map_ =
      PlaneScaleMapping::FromCamera(cameras_[0], o_.plane_y, o_.mark_x_lo,
                                    o_.mark_x_hi, o_.mark_z_lo, o_.mark_z_hi);
}

void VisionPipeline::Reset() {
  for (auto& t : trackers_) t.Reset();
  detections_.clear();
  fit_ = FlightFitResult();
}

const VisionDetection& VisionPipeline::AddFrames(
    double t, const std::vector<cv::Mat>& frames) {
  if (frames.size() != cameras_.size()) {
    throw Error("vision pipeline: " + std::to_string(cameras_.size()) +
                " frame(s) expected, got " + std::to_string(frames.size()));
  }
  VisionDetection d;
  d.t = t;
  for (size_t i = 0; i < frames.size(); ++i) {
    d.tracks.push_back(trackers_[i].Track(frames[i], t));
  }
  const double sp = o_.pixel_sigma;
  switch (o_.mapping) {
    case PipelineOptions::Mapping::kPlaneScale:
      if (d.tracks[0].found) {
        d.found = true;
        d.world = plane_map_.ToWorld(d.tracks[0].blob.centroid);
        d.sigma = {sp * std::abs(plane_map_.sx), o_.plane_sigma,
                   sp * std::abs(plane_map_.sz)};
      }
      break;
    case PipelineOptions::Mapping::kRayPlane:
      if (d.tracks[0].found) {
        d.world = BackProjectToPlane(cameras_[0], d.tracks[0].blob.centroid,
                                     {0, o_.plane_y, 0}, {0, 1, 0});
        const double s =
            sp * DepthOf(cameras_[0], d.world) / cameras_[0].K(0, 0);
        d.found = std::isfinite(d.world[0]);
        d.sigma = {s, o_.plane_sigma, s};
      }
      break;
    case PipelineOptions::Mapping::kStereo:
      if (d.tracks[0].found && d.tracks[1].found) {
        const Triangulated tr =
            Triangulate(cameras_[0], d.tracks[0].blob.centroid, cameras_[1],
                        d.tracks[1].blob.centroid, sp);
        if (tr.reprojection_px <= o_.max_reprojection_px) {
          d.found = true;
          d.world = tr.world;
          d.sigma = {tr.sigma_m, tr.sigma_m, tr.sigma_m};
        }
      }
      break;
  }
  detections_.push_back(std::move(d));
  return detections_.back();
}

std::vector<BallObservation> VisionPipeline::Observations() const {
  std::vector<BallObservation> obs;
  for (const auto& d : detections_) {
    if (!d.found) continue;
    BallObservation b;
    b.t = d.t;
    for (int i = 0; i < 3; ++i) {
      b.pos[i] = d.world[i];
      b.sigma[i] = d.sigma[i];
    }
    obs.push_back(b);
  }
  return obs;
}

BallPrediction VisionPipeline::Predict(const PredictionTarget& target) {
  const std::vector<BallObservation> obs = Observations();
  if (static_cast<int>(obs.size()) < o_.min_detections) return {};
  fit_ = FitFlight(obs, o_.fit, fit_.ok ? &fit_ : nullptr);
  return PredictFlight(fit_, o_.fit, target);
}

BallPrediction VisionPipeline::PredictSeed(
    const PredictionTarget& target, const SeedEstimatorOptions& seed) const {
  const std::vector<BallObservation> obs = Observations();
  if (static_cast<int>(obs.size()) < o_.min_detections) return {};
  return SeedPredict(obs, target, seed);
}

}  // namespace pg
