// H.264 in MP4 through FFmpeg's libraries (libavformat, libavcodec with
// libx264, libswscale): BGR frames in, yuv420p H.264 out, which browsers
// play. Unlike OpenCV 4.6's VideoWriter it lets us choose the x264 preset
// and thread count, which matters on a 2-core machine where the encoder
// shares the CPU with the software renderer. Not thread-safe: one thread
// writes.
#ifndef PG_RENDER_H264_WRITER_H_
#define PG_RENDER_H264_WRITER_H_

#include <opencv2/core.hpp>
#include <string>

namespace pg {

struct H264Options {
  std::string preset = "veryfast";  // x264 preset: speed vs size
  int crf = 23;                     // constant quality (lower is better)
  int threads = 1;  // encoder threads (the renderer has the rest)
};

class H264Writer {
 public:
  // Opens `path` (the container is MP4 whatever the extension). Throws
  // pg::Error naming the file when the encoder or the file cannot be set up.
  H264Writer(const std::string& path, double fps, int width, int height,
             const H264Options& options = {});
  ~H264Writer();
  H264Writer(const H264Writer&) = delete;
  H264Writer& operator=(const H264Writer&) = delete;

  // Encodes one BGR frame of the opened size.
  void Write(const cv::Mat& bgr);
  // Flushes the encoder and writes the MP4 trailer (also by the destructor).
  void Close();

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace pg

#endif  // PG_RENDER_H264_WRITER_H_
