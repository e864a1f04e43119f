#include "cameras/calibration.h"

#include <gtest/gtest.h>

#include "cameras/flight_scene.h"
#include "src/sim/model.h"

namespace pg {
namespace {

CameraPlacement SceneCamera(const std::string& name) {
  const ModelPtr m = LoadModelString(FlightSceneXml({}), "flight scene");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  return PlacementFromModel(m.get(), d.get(), name);
}

CalibrationOptions SmallViews() {
  CalibrationOptions o;
  o.width = 640;  // the 1920x1200 aspect at a third of the size
  o.height = 400;
  o.views = 10;
  return o;
}

TEST(CalibrationTest, RecoversTheSideCameraIntrinsicsAndPose) {
  const CalibrationResult r =
      CalibrateCamera(SceneCamera("side"), Chessboard(), SmallViews());
  EXPECT_EQ(r.views_used, 10);
  EXPECT_LT(r.rms_px, 0.2);
  EXPECT_LT(r.focal_error, 0.005);  // the goal: f within 0.5 %
  EXPECT_LT(r.principal_error_px, 2.0);
  EXPECT_LT(r.rotation_error_deg, 0.2);
  EXPECT_LT(r.position_error_m, 0.01);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.distortion.at<double>(i), 0.0);
}

TEST(CalibrationTest, RecoversATiltedCamera) {
  const CalibrationResult r =
      CalibrateCamera(SceneCamera("end"), Chessboard(), SmallViews());
  EXPECT_LT(r.focal_error, 0.005);
  EXPECT_LT(r.rotation_error_deg, 0.2);
  EXPECT_LT(r.position_error_m, 0.01);
}

TEST(CalibrationTest, CornerOrderFollowsTheBoardFrame) {
  // the reference view's corners match the projection of the object points
  const CameraPlacement cam = SceneCamera("side");
  const Chessboard board;
  const ModelPtr m = LoadModelString(ChessboardSceneXml(board, cam), "board");
  DataPtr d(mj_makeData(m.get()));
  const auto poses = CalibrationBoardPoses(board, cam, 1.2, 3);
  RenderOptions ro;
  ro.max_width = 640;
  ro.max_height = 400;
  ro.msaa = 4;
  Renderer renderer(m.get(), ro);
  for (const Pose& p : poses) {
    double mat[9], quat[4];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) mat[3 * r + c] = p.R(r, c);
    }
    mju_mat2Quat(quat, mat);
    for (int i = 0; i < 3; ++i) d->mocap_pos[i] = p.t[i];
    for (int i = 0; i < 4; ++i) d->mocap_quat[i] = quat[i];
    mj_forward(m.get(), d.get());
    const cv::Mat img =
        renderer.Render(m.get(), d.get(), CameraView::Fixed("cam"), 640, 400);
    const auto corners = FindChessboard(img, board);
    ASSERT_TRUE(corners.has_value());
    const PinholeCamera truth =
        PinholeFromMujoco(m.get(), d.get(), "cam", 640, 400);
    const auto obj = board.ObjectPoints();
    double worst = 0;
    for (size_t i = 0; i < obj.size(); ++i) {
      const cv::Vec3d w = p.R * cv::Vec3d(obj[i].x, obj[i].y, obj[i].z) + p.t;
      const cv::Point2d q = truth.Project(w);
      worst = std::max(
          worst, std::hypot(q.x - (*corners)[i].x, q.y - (*corners)[i].y));
    }
    EXPECT_LT(worst, 0.5);
  }
}

}  // namespace
}  // namespace pg
