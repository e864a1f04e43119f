// Video pipeline speed and memory.
//   bench_video speed [frames]   render-only vs render+encode at 640x480
//                                with shadows, same run, alternating blocks
//   bench_video memory [frames]  resident memory over a long 1920x1200
//                                recording (the frame queue is bounded)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "src/render/recorder.h"
#include "src/sim/free_body.h"
#include "src/sim/model.h"
#include "src/sim/simulation.h"

namespace pg {
namespace {

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// resident set size now, MiB
double RssMiB() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0;
}

// the ball_throw scene with the ball moving, so every frame differs
struct Scene {
  ModelPtr model = LoadModelFile(MjcfPath("ball_throw.xml"));
  Simulation sim{model};
  Scene() {
    const FreeJoint j = FindFreeJoint(model.get(), "ball");
    SetFreeState(model.get(), sim.data(), j, {-1.3, 0, 1.0}, {1, 0, 0, 0},
                 {3, 0, 2}, {0, 0, 0});
  }
  void Advance() {
    for (int i = 0; i < 16; ++i) sim.Step();
  }
};

int Speed(int frames) {
  Scene scene;
  const int w = 640, h = 480;
  RenderOptions ro;
  ro.max_width = w;
  ro.max_height = h;
  ro.shadows = true;
  Renderer renderer(scene.model.get(), ro);
  const CameraView view = CameraView::Fixed("side");
  std::vector<double> render_fps, video_fps;
  std::int64_t waits = 0;
  for (int rep = 0; rep < 3; ++rep) {
    // render only: the frame is made and dropped
    double t0 = Now();
    for (int i = 0; i < frames; ++i) {
      scene.Advance();
      cv::Mat f =
          renderer.Render(scene.model.get(), scene.sim.data(), view, w, h);
      (void)f;
    }
    render_fps.push_back(frames / (Now() - t0));
    // render and encode on the encoder thread
    const std::string path = "/tmp/pg_bench_video.mp4";
    t0 = Now();
    {
      VideoEncoder enc(path, 30, w, h);
      for (int i = 0; i < frames; ++i) {
        scene.Advance();
        enc.Push(
            renderer.Render(scene.model.get(), scene.sim.data(), view, w, h));
      }
      enc.Close();
      waits += enc.producer_waits();
    }
    video_fps.push_back(frames / (Now() - t0));
    std::remove(path.c_str());
  }
  std::sort(render_fps.begin(), render_fps.end());
  std::sort(video_fps.begin(), video_fps.end());
  const double r = render_fps[1], v = video_fps[1];
  std::printf("renderer: %s\n", renderer.gl().renderer().c_str());
  std::printf("render only      %.1f fps (median of 3 x %d frames)\n", r,
              frames);
  std::printf("render + encode  %.1f fps (median of 3 x %d frames)\n", v,
              frames);
  std::printf("ratio video/render-only = %.3f; encoder queue full %lld times\n",
              v / r, static_cast<long long>(waits));
  return 0;
}

int Memory(int frames) {
  Scene scene;
  VideoOptions o;
  o.width = 1920;
  o.height = 1200;
  o.fps = 1000.0 / 16;  // one frame per 16 steps
  o.shadows = false;
  const std::string path = "/tmp/pg_bench_memory.mp4";
  Recorder rec(scene.model.get(), path, o, {CameraView::Fixed("side")});
  std::printf("frame  rss_MiB\n");
  double first = 0, peak = 0;
  const double t0 = Now();
  for (int i = 0; i < frames; ++i) {
    scene.Advance();
    rec.Observe(scene.model.get(), scene.sim.data(), {"memory benchmark"});
    const double rss = RssMiB();
    peak = std::max(peak, rss);
    // after the encoder's look-ahead and the gl buffers have filled
    if (i == frames / 5) first = rss;
    if (i % 200 == 0 || i == frames - 1) std::printf("%5d  %.1f\n", i, rss);
  }
  rec.Close();
  const double elapsed = Now() - t0;
  std::printf(
      "frames %lld in %.1f s (%.1f calls/s); rss at call %d %.1f MiB, "
      "peak %.1f MiB, growth after it %.1f MiB\n",
      static_cast<long long>(rec.frames()), elapsed, frames / elapsed,
      frames / 5, first, peak, peak - first);
  std::remove(path.c_str());
  return 0;
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "speed";
  const int frames =
      argc > 2 ? std::atoi(argv[2]) : (mode == "speed" ? 150 : 1500);
  if (mode == "speed") return pg::Speed(frames);
  if (mode == "memory") return pg::Memory(frames);
  std::fprintf(stderr, "usage: bench_video speed|memory [frames]\n");
  return 2;
}
