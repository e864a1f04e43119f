// Tracker speed on 1920x1200 frames of a thrown ball (seed 004's camera),
// one thread: whole-frame acquisition and the dynamic window, each against
// bare cvtColor + inRange + moments on the same pixels in the same run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "bench/ratio_reporter.h"
#include "cameras/ball_tracker.h"
#include "cameras/flight_scene.h"
#include "cameras/image_effects.h"

namespace pg {
namespace {

constexpr int kW = 1920, kH = 1200;
constexpr double kFps = 165;

struct Frames {
  std::vector<cv::Mat> images;
  std::vector<double> times;
  std::vector<BallTracker> tracking;  // tracker state just before frame k
  std::vector<cv::Rect> windows;      // the window it searches at frame k
};

const Frames& GetFrames() {
  static const Frames f = [] {
    Frames out;
    FlightScene scene({}, kW, kH);
    scene.Launch({});
    Rng rng(5);
    BallTracker tracker;
    for (int k = 0; k < 24; ++k) {
      scene.StepUntil(k / kFps);
      cv::Mat img = scene.Render("side", kW, kH);
      AddSensorNoise(img, 3.0, rng);
      out.tracking.push_back(tracker);
      const TrackResult r = tracker.Track(img, scene.time());
      out.images.push_back(img);
      out.times.push_back(scene.time());
      out.windows.push_back(r.searched);
    }
    return out;
  }();
  return f;
}

double Bare(const cv::Mat& bgr, cv::Rect roi) {
  cv::Mat hsv, mask;
  cv::cvtColor(bgr(roi), hsv, cv::COLOR_BGR2HSV);
  const HsvRange c = OrangeBall();
  cv::inRange(hsv, c.lo, c.hi, mask);
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? m.m10 / m.m00 : 0.0;
}

void BM_BareWholeFrame(benchmark::State& state) {
  const Frames& f = GetFrames();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Bare(f.images[k], cv::Rect(0, 0, kW, kH)));
    k = (k + 1) % f.images.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareWholeFrame)->Unit(benchmark::kMillisecond);

void BM_TrackerWholeFrame(benchmark::State& state) {
  const Frames& f = GetFrames();
  size_t k = 0;
  BallTracker tracker;
  for (auto _ : state) {
    tracker.Reset();  // every frame is an acquisition
    benchmark::DoNotOptimize(tracker.Track(f.images[k], f.times[k]).found);
    k = (k + 1) % f.images.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackerWholeFrame)->Unit(benchmark::kMillisecond);

void BM_BareWindow(benchmark::State& state) {
  const Frames& f = GetFrames();
  size_t k = 3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Bare(f.images[k], f.windows[k]));
    k = k + 1 < f.images.size() ? k + 1 : 3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareWindow)->Unit(benchmark::kMicrosecond);

void BM_TrackerWindowed(benchmark::State& state) {
  const Frames& f = GetFrames();
  size_t k = 3;
  for (auto _ : state) {
    BallTracker t = f.tracking[k];  // tracking, three hits behind it
    benchmark::DoNotOptimize(t.Track(f.images[k], f.times[k]).found);
    k = k + 1 < f.images.size() ? k + 1 : 3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackerWindowed)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        const auto& f = pg::GetFrames();
        double area = 0;
        for (size_t k = 3; k < f.windows.size(); ++k)
          area += f.windows[k].area();
        std::printf("mean window %.0f px^2 (%.2f%% of the frame)\n",
                    area / (f.windows.size() - 3),
                    100.0 * area / (f.windows.size() - 3) / (1920.0 * 1200.0));
        reporter.PrintRatio("BM_TrackerWholeFrame", "BM_BareWholeFrame");
        reporter.PrintRatio("BM_TrackerWindowed", "BM_BareWindow");
        reporter.PrintRatio("BM_TrackerWindowed", "BM_TrackerWholeFrame");
        reporter.PrintRatio("BM_TrackerWindowed", "BM_BareWholeFrame");
      });
}
