#include "src/render/renderer.h"

#include <opencv2/imgproc.hpp>

#include "src/sim/callbacks.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg {

CameraView CameraView::Fixed(const std::string& camera) {
  CameraView v;
  v.kind = Kind::kFixed;
  v.name = camera;
  return v;
}

CameraView CameraView::Free(double x, double y, double z, double distance,
                            double azimuth, double elevation) {
  CameraView v;
  v.kind = Kind::kFree;
  v.lookat[0] = x;
  v.lookat[1] = y;
  v.lookat[2] = z;
  v.distance = distance;
  v.azimuth = azimuth;
  v.elevation = elevation;
  return v;
}

CameraView CameraView::Tracking(const std::string& body, double distance,
                                double azimuth, double elevation) {
  CameraView v;
  v.kind = Kind::kTracking;
  v.name = body;
  v.distance = distance;
  v.azimuth = azimuth;
  v.elevation = elevation;
  return v;
}

Renderer::Renderer(const mjModel* m, const RenderOptions& options,
                   GlBackend backend)
    : gl_(std::make_unique<GlContext>(backend)), options_(options) {
  InstallMujocoHooks();
  const int limit = gl_->max_renderbuffer_size();
  if (limit > 0 && (options.max_width > limit || options.max_height > limit)) {
    throw Error("render size " + std::to_string(options.max_width) + "x" +
                std::to_string(options.max_height) +
                " exceeds the GL limit of " + std::to_string(limit) + " px");
  }
  if (options.max_width < 1 || options.max_height < 1) {
    throw Error("render size must be positive");
  }
  // the offscreen buffer is allocated from the model's visual settings
  auto sized = CopyModel(m);
  sized->vis.global.offwidth = options.max_width;
  sized->vis.global.offheight = options.max_height;
  sized->vis.quality.offsamples = options.msaa;
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjv_makeScene(sized.get(), &scn_, options.max_geoms);
  try {
    mjr_makeContext(sized.get(), &con_, mjFONTSCALE_100);
  } catch (const Error& e) {
    mjv_freeScene(&scn_);
    throw Error(std::string("cannot create the offscreen renderer: ") +
                e.what());
  }
  // osmesa starts on the window buffer
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    throw Error("offscreen framebuffer is not supported by this GL context");
  }
  scn_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
}

Renderer::~Renderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void Renderer::SetCamera(const mjModel* m, const mjData* d,
                         const CameraView& view) {
  switch (view.kind) {
    case CameraView::Kind::kFixed:
      cam_.type = mjCAMERA_FIXED;
      cam_.fixedcamid = RequireId(m, mjOBJ_CAMERA, view.name, "renderer");
      break;
    case CameraView::Kind::kTracking: {
      // mujoco's own tracking camera eases its look-at point towards the
      // body over many frames; looking straight at the body's subtree
      // centre of mass keeps it centred from the first frame and makes the
      // frame independent of which views were rendered before
      const int body = RequireId(m, mjOBJ_BODY, view.name, "renderer");
      cam_.type = mjCAMERA_FREE;
      for (int i = 0; i < 3; ++i) cam_.lookat[i] = d->subtree_com[3 * body + i];
      cam_.distance = view.distance;
      cam_.azimuth = view.azimuth;
      cam_.elevation = view.elevation;
      break;
    }
    case CameraView::Kind::kFree:
      cam_.type = mjCAMERA_FREE;
      for (int i = 0; i < 3; ++i) cam_.lookat[i] = view.lookat[i];
      cam_.distance = view.distance;
      cam_.azimuth = view.azimuth;
      cam_.elevation = view.elevation;
      break;
  }
}

cv::Mat Renderer::Render(const mjModel* m, mjData* d, const CameraView& view,
                         int width, int height) {
  if (width > options_.max_width || height > options_.max_height || width < 1 ||
      height < 1) {
    throw Error("render size " + std::to_string(width) + "x" +
                std::to_string(height) + " is outside the offscreen buffer " +
                std::to_string(options_.max_width) + "x" +
                std::to_string(options_.max_height));
  }
  gl_->MakeCurrent();
  SetCamera(m, d, view);
  mjv_updateScene(m, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  if (decorator_) decorator_(&scn_);
  const mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &scn_, &con_);
  // gl rows are bottom-up rgb: flip and reorder for opencv
  rgb_.create(height, width, CV_8UC3);
  mjr_readPixels(rgb_.data, nullptr, viewport, &con_);
  cv::Mat flipped, bgr;
  cv::flip(rgb_, flipped, 0);
  cv::cvtColor(flipped, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace pg
