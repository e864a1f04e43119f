#include "cameras/pinhole.h"

#include <cmath>
#include <numbers>

#include "src/sim/model.h"

namespace pg {

double FocalFromFovy(double fovy_deg, int height) {
  return 0.5 * height / std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
}

cv::Point2d PinholeCamera::Project(const cv::Vec3d& world) const {
  const cv::Vec3d c = R * world + t;
  if (c[2] <= 0) return {NAN, NAN};
  const cv::Vec3d p = K * (c / c[2]);
  return {p[0], p[1]};
}

PinholeCamera PinholeFromMujoco(const mjModel* m, const mjData* d,
                                const std::string& name, int width,
                                int height) {
  const int id = RequireId(m, mjOBJ_CAMERA, name, "pinhole camera");
  PinholeCamera cam;
  cam.width = width;
  cam.height = height;
  const double f = FocalFromFovy(m->cam_fovy[id], height);
  cam.K =
      cv::Matx33d(f, 0, 0.5 * (width - 1), 0, f, 0.5 * (height - 1), 0, 0, 1);
  // cam_xmat columns are the camera axes in world; opencv flips y and z
  const mjtNum* x = d->cam_xmat + 9 * id;
  cv::Matx33d world_from_cam(x[0], -x[1], -x[2], x[3], -x[4], -x[5], x[6],
                             -x[7], -x[8]);
  cam.R = world_from_cam.t();
  const cv::Vec3d pos(d->cam_xpos[3 * id], d->cam_xpos[3 * id + 1],
                      d->cam_xpos[3 * id + 2]);
  cam.t = -(cam.R * pos);
  return cam;
}

}  // namespace pg
