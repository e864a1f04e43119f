#include "src/render/frames.h"

#include <opencv2/imgproc.hpp>

#include "src/sim/error.h"

namespace pg {

bool FrameClock::Due(double t) {
  // half a microsecond of slack absorbs rounding in accumulated sim time
  const double next_time = static_cast<double>(next_) / fps_;
  if (t + 5e-7 < next_time) return false;
  // skip frames the caller stepped over, keeping the k / fps grid
  next_ = static_cast<std::int64_t>(std::floor((t + 5e-7) * fps_)) + 1;
  return true;
}

void DrawOverlay(cv::Mat& image, const std::vector<std::string>& lines,
                 double scale) {
  const int line_height = static_cast<int>(30 * scale) + 6;
  int y = line_height;
  for (const auto& line : lines) {
    const cv::Point at(8, y);
    cv::putText(image, line, at, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(image, line, at, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    y += line_height;
  }
}

cv::Mat TileFrames(const std::vector<cv::Mat>& frames, int cols) {
  if (frames.empty()) throw Error("TileFrames: no frames");
  cols = std::max(1, std::min<int>(cols, static_cast<int>(frames.size())));
  const int rows = (static_cast<int>(frames.size()) + cols - 1) / cols;
  const cv::Size size = frames[0].size();
  cv::Mat out(size.height * rows, size.width * cols, frames[0].type(),
              cv::Scalar::all(0));
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].size() != size || frames[i].type() != frames[0].type()) {
      throw Error("TileFrames: frames differ in size or type");
    }
    const int r = static_cast<int>(i) / cols;
    const int c = static_cast<int>(i) % cols;
    frames[i].copyTo(out(
        cv::Rect(c * size.width, r * size.height, size.width, size.height)));
  }
  return out;
}

}  // namespace pg
