#include "cameras/world_mapping.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace pg {
namespace {

cv::Mat ProjectionMatrix(const PinholeCamera& c) {
  cv::Matx34d rt;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) rt(r, k) = c.R(r, k);
    rt(r, 3) = c.t[r];
  }
  return cv::Mat(c.K * rt);
}

}  // namespace

cv::Vec3d PlaneScaleMapping::ToWorld(const cv::Point2d& px) const {
  return {x_ref + (px.x - u_ref) * sx, plane_y, z_ref + (v_ref - px.y) * sz};
}

cv::Point2d PlaneScaleMapping::ToPixel(const cv::Vec3d& w) const {
  return {u_ref + (w[0] - x_ref) / sx, v_ref - (w[2] - z_ref) / sz};
}

PlaneScaleMapping PlaneScaleMapping::FromCamera(const PinholeCamera& cam,
                                                double plane_y, double x_lo,
                                                double x_hi, double z_lo,
                                                double z_hi) {
  const cv::Point2d a = cam.Project({x_lo, plane_y, z_hi});
  const cv::Point2d b = cam.Project({x_hi, plane_y, z_lo});
  PlaneScaleMapping m;
  m.plane_y = plane_y;
  m.x_ref = x_lo;
  m.z_ref = z_hi;
  m.u_ref = a.x;
  m.v_ref = a.y;
  m.sx = (x_hi - x_lo) / (b.x - a.x);
  m.sz = (z_hi - z_lo) / (b.y - a.y);
  return m;
}

cv::Vec3d BackProjectToPlane(const PinholeCamera& cam, const cv::Point2d& px,
                             const cv::Vec3d& point, const cv::Vec3d& normal) {
  // ray in camera coordinates, then in the world: p = C + s R^T K^-1 [u v 1]
  const cv::Vec3d dir_cam = cam.K.inv() * cv::Vec3d(px.x, px.y, 1.0);
  const cv::Vec3d dir = cam.R.t() * dir_cam;
  const cv::Vec3d centre = -(cam.R.t() * cam.t);
  const double den = normal.dot(dir);
  if (std::abs(den) < 1e-12) return {NAN, NAN, NAN};
  const double s = normal.dot(point - centre) / den;
  return centre + s * dir;
}

double DepthOf(const PinholeCamera& cam, const cv::Vec3d& world) {
  return (cam.R * world + cam.t)[2];
}

Triangulated Triangulate(const PinholeCamera& a, const cv::Point2d& pa,
                         const PinholeCamera& b, const cv::Point2d& pb,
                         double sigma_px) {
  const cv::Mat p1 = ProjectionMatrix(a), p2 = ProjectionMatrix(b);
  cv::Mat x1 = (cv::Mat_<double>(2, 1) << pa.x, pa.y);
  cv::Mat x2 = (cv::Mat_<double>(2, 1) << pb.x, pb.y);
  cv::Mat h;
  cv::triangulatePoints(p1, p2, x1, x2, h);
  Triangulated t;
  const double w = h.at<double>(3);
  t.world = {h.at<double>(0) / w, h.at<double>(1) / w, h.at<double>(2) / w};
  const cv::Point2d ra = a.Project(t.world), rb = b.Project(t.world);
  t.reprojection_px = std::max(cv::norm(ra - pa), cv::norm(rb - pb));
  t.sigma_m = sigma_px * std::max(DepthOf(a, t.world) / a.K(0, 0),
                                  DepthOf(b, t.world) / b.K(0, 0));
  return t;
}

}  // namespace pg
