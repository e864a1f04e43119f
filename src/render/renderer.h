// Offscreen rendering of a MuJoCo scene into OpenCV images. Frames come out
// top-down, BGR (OpenCV's order), so the same image feeds a vision pipeline
// and the video encoder.
#ifndef PG_RENDER_RENDERER_H_
#define PG_RENDER_RENDERER_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "src/render/gl_context.h"

namespace pg {

// Which camera to render from.
struct CameraView {
  enum class Kind { kFixed, kFree, kTracking };
  Kind kind = Kind::kFree;
  std::string name;  // MJCF camera (kFixed) or tracked body (kTracking)
  double lookat[3] = {0, 0, 0};  // world frame, m (kFree)
  double distance = 2.0;         // m
  double azimuth = 90.0;         // deg
  double elevation = -20.0;      // deg

  static CameraView Fixed(const std::string& camera);
  static CameraView Free(double x, double y, double z, double distance,
                         double azimuth, double elevation);
  static CameraView Tracking(const std::string& body, double distance,
                             double azimuth, double elevation);
};

struct RenderOptions {
  int max_width = 640;  // offscreen buffer size, px
  int max_height = 480;
  bool shadows = true;
  int msaa = 0;          // multisamples; 0 is about twice as fast on llvmpipe
  int max_geoms = 2000;  // scene capacity (model geoms + decorations)
};

class Renderer {
 public:
  // Makes a GL context of its own unless `gl` is given. The offscreen buffer
  // is sized to options.max_width x max_height (MuJoCo 2.2.2 cannot resize
  // it later). Throws pg::Error if the size exceeds the GL limit.
  Renderer(const mjModel* m, const RenderOptions& options,
           GlBackend backend = GlBackend::kOsmesa);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `view` at width x height into a new top-down BGR image.
  cv::Mat Render(const mjModel* m, mjData* d, const CameraView& view, int width,
                 int height);

  // Called after mjv_updateScene to add decoration geoms (lines, markers).
  using Decorator = std::function<void(mjvScene* scene)>;
  void set_decorator(Decorator decorator) { decorator_ = std::move(decorator); }

  mjvOption& options() { return opt_; }
  const GlContext& gl() const { return *gl_; }

 private:
  void SetCamera(const mjModel* m, const mjData* d, const CameraView& view);

  std::unique_ptr<GlContext> gl_;
  RenderOptions options_;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  Decorator decorator_;
  cv::Mat rgb_;
};

}  // namespace pg

#endif  // PG_RENDER_RENDERER_H_
