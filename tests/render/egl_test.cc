// The EGL (surfaceless) backend, in its own process: a process loads one GL
// library only.
#include <gtest/gtest.h>

#include "src/render/renderer.h"
#include "src/sim/error.h"
#include "tests/render/render_checks.h"

namespace pg {
namespace {

TEST(EglTest, RendersTheSameProjectionAsOsmesa) {
  ModelPtr m = LoadModelFile(MjcfPath("ball_throw.xml"));
  RenderOptions o;
  o.shadows = false;
  Renderer r(m.get(), o, GlBackend::kEgl);
  EXPECT_EQ(r.gl().backend(), GlBackend::kEgl);
  DataPtr d(mj_makeData(m.get()));
  const auto res =
      test::RenderBallAt(r, m.get(), d.get(), 0.3, 0.1, 1.1, 640, 480);
  EXPECT_LT(res.error_px, 0.5);
}

TEST(EglTest, SecondBackendInOneProcessIsRefused) {
  // ctest runs each case in its own process: load egl here first
  GlContext egl(GlBackend::kEgl);
  EXPECT_THROW({ GlContext ctx(GlBackend::kOsmesa); }, Error);
}

}  // namespace
}  // namespace pg
