#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "src/render/frames.h"
#include "src/render/video_encoder.h"
#include "src/sim/error.h"

namespace pg {
namespace {

namespace fs = std::filesystem;

std::string RunCommand(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (fgets(buf, sizeof(buf), p)) out += buf;
  pclose(p);
  return out;
}

TEST(VideoEncoderTest, WritesBrowserPlayableH264) {
  const fs::path dir = fs::temp_directory_path() / "pg_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "v.mp4").string();
  {
    VideoEncoder enc(path, 30.0, 320, 240, 4);
    for (int i = 0; i < 45; ++i) {
      cv::Mat f(240, 320, CV_8UC3, cv::Scalar(i * 5, 100, 255 - i * 5));
      cv::circle(f, {10 + 6 * i, 120}, 12, cv::Scalar(0, 128, 255), -1);
      enc.Push(f);
    }
    // not visible under its name until closed
    EXPECT_FALSE(fs::exists(path));
    enc.Close();
    EXPECT_EQ(enc.frames_written(), 45);
  }
  ASSERT_TRUE(fs::exists(path));
  const std::string probe = RunCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames -of csv=p=0 '" +
      path + "'");
  EXPECT_THAT(probe, ::testing::HasSubstr("h264"));
  EXPECT_THAT(probe, ::testing::HasSubstr("yuv420p"));
  EXPECT_THAT(probe, ::testing::HasSubstr("45"));
  // and opencv decodes what it wrote
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  for (cv::Mat f; cap.read(f);) ++n;
  EXPECT_EQ(n, 45);
  fs::remove_all(dir);
}

TEST(VideoEncoderTest, BadSizeAndWrongFramesAreErrors) {
  const fs::path dir = fs::temp_directory_path() / "pg_video_bad";
  fs::create_directories(dir);
  EXPECT_THROW(VideoEncoder((dir / "odd.mp4").string(), 30, 321, 240), Error);
  VideoEncoder enc((dir / "ok.mp4").string(), 30, 64, 48);
  EXPECT_THROW(enc.Push(cv::Mat(40, 64, CV_8UC3)), Error);
  enc.Close();
  // a video with no frames leaves no file
  EXPECT_FALSE(fs::exists(dir / "ok.mp4"));
  fs::remove_all(dir);
}

TEST(FrameClockTest, FramesAtMultiplesOfThePeriodNotEveryStep) {
  FrameClock clock(30.0);
  std::vector<double> taken;
  const double dt = 0.0005;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * dt;
    if (clock.Due(t)) taken.push_back(t);
  }
  // [0, 1] s holds frames at 0, 1/30, ..., 30/30
  ASSERT_EQ(taken.size(), 31u);
  for (size_t i = 0; i < taken.size(); ++i) {
    // each frame is the first step at or after i/30
    EXPECT_GE(taken[i], i / 30.0 - 1e-6);
    EXPECT_LT(taken[i], i / 30.0 + dt);
  }
}

TEST(FramesTest, TileAndOverlay) {
  cv::Mat a(20, 30, CV_8UC3, cv::Scalar(255, 0, 0));
  cv::Mat b(20, 30, CV_8UC3, cv::Scalar(0, 255, 0));
  cv::Mat c(20, 30, CV_8UC3, cv::Scalar(0, 0, 255));
  const cv::Mat t = TileFrames({a, b, c}, 2);
  EXPECT_EQ(t.cols, 60);
  EXPECT_EQ(t.rows, 40);
  EXPECT_EQ(t.at<cv::Vec3b>(5, 35), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(t.at<cv::Vec3b>(25, 5), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(t.at<cv::Vec3b>(25, 35), cv::Vec3b(0, 0, 0));
  cv::Mat big(100, 200, CV_8UC3, cv::Scalar(40, 40, 40));
  DrawOverlay(big, {"t = 1.000 s"});
  EXPECT_GT(cv::countNonZero(cv::Mat(big != 40).reshape(1)), 50);
}

}  // namespace
}  // namespace pg
