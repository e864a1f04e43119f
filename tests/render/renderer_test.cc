#include "src/render/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "src/sim/error.h"
#include "tests/render/render_checks.h"

namespace pg {
namespace {

using ::testing::HasSubstr;

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = LoadModelFile(MjcfPath("ball_throw.xml"));
    RenderOptions o;
    o.max_width = 1280;  // larger than the model's 640x480 offscreen size
    o.max_height = 720;
    o.shadows = false;
    renderer_ = new Renderer(model_.get(), o);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    model_.reset();
  }
  static ModelPtr model_;
  static Renderer* renderer_;
};
ModelPtr RendererTest::model_;
Renderer* RendererTest::renderer_ = nullptr;

TEST_F(RendererTest, BallCentroidMatchesPinholeProjection) {
  DataPtr d(mj_makeData(model_.get()));
  // the 40 mm ball at 2.8 m spans about 8 px across at 640x480: its mask
  // centroid lies within half a pixel of the projected centre
  for (const auto& p : {std::array<double, 3>{0.0, 0.0, 1.0},
                        std::array<double, 3>{-0.6, 0.2, 1.2},
                        std::array<double, 3>{0.8, -0.3, 0.9}}) {
    const auto r = test::RenderBallAt(*renderer_, model_.get(), d.get(), p[0],
                                      p[1], p[2], 640, 480);
    EXPECT_LT(r.error_px, 0.5) << p[0] << " " << p[1] << " " << p[2];
    EXPECT_GT(r.area, 20);
  }
}

TEST_F(RendererTest, FramesAreTopDown) {
  DataPtr d(mj_makeData(model_.get()));
  const auto high = test::RenderBallAt(*renderer_, model_.get(), d.get(), 0, 0,
                                       1.3, 640, 480);
  const auto low = test::RenderBallAt(*renderer_, model_.get(), d.get(), 0, 0,
                                      0.9, 640, 480);
  // image rows grow downwards: the higher ball has the smaller row
  EXPECT_LT(high.v_px + 50, low.v_px);
}

TEST_F(RendererTest, OffscreenBufferFollowsTheRequestedSize) {
  DataPtr d(mj_makeData(model_.get()));
  // a point near the bottom-right corner of a 1280x720 view lies outside
  // the model's own 640x480 buffer: it renders only if the buffer grew
  const auto r = test::RenderBallAt(*renderer_, model_.get(), d.get(), 1.25,
                                    0.0, 0.55, 1280, 720);
  EXPECT_LT(r.error_px, 0.5);
  EXPECT_GT(r.v_px, 480);
}

TEST_F(RendererTest, RequestBeyondTheBufferIsAnError) {
  DataPtr d(mj_makeData(model_.get()));
  mj_forward(model_.get(), d.get());
  try {
    renderer_->Render(model_.get(), d.get(), CameraView::Fixed("side"), 1920,
                      1080);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("1920x1080"));
  }
  EXPECT_THROW(renderer_->Render(model_.get(), d.get(),
                                 CameraView::Fixed("no_such_camera"), 64, 48),
               Error);
}

TEST(RendererLimitsTest, BufferBeyondTheGlLimitIsAClearError) {
  ModelPtr m = LoadModelFile(MjcfPath("ball_throw.xml"));
  RenderOptions o;
  o.max_width = 40000;  // beyond any GL_MAX_RENDERBUFFER_SIZE (16384 here)
  o.max_height = 480;
  try {
    Renderer r(m.get(), o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("40000x480"));
    EXPECT_THAT(e.what(), HasSubstr("GL limit"));
  }
}

TEST(PinholeTest, FocalLengthClosedForm) {
  // fovy 90 deg: f = (h/2) / tan(45 deg) = h/2
  EXPECT_NEAR(FocalFromFovy(90.0, 480), 240.0, 1e-12);
  EXPECT_NEAR(FocalFromFovy(45.0, 1200),
              600.0 / std::tan(22.5 * std::numbers::pi / 180), 1e-9);
}

}  // namespace
}  // namespace pg
