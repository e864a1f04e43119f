// Frame timing and composition: when to take a frame, text overlays, and
// tiling several camera views into one image.
#ifndef PG_RENDER_FRAMES_H_
#define PG_RENDER_FRAMES_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace pg {

// Frames are due when simulated time crosses k / fps (k = 0, 1, ...), not at
// every physics step. Frame times are computed from k, so they do not drift.
class FrameClock {
 public:
  explicit FrameClock(double fps) : fps_(fps) {}
  // True (once) when t has reached the next frame time.
  bool Due(double t);
  std::int64_t frames() const { return next_; }
  double fps() const { return fps_; }

 private:
  double fps_;
  std::int64_t next_ = 0;
};

// Draws lines of text at the top-left with a dark outline for contrast.
void DrawOverlay(cv::Mat& image, const std::vector<std::string>& lines,
                 double scale = 0.5);

// Places equally sized images on a grid of `cols` columns (row-major).
cv::Mat TileFrames(const std::vector<cv::Mat>& frames, int cols);

}  // namespace pg

#endif  // PG_RENDER_FRAMES_H_
