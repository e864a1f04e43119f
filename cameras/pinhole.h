// The ideal pinhole camera that a MuJoCo camera renders, in OpenCV's
// conventions: K from fovy (square pixels, principal point at
// ((W-1)/2, (H-1)/2) in pixel-centre coordinates) and the world-to-camera
// pose with OpenCV's axes (x right, y down, z forward), which are MuJoCo's
// camera axes (x right, y up, looking along -z) with y and z negated.
#ifndef PG_CAMERAS_PINHOLE_H_
#define PG_CAMERAS_PINHOLE_H_

#include <mujoco/mujoco.h>

#include <opencv2/core.hpp>
#include <string>

namespace pg {

struct PinholeCamera {
  cv::Matx33d K;  // intrinsics, px
  cv::Matx33d R;  // world -> camera rotation
  cv::Vec3d t;    // world -> camera translation, m
  int width = 0;
  int height = 0;

  // Pixel coordinates (u right, v down) of a world point; z <= 0 gives NaN.
  cv::Point2d Project(const cv::Vec3d& world) const;
};

// Focal length in pixels for a vertical field of view (degrees).
double FocalFromFovy(double fovy_deg, int height);

// The camera `name` as rendered at width x height, from d's current pose
// (call after mj_forward / mj_step so cam_xpos and cam_xmat are current).
PinholeCamera PinholeFromMujoco(const mjModel* m, const mjData* d,
                                const std::string& name, int width, int height);

}  // namespace pg

#endif  // PG_CAMERAS_PINHOLE_H_
