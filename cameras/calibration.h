// Camera calibration as seed 004 does it, on rendered chessboard views: a
// chessboard scene of our own (MJCF string) holding a copy of the camera to
// calibrate, OpenCV findChessboardCorners + cornerSubPix, calibrateCamera
// with the distortion fixed at zero (a rendered image is an ideal pinhole),
// then the extrinsics from one view of the board at a known world pose
// (solvePnP).
//
// Conventions: pixel coordinates are OpenCV's pixel-centre coordinates
// (u right, v down, the centre of the top-left pixel at (0, 0)); camera
// frames are OpenCV's (x right, y down, z forward); world is MuJoCo's world
// frame (z up), metres.
#ifndef PG_CAMERAS_CALIBRATION_H_
#define PG_CAMERAS_CALIBRATION_H_

#include <mujoco/mujoco.h>

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cameras/pinhole.h"
#include "src/render/gl_context.h"

namespace pg {

// A chessboard of (cols + 1) x (rows + 1) squares with cols x rows inner
// corners. Board frame: origin at the first inner corner, x along a row of
// corners, y along a column, z out of the printed face; the corners lie at
// (i * square, j * square, 0), i < cols, j < rows. The square at the
// board's -x/-y corner is black.
struct Chessboard {
  int cols = 9;
  int rows = 6;
  double square = 0.06;  // m
  cv::Size PatternSize() const { return {cols, rows}; }
  std::vector<cv::Point3f> ObjectPoints() const;
};

// Where a camera sits and what it sees: MuJoCo camera pose in the world
// (columns of `axes` are the camera's x, y, z axes; it looks along -z).
struct CameraPlacement {
  cv::Vec3d pos;     // m, world
  cv::Matx33d axes;  // world from MuJoCo camera frame
  double fovy_deg = 45;
};

// The placement of camera `name` in d's current pose (after mj_forward).
CameraPlacement PlacementFromModel(const mjModel* m, const mjData* d,
                                   const std::string& name);

// A rigid pose: world (or camera) from board.
struct Pose {
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d t;  // m
};

// MJCF of a chessboard (mocap body "board", geoms in the board frame above)
// and the camera "cam" at `placement`, headlight only, no shadows.
std::string ChessboardSceneXml(const Chessboard& board,
                               const CameraPlacement& placement);

// Board poses for calibration views: the board centre at `distance` (m)
// along the optical axis, offset in the image and tilted up to
// `max_tilt_deg`; returned as world-from-board poses for `placement`.
// views[0] faces the camera squarely (the extrinsics reference).
std::vector<Pose> CalibrationBoardPoses(const Chessboard& board,
                                        const CameraPlacement& placement,
                                        double distance, int count,
                                        double max_tilt_deg = 30);

// Inner corners of `board` in a BGR image, refined to sub-pixel, ordered to
// match Chessboard::ObjectPoints (the black corner square decides between
// the two orders OpenCV may return). nullopt if not found.
std::optional<std::vector<cv::Point2f>> FindChessboard(const cv::Mat& bgr,
                                                       const Chessboard& board);

struct CalibrationOptions {
  int width = 1920;  // px, rendered view
  int height = 1200;
  int views = 12;
  double distance = 0;  // m; 0: chosen so the board spans ~60% of the height
  double max_tilt_deg = 30;
  int msaa = 4;  // anti-aliased edges give better sub-pixel corners
  GlBackend backend = GlBackend::kOsmesa;  // the process's GL backend
};

struct CalibrationResult {
  PinholeCamera camera;        // calibrated K and world->camera pose
  PinholeCamera ground_truth;  // what the MJCF camera implies
  cv::Mat distortion;          // zeros (fixed), 1x5
  double rms_px = 0;           // calibrateCamera's reprojection RMS
  int views_used = 0;
  double focal_error = 0;         // max |f_est - f_true| / f_true over fx, fy
  double principal_error_px = 0;  // |c_est - c_true|
  double rotation_error_deg = 0;  // extrinsics: angle of R_est R_true^T
  double position_error_m = 0;    // camera centre distance
};

// Renders `options.views` chessboard views seen by a camera at `placement`,
// calibrates the intrinsics (distortion fixed at zero), and recovers the
// world pose from the squarely facing reference view whose world pose is
// known. Throws pg::Error if fewer than 4 views show the whole board.
CalibrationResult CalibrateCamera(const CameraPlacement& placement,
                                  const Chessboard& board,
                                  const CalibrationOptions& options = {});

// World-from-camera pose from one view of a board at a known world pose
// (solvePnP); returns the camera as K plus its world->camera pose.
PinholeCamera CameraFromBoardView(const cv::Matx33d& K, int width, int height,
                                  const Chessboard& board,
                                  const Pose& world_from_board,
                                  const std::vector<cv::Point2f>& corners);

}  // namespace pg

#endif  // PG_CAMERAS_CALIBRATION_H_
