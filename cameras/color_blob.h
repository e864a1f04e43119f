// Colour-threshold blob detection: BGR -> HSV, inRange, the largest external
// contour, and its centroid from image moments.
#ifndef PG_CAMERAS_COLOR_BLOB_H_
#define PG_CAMERAS_COLOR_BLOB_H_

#include <opencv2/core.hpp>
#include <optional>

namespace pg {

struct HsvRange {
  cv::Scalar lo;  // OpenCV HSV: H in [0, 180), S and V in [0, 255]
  cv::Scalar hi;
};

// The table-tennis orange of mjcf/ball_throw.xml (rgba 1.0 0.45 0.0).
HsvRange OrangeBall();

struct Blob {
  cv::Point2d centroid;  // px, pixel-centre coordinates
  double area = 0;       // px^2 (moment m00 of the mask)
  cv::Rect box;
};

// Largest blob inside `roi` (whole image if empty); coordinates are in the
// full image. nullopt if no pixel matches.
std::optional<Blob> DetectBlob(const cv::Mat& bgr, const HsvRange& range,
                               cv::Rect roi = {});

}  // namespace pg

#endif  // PG_CAMERAS_COLOR_BLOB_H_
