#include "cameras/color_blob.h"

#include <opencv2/imgproc.hpp>
#include <vector>

namespace pg {

HsvRange OrangeBall() {
  return {cv::Scalar(5, 120, 80), cv::Scalar(25, 255, 255)};
}

std::optional<Blob> DetectBlob(const cv::Mat& bgr, const HsvRange& range,
                               cv::Rect roi) {
  if (roi.area() == 0) roi = cv::Rect(0, 0, bgr.cols, bgr.rows);
  roi &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (roi.area() == 0) return std::nullopt;
  cv::Mat hsv, mask;
  cv::cvtColor(bgr(roi), hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, range.lo, range.hi, mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (contours.empty()) return std::nullopt;
  // the largest contour's bounding box, then pixel moments inside it
  size_t best = 0;
  double best_area = -1;
  for (size_t i = 0; i < contours.size(); ++i) {
    const double a = cv::contourArea(contours[i]);
    if (a > best_area) {
      best_area = a;
      best = i;
    }
  }
  const cv::Rect box = cv::boundingRect(contours[best]);
  const cv::Moments mo = cv::moments(mask(box), true);
  if (mo.m00 <= 0) return std::nullopt;
  Blob b;
  b.area = mo.m00;
  b.centroid = {roi.x + box.x + mo.m10 / mo.m00,
                roi.y + box.y + mo.m01 / mo.m00};
  b.box = box + roi.tl();
  return b;
}

}  // namespace pg
