// The vision figures at seed 004's camera (1920x1200, 165 fps): calibration
// error of both scene cameras, then one throw through the pipeline with
// clean and with realistic frames (noise, gain, lighting drift, motion
// blur, the orange distractor): detection rate, tracking error in px and
// mm, and the errors of the predictions made 0.3 s and 0.7 s into the
// flight (where the ball crosses x = 1.37 m), seed estimator against ours.
// "ours, C_D learned" first fits C_D on an earlier, different throw and
// uses it as a prior (sigma from that fit's covariance).
#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>
#include <string>

#include "cameras/calibration.h"
#include "cameras/vision_eval.h"

namespace pg {
namespace {

constexpr int kW = 1920, kH = 1200;

void Print(const std::string& name, const EvalResult& r) {
  std::printf(
      "%-34s frames %3d  detection %.2f%%  false %d  px rms %.3f max %.3f"
      "  mm rms %.2f max %.2f  track %.2f ms/frame\n",
      name.c_str(), r.frames, 100 * r.detection_rate, r.false_detections,
      r.px_rms, r.px_max, r.mm_rms, r.mm_max, r.track_ms);
  for (const auto& p : r.predictions) {
    std::printf(
        "    at %.3f s (%3d det): seed %7.1f mm   ours %6.1f mm (sigma %5.1f)"
        "  fit %.2f ms\n",
        p.at, p.detections, p.seed_error_mm, p.ours_error_mm, p.ours_sigma_mm,
        p.fit_ms);
  }
}

}  // namespace
}  // namespace pg

int main() {
  using namespace pg;
  cv::setNumThreads(1);
  FlightScene scene({}, kW, kH);
  mj_forward(scene.model(), scene.data());
  std::vector<PinholeCamera> cams;
  for (const char* name : {"side", "end"}) {
    CalibrationOptions co;
    co.width = kW;
    co.height = kH;
    const CalibrationResult c =
        CalibrateCamera(PlacementFromModel(scene.model(), scene.data(), name),
                        Chessboard(), co);
    std::printf(
        "calibration %-5s views %d rms %.3f px  fx %.3f fy %.3f (true %.3f)"
        "  focal error %.4f%%  principal %.3f px  rotation %.4f deg"
        "  position %.2f mm\n",
        name, c.views_used, c.rms_px, c.camera.K(0, 0), c.camera.K(1, 1),
        c.ground_truth.K(0, 0), 100 * c.focal_error, c.principal_error_px,
        c.rotation_error_deg, 1000 * c.position_error_m);
    cams.push_back(c.camera);
  }

  EvalOptions base;
  base.camera.width = kW;
  base.camera.height = kH;
  EvalOptions real = base;
  real.realism = RealisticCamera();

  // C_D from an earlier throw (flatter, faster), realistic frames
  double cd_learned = 0.45, cd_sigma = 0.05;
  {
    VisionPipeline vp({cams[0]}, PipelineOptions());
    EvalOptions o = real;
    o.flight.velocity = {5.2, 0, 2.2};
    o.flight.spin = {0, -60, 0};
    o.predict_at = {5.0};
    o.seed = 99;
    const EvalResult r = EvaluateFlight(scene, vp, o);
    const auto obs = vp.Observations();
    const FlightFitResult f = FitFlight(obs, vp.options().fit);
    cd_learned = f.drag_coefficient;
    cd_sigma = std::max(f.Stddev(6), 0.002);
    std::printf(
        "C_D learned on an earlier throw (%d frames, %zu detections): %.4f +- "
        "%.4f"
        " (true 0.45)\n",
        r.frames, obs.size(), cd_learned, cd_sigma);
  }
  PipelineOptions learned;
  learned.fit.model.aero.drag_coefficient = cd_learned;
  learned.fit.drag_prior_sigma = cd_sigma;

  for (bool realistic : {false, true}) {
    const EvalOptions& o = realistic ? real : base;
    const std::string tag = realistic ? "realistic" : "clean";
    {
      VisionPipeline vp({cams[0]}, PipelineOptions());
      Print(tag + " plane mapping", EvaluateFlight(scene, vp, o));
    }
    {
      VisionPipeline vp({cams[0]}, learned);
      Print(tag + " plane mapping, C_D learned", EvaluateFlight(scene, vp, o));
    }
    {
      PipelineOptions po = learned;
      po.mapping = PipelineOptions::Mapping::kStereo;
      po.fit.fit_spin = {true, true, true};
      po.fit.spin_prior_sigma = 300;
      VisionPipeline vp(cams, po);
      EvalOptions so = o;
      so.cameras = {"side", "end"};
      Print(tag + " stereo, C_D learned", EvaluateFlight(scene, vp, so));
    }
  }
  return 0;
}
