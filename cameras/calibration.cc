#include "cameras/calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "src/render/renderer.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// opencv camera axes (x right, y down, z forward) in mujoco's camera frame
const cv::Matx33d kCvFromMj(1, 0, 0, 0, -1, 0, 0, 0, -1);

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

cv::Matx33d RotX(double a) {
  return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
}
cv::Matx33d RotY(double a) {
  return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)};
}

double RotationAngleDeg(const cv::Matx33d& a, const cv::Matx33d& b) {
  const cv::Matx33d d = a * b.t();
  const double c = std::clamp((cv::trace(d) - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) / kDeg;
}

cv::Vec3d CameraCentre(const PinholeCamera& c) { return -(c.R.t() * c.t); }

void SetBoardPose(const mjModel* m, mjData* d, const Pose& p) {
  double mat[9], quat[4];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = p.R(r, c);
  }
  mju_mat2Quat(quat, mat);
  const int body = RequireId(m, mjOBJ_BODY, "board", "calibration");
  const int mocap = m->body_mocapid[body];
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = p.t[i];
  for (int i = 0; i < 4; ++i) d->mocap_quat[4 * mocap + i] = quat[i];
  mj_forward(m, d);
}

}  // namespace

std::vector<cv::Point3f> Chessboard::ObjectPoints() const {
  std::vector<cv::Point3f> pts;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      pts.emplace_back(static_cast<float>(i * square),
                       static_cast<float>(j * square), 0.0f);
    }
  }
  return pts;
}

