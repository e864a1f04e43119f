#include <gtest/gtest.h>

#include "cameras/calibration.h"
#include "cameras/vision_eval.h"

namespace pg {
namespace {

// half of seed 004's 1920x1200 keeps the test short; 165 fps as the seed
constexpr int kW = 960;
constexpr int kH = 600;

class PipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new FlightScene({}, kW, kH);
    mj_forward(scene_->model(), scene_->data());
    CalibrationOptions co;
    co.width = kW;
    co.height = kH;
    co.views = 8;
    for (const char* name : {"side", "end"}) {
      const auto r = CalibrateCamera(
          PlacementFromModel(scene_->model(), scene_->data(), name),
          Chessboard(), co);
      calibrated_.push_back(r.camera);
    }
  }
  static void TearDownTestSuite() { delete scene_; }
  static EvalOptions Options() {
    EvalOptions o;
    o.camera.width = kW;
    o.camera.height = kH;
    return o;
  }
  static FlightScene* scene_;
  static std::vector<PinholeCamera> calibrated_;
};
FlightScene* PipelineTest::scene_ = nullptr;
std::vector<PinholeCamera> PipelineTest::calibrated_;

TEST_F(PipelineTest, CleanFramesPlaneMappingPredictsBetterThanTheSeed) {
  VisionPipeline vp({calibrated_[0]}, PipelineOptions());
  const EvalResult r = EvaluateFlight(*scene_, vp, Options());
  EXPECT_GT(r.cross_t, 0.75);
  EXPECT_EQ(r.false_detections, 0);
  // frames with the ball in front of the distractor are misses
  EXPECT_GT(r.detection_rate, 0.93);
  EXPECT_LT(r.px_max, 0.6);
  ASSERT_EQ(r.predictions.size(), 2u);
  for (const EvalPrediction& p : r.predictions) {
    EXPECT_LT(p.ours_error_mm, p.seed_error_mm) << p.at;
  }
  EXPECT_LT(r.predictions[0].ours_error_mm, 10.0);
  EXPECT_LT(r.predictions[1].ours_error_mm, 3.0);
}

TEST_F(PipelineTest, StereoTriangulationTracksIn3d) {
  PipelineOptions po;
  po.mapping = PipelineOptions::Mapping::kStereo;
  po.fit.fit_spin = {true, true, true};
  po.fit.spin_prior_sigma = 300;  // weak: keeps unseen spin components bounded
  VisionPipeline vp(calibrated_, po);
  EvalOptions o = Options();
  o.cameras = {"side", "end"};
  o.predict_at = {0.7};
  o.stop_after = 0.71;
  const EvalResult r = EvaluateFlight(*scene_, vp, o);
  EXPECT_LT(r.mm_rms, 3.0);
  ASSERT_EQ(r.predictions.size(), 1u);
  EXPECT_LT(r.predictions[0].ours_error_mm, 5.0);
}

TEST_F(PipelineTest, RealisticFramesStillTrack) {
  VisionPipeline vp({calibrated_[0]}, PipelineOptions());
  EvalOptions o = Options();
  o.realism = RealisticCamera();
  o.predict_at = {0.3};
  o.stop_after = 0.31;
  const EvalResult r = EvaluateFlight(*scene_, vp, o);
  EXPECT_GT(r.detection_rate, 0.85);
  EXPECT_LT(r.px_rms, 1.0);
  ASSERT_EQ(r.predictions.size(), 1u);
  EXPECT_LT(r.predictions[0].ours_error_mm, r.predictions[0].seed_error_mm);
}

}  // namespace
}  // namespace pg
