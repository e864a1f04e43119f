// The run loop's video (RunLoop::Record): a video that ends when its
// `ended` predicate turns true, while the run goes on to its duration.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>

#include "src/render/recorder.h"
#include "src/run/run_loop.h"
#include "src/sim/model.h"
#include "tests/sim/test_models.h"

namespace pg {
namespace {

namespace fs = std::filesystem;

int FramesOf(const std::string& path) {
  cv::VideoCapture cap(path);
  int n = 0;
  for (cv::Mat f; cap.read(f);) ++n;
  return n;
}

// 1 s of a falling ball at 30 frames per simulated second, 1 ms steps
int RecordFor(const fs::path& path, double end_video_at_s, double* sim_end) {
  Simulation sim(LoadModelString(test::FallingBallXml("Euler", 0.001), "b"));
  sim.Start();
  RunLoop loop(sim, {1.0, "test", false});
  VideoOptions o;
  o.width = 64;
  o.height = 48;
  auto rec = std::make_unique<Recorder>(
      sim.model(), path.string(), o,
      std::vector<CameraView>{CameraView::Free(0, 0, 0, 2, 90, -20)});
  std::function<bool()> ended;
  if (end_video_at_s >= 0) {
    ended = [&sim, end_video_at_s] { return sim.time() >= end_video_at_s; };
  }
  loop.Record(std::move(rec), {}, ended);
  loop.Run();
  *sim_end = sim.time();
  return FramesOf(path.string());
}

TEST(RunLoopVideo, EndsWhenItsPredicateTurnsTrueAndTheRunGoesOn) {
  const fs::path dir = fs::temp_directory_path() / "pg_run_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  double end_full = 0, end_short = 0;
  const int full = RecordFor(dir / "full.mp4", -1, &end_full);
  const int cut = RecordFor(dir / "cut.mp4", 0.5, &end_short);
  // frames every 1/30 s: about 30 over the second, about 15 before 0.5 s
  // (one either side for where the clock's first and last frames fall)
  EXPECT_NEAR(full, 30, 1);
  EXPECT_NEAR(cut, 15, 1);
  // the run itself still reaches its duration
  EXPECT_NEAR(end_short, 1.0, 1e-9);
  EXPECT_NEAR(end_full, 1.0, 1e-9);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pg
