#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cameras/ball_tracker.h"
#include "cameras/flight_scene.h"
#include "cameras/world_mapping.h"

namespace pg {
namespace {

constexpr int kW = 960;  // half of seed 004's 1920x1200
constexpr int kH = 600;
constexpr double kFps = 165;

class TrackerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new FlightScene({}, kW, kH); }
  static void TearDownTestSuite() { delete scene_; }
  static FlightScene* scene_;
};
FlightScene* TrackerTest::scene_ = nullptr;

TEST_F(TrackerTest, CentroidWithinHalfAPixelOnCleanFrames) {
  scene_->Launch({});
  const PinholeCamera cam = scene_->TrueCamera("side", kW, kH);
  BallTracker tracker;
  int windowed = 0, frames = 0;
  double worst = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = k / kFps;
    scene_->StepUntil(t);
    const cv::Mat img = scene_->Render("side", kW, kH);
    const TrackResult r = tracker.Track(img, scene_->time());
    ASSERT_TRUE(r.found) << k;
    const cv::Point2d p = cam.Project(scene_->BallPosition());
    worst = std::max(worst, cv::norm(r.blob.centroid - p));
    windowed += r.windowed;
    ++frames;
  }
  EXPECT_LT(worst, 0.5);
  EXPECT_EQ(windowed, frames - 1);  // only the first frame is searched whole
}

TEST_F(TrackerTest, LosesTheBallAndReacquiresIt) {
  scene_->Launch({});
  const PinholeCamera cam = scene_->TrueCamera("side", kW, kH);
  BallTracker tracker;
  const int hidden_from = 10, hidden_to = 20;
  bool lost = false;
  for (int k = 0; k < 30; ++k) {
    scene_->StepUntil(k / kFps);
    cv::Mat img = scene_->Render("side", kW, kH);
    const cv::Point2d p = cam.Project(scene_->BallPosition());
    if (k >= hidden_from && k < hidden_to) {
      // an occluder over the ball
      cv::circle(img, p, 20, cv::Scalar(90, 90, 90), cv::FILLED);
    }
    const TrackResult r = tracker.Track(img, scene_->time());
    if (k >= hidden_from && k < hidden_to) {
      EXPECT_FALSE(r.found) << k;
      lost |= r.state == TrackState::kLost;
    } else {
      ASSERT_TRUE(r.found) << k;
      EXPECT_LT(cv::norm(r.blob.centroid - p), 0.5) << k;
    }
    if (k == hidden_to) {
      EXPECT_FALSE(r.windowed);  // whole-frame search
    }
    if (k == hidden_to + 1) {
      EXPECT_TRUE(r.windowed);
    }
  }
  EXPECT_TRUE(lost);
}

TEST_F(TrackerTest, WholeFrameSearchPrefersTheBallToTheDistractor) {
  scene_->Launch({});
  scene_->StepUntil(0.5);
  const cv::Mat img = scene_->Render("side", kW, kH);
  const PinholeCamera cam = scene_->TrueCamera("side", kW, kH);
  // both are orange blobs
  TrackerOptions loose;
  loose.min_fill = 0;
  loose.max_fill = 1;
  EXPECT_GE(FindBallCandidates(img, loose, {}).size(), 2u);
  BallTracker tracker;
  const TrackResult r = tracker.Track(img, 0.5);
  ASSERT_TRUE(r.found);
  EXPECT_LT(cv::norm(r.blob.centroid - cam.Project(scene_->BallPosition())),
            0.5);
}

TEST_F(TrackerTest, PlaneMappingAndTriangulationGiveTheBallPosition) {
  scene_->Launch({});
  const PinholeCamera side = scene_->TrueCamera("side", kW, kH);
  const PinholeCamera end = scene_->TrueCamera("end", kW, kH);
  const PlaneScaleMapping plane =
      PlaneScaleMapping::FromCamera(side, 0.0, -1.0, 1.0, 0.5, 1.5);
  BallTracker ts, te;
  double worst_plane = 0, worst_stereo = 0;
  for (int k = 0; k < 100; k += 3) {
    scene_->StepUntil(k / kFps);
    const auto rs = ts.Track(scene_->Render("side", kW, kH), scene_->time());
    const auto re = te.Track(scene_->Render("end", kW, kH), scene_->time());
    ASSERT_TRUE(rs.found && re.found);
    const cv::Vec3d truth = scene_->BallPosition();
    worst_plane = std::max(worst_plane,
                           cv::norm(plane.ToWorld(rs.blob.centroid) - truth));
    const Triangulated tr =
        Triangulate(side, rs.blob.centroid, end, re.blob.centroid);
    worst_stereo = std::max(worst_stereo, cv::norm(tr.world - truth));
    EXPECT_LT(tr.reprojection_px, 1.0);
  }
  // half a pixel is about 1.4 mm at 2.8 m; the ball stays in its plane
  EXPECT_LT(worst_plane, 0.003);
  EXPECT_LT(worst_stereo, 0.005);
  // exact on projected points
  const cv::Vec3d p(0.3, 0.0, 1.4);
  EXPECT_LT(cv::norm(plane.ToWorld(side.Project(p)) - p), 1e-9);
  const Triangulated tp =
      Triangulate(side, side.Project(p), end, end.Project(p));
  EXPECT_LT(cv::norm(tp.world - p), 1e-9);
  EXPECT_LT(
      cv::norm(BackProjectToPlane(side, side.Project(p), {0, 0, 0}, {0, 1, 0}) -
               p),
      1e-9);
}

}  // namespace
}  // namespace pg