CameraPlacement PlacementFromModel(const mjModel* m, const mjData* d,
                                   const std::string& name) {
  const int id = RequireId(m, mjOBJ_CAMERA, name, "camera placement");
  CameraPlacement p;
  const mjtNum* x = d->cam_xmat + 9 * id;
  p.axes = cv::Matx33d(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
  p.pos = {d->cam_xpos[3 * id], d->cam_xpos[3 * id + 1],
           d->cam_xpos[3 * id + 2]};
  p.fovy_deg = m->cam_fovy[id];
  return p;
}

std::string ChessboardSceneXml(const Chessboard& board,
                               const CameraPlacement& placement) {
  const double s = board.square;
  std::ostringstream x;
  x << "<mujoco model=\"chessboard\">\n"
    << "  <statistic extent=\"3\" center=\"0 0 0\"/>\n"
    << "  <visual>\n"
    << "    <headlight ambient=\"0.75 0.75 0.75\" diffuse=\"0.25 0.25 0.25\""
    << " specular=\"0 0 0\"/>\n"
    << "  </visual>\n"
    << "  <asset>\n"
    << "    <material name=\"white\" rgba=\"1 1 1 1\" specular=\"0\" "
       "shininess=\"0\"/>\n"
    << "    <material name=\"black\" rgba=\"0.02 0.02 0.02 1\" specular=\"0\" "
       "shininess=\"0\"/>\n"
    << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <body name=\"board\" mocap=\"true\">\n";
  // white plate 0.2 mm below the black squares, a margin of one square
  const double cx = 0.5 * (board.cols - 1) * s, cy = 0.5 * (board.rows - 1) * s;
  x << "      <geom type=\"box\" material=\"white\" contype=\"0\" "
       "conaffinity=\"0\" pos=\""
    << Num(cx) << " " << Num(cy) << " -0.0022\" size=\""
    << Num(0.5 * (board.cols + 1) * s + s) << " "
    << Num(0.5 * (board.rows + 1) * s + s) << " 0.002\"/>\n";
  // black squares with their top face at z = 0: square (a, b) spans
  // [(a - 1) s, a s] x [(b - 1) s, b s]
  for (int b = 0; b <= board.rows; ++b) {
    for (int a = 0; a <= board.cols; ++a) {
      if ((a + b) % 2 != 0) continue;
      x << "      <geom type=\"box\" material=\"black\" contype=\"0\" "
           "conaffinity=\"0\" pos=\""
        << Num((a - 0.5) * s) << " " << Num((b - 0.5) * s)
        << " -0.0001\" size=\"" << Num(0.5 * s) << " " << Num(0.5 * s)
        << " 0.0001\"/>\n";
    }
  }
  x << "    </body>\n";
  const cv::Matx33d& r = placement.axes;
  x << "    <camera name=\"cam\" pos=\"" << Num(placement.pos[0]) << " "
    << Num(placement.pos[1]) << " " << Num(placement.pos[2]) << "\" xyaxes=\""
    << Num(r(0, 0)) << " " << Num(r(1, 0)) << " " << Num(r(2, 0)) << " "
    << Num(r(0, 1)) << " " << Num(r(1, 1)) << " " << Num(r(2, 1))
    << "\" fovy=\"" << Num(placement.fovy_deg) << "\"/>\n"
    << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

std::vector<Pose> CalibrationBoardPoses(const Chessboard& board,
                                        const CameraPlacement& placement,
                                        double distance, int count,
                                        double max_tilt_deg) {
  const double s = board.square;
  const cv::Vec3d centre(0.5 * (board.cols - 1) * s, 0.5 * (board.rows - 1) * s,
                         0);
  // board x right, y up in the image, printed face towards the camera
  const cv::Matx33d base(1, 0, 0, 0, -1, 0, 0, 0, -1);
  const cv::Matx33d world_from_cv = placement.axes * kCvFromMj;
  const double half_h = distance * std::tan(0.5 * placement.fovy_deg * kDeg);
  std::vector<Pose> poses;
  for (int k = 0; k < count; ++k) {
    double ax = 0, ay = 0, ox = 0, oy = 0, dz = distance;
    if (k > 0) {
      // tilts around both axes on a circle, small offsets, +-15% depth
      const double phi =
          2 * std::numbers::pi * (k - 1) / std::max(count - 1, 1);
      const double tilt = max_tilt_deg * kDeg * (k % 2 == 0 ? 1.0 : 0.6);
      ax = tilt * std::sin(phi);
      ay = tilt * std::cos(phi);
      ox = 0.2 * half_h * std::cos(1.7 * phi);
      oy = 0.15 * half_h * std::sin(2.3 * phi);
      dz = distance * (1.0 + 0.15 * std::sin(3.1 * phi));
    }
    const cv::Matx33d r_cb = RotX(ax) * RotY(ay) * base;
    const cv::Vec3d t_cb = cv::Vec3d(ox, oy, dz) - r_cb * centre;
    Pose p;
    p.R = world_from_cv * r_cb;
    p.t = placement.pos + world_from_cv * t_cb;
    poses.push_back(p);
  }
  return poses;
}

std::optional<std::vector<cv::Point2f>> FindChessboard(
    const cv::Mat& bgr, const Chessboard& board) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> c;
  if (!cv::findChessboardCorners(
          grey, board.PatternSize(), c,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return std::nullopt;
  }
  const int n = board.cols;
  // window about 40% of a square, within 3..11 px half-size
  const double step = cv::norm(c[1] - c[0]);
  const int win = std::clamp(static_cast<int>(0.4 * step), 3, 11);
  cv::cornerSubPix(
      grey, c, cv::Size(win, win), cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100,
                       1e-4));
  // a front view has x right and y up: a mirrored order has the other sign
  const cv::Point2f ex = c[1] - c[0], ey = c[n] - c[0];
  if (ex.x * ey.y - ex.y * ey.x > 0) {
    for (int j = 0; j < board.rows; ++j) {
      std::reverse(c.begin() + j * n, c.begin() + (j + 1) * n);
    }
  }
  // the square outside corner 0 is black; else the order is rotated by 180
  auto sample = [&](cv::Point2f p) {
    const int u =
        std::clamp(static_cast<int>(std::lround(p.x)), 0, grey.cols - 1);
    const int v =
        std::clamp(static_cast<int>(std::lround(p.y)), 0, grey.rows - 1);
    return static_cast<int>(grey.at<uchar>(v, u));
  };
  const cv::Point2f dx = c[1] - c[0], dy = c[n] - c[0];
  if (sample(c[0] - 0.5f * dx - 0.5f * dy) >
      sample(c[0] + 0.5f * dx - 0.5f * dy)) {
    std::reverse(c.begin(), c.end());
  }
  return c;
}

PinholeCamera CameraFromBoardView(const cv::Matx33d& K, int width, int height,
                                  const Chessboard& board,
                                  const Pose& world_from_board,
                                  const std::vector<cv::Point2f>& corners) {
  cv::Mat rvec, tvec;
  cv::solvePnP(board.ObjectPoints(), corners, cv::Mat(K),
               cv::Mat::zeros(1, 5, CV_64F), rvec, tvec, false,
               cv::SOLVEPNP_ITERATIVE);
  cv::Mat r_cb_mat;
  cv::Rodrigues(rvec, r_cb_mat);
  const cv::Matx33d r_cb(r_cb_mat);
  const cv::Vec3d t_cb(tvec.at<double>(0), tvec.at<double>(1),
                       tvec.at<double>(2));
  // camera from world = camera from board * (world from board)^-1
  PinholeCamera cam;
  cam.K = K;
  cam.width = width;
  cam.height = height;
  cam.R = r_cb * world_from_board.R.t();
  cam.t = t_cb - cam.R * world_from_board.t;
  return cam;
}

CalibrationResult CalibrateCamera(const CameraPlacement& placement,
                                  const Chessboard& board,
                                  const CalibrationOptions& o) {
  const ModelPtr model =
      LoadModelString(ChessboardSceneXml(board, placement), "chessboard scene");
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderOptions ro;
  ro.max_width = o.width;
  ro.max_height = o.height;
  ro.shadows = false;
  ro.msaa = o.msaa;
  Renderer renderer(model.get(), ro, o.backend);

  double distance = o.distance;
  if (distance <= 0) {
    const double board_h = (board.rows + 1.5) * board.square;
    distance = board_h / (0.6 * 2 * std::tan(0.5 * placement.fovy_deg * kDeg));
  }
  const std::vector<Pose> poses = CalibrationBoardPoses(
      board, placement, distance, o.views, o.max_tilt_deg);

  // corners of every view that shows the whole board
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  std::optional<std::vector<cv::Point2f>> reference;
  for (size_t k = 0; k < poses.size(); ++k) {
    SetBoardPose(model.get(), data.get(), poses[k]);
    const cv::Mat img = renderer.Render(
        model.get(), data.get(), CameraView::Fixed("cam"), o.width, o.height);
    auto corners = FindChessboard(img, board);
    if (!corners) continue;
    if (k == 0) reference = *corners;
    object.push_back(board.ObjectPoints());
    image.push_back(std::move(*corners));
  }
  if (image.size() < 4 || !reference) {
    throw Error("calibration: the board was found in " +
                std::to_string(image.size()) + " of " +
                std::to_string(poses.size()) +
                " views (need 4 and the reference view)");
  }

  CalibrationResult r;
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  r.distortion = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  r.rms_px = cv::calibrateCamera(
      object, image, cv::Size(o.width, o.height), K, r.distortion, rvecs, tvecs,
      cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 |
          cv::CALIB_ZERO_TANGENT_DIST,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100,
                       1e-12));
  r.views_used = static_cast<int>(image.size());

  // the reference board is where the scene put it: that gives the pose
  r.camera = CameraFromBoardView(cv::Matx33d(K), o.width, o.height, board,
                                 poses[0], *reference);
  r.ground_truth =
      PinholeFromMujoco(model.get(), data.get(), "cam", o.width, o.height);
  const cv::Matx33d& kt = r.ground_truth.K;
  r.focal_error = std::max(std::abs(r.camera.K(0, 0) - kt(0, 0)) / kt(0, 0),
                           std::abs(r.camera.K(1, 1) - kt(1, 1)) / kt(1, 1));
  r.principal_error_px =
      std::hypot(r.camera.K(0, 2) - kt(0, 2), r.camera.K(1, 2) - kt(1, 2));
  r.rotation_error_deg = RotationAngleDeg(r.camera.R, r.ground_truth.R);
  r.position_error_m =
      cv::norm(CameraCentre(r.camera) - CameraCentre(r.ground_truth));
  return r;
}

}  // namespace pg
