#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "src/sim/error.h"
#include "src/sim/simulation.h"
#include "tests/sim/test_models.h"

namespace pg {
namespace {

using ::testing::HasSubstr;

class ConstantController : public Controller {
 public:
  explicit ConstantController(double u, double start = 0.0)
      : u_(u), start_(start) {}
  std::string name() const override { return "constant"; }
  double period() const override { return 0.001; }
  void Bind(const mjModel*) override {}
  void Compute(const mjModel*, mjData* d) override {
    d->ctrl[0] = d->time >= start_ - 1e-12 ? u_ : 0.0;
  }

 private:
  double u_;
  double start_;
};

TEST(DivergenceTest, NanControlStopsWithTimeAndWarningName) {
  Simulation sim(LoadModelString(test::SliderXml(), "slider"));
  sim.AddController(std::make_shared<ConstantController>(NAN, 0.05));
  try {
    for (int i = 0; i < 1000; ++i) sim.Step();
    FAIL() << "expected divergence";
  } catch (const DivergenceError& e) {
    EXPECT_THAT(e.what(), HasSubstr("BADCTRL"));
    // detected in the step that starts at t = 0.05
    EXPECT_NEAR(e.time(), 0.051, 1e-9);
    EXPECT_THAT(e.what(), HasSubstr("0.051"));
  }
}

TEST(DivergenceTest, UnstableSpringGivesBadQacc) {
  // a negative joint stiffness pushes the slider away exponentially, at
  // rate sqrt(1e7) = 3162 /s: qacc passes MuJoCo's 1e10 limit within ms
  Simulation sim(LoadModelString(
      "<mujoco><option timestep='0.001'/><worldbody><body>"
      "<joint name='x' type='slide' axis='1 0 0' stiffness='-1e7'/>"
      "<geom type='box' size='.1 .1 .1' mass='1'/></body></worldbody>"
      "</mujoco>",
      "unstable"));
  sim.data()->qpos[0] = 0.01;
  try {
    for (int i = 0; i < 1000; ++i) sim.Step();
    FAIL() << "expected divergence";
  } catch (const DivergenceError& e) {
    EXPECT_THAT(e.what(),
                ::testing::AnyOf(HasSubstr("BADQACC"), HasSubstr("BADQVEL"),
                                 HasSubstr("BADQPOS")));
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 0.05);
  }
}

TEST(MujocoErrorTest, MujocoErrorsBecomeExceptionsNotExits) {
  // mju_error exits the process by default; with the hooks installed it
  // throws pg::Error through mujoco's C frames (built with unwind tables)
  InstallMujocoHooks();
  try {
    mju_error("deliberate test error");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("MuJoCo: deliberate test error"));
  }
  // and a model the compiler rejects is a load error naming the model
  try {
    LoadModelString(
        "<mujoco><size nstack='50'/><worldbody><body><freejoint/>"
        "<geom size='.1'/></body></worldbody></mujoco>",
        "tiny_stack");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("tiny_stack"));
    EXPECT_THAT(e.what(), HasSubstr("Stack overflow"));
  }
}

TEST(DivergenceTest, HealthyRunDoesNotTrigger) {
  Simulation sim(LoadModelString(test::SliderXml(), "slider"));
  sim.AddController(std::make_shared<ConstantController>(1.0));
  for (int i = 0; i < 1000; ++i) sim.Step();
  // x = 1/2 a t^2 with a = 1 m/s^2 (semi-implicit euler: t (t + dt) / 2)
  EXPECT_NEAR(sim.data()->qpos[0], 0.5 * 1.0 * 1.001, 1e-9);
}

}  // namespace
}  // namespace pg
