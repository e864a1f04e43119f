// Plant states: advanced exactly once after every physics step, with the
// data of that step's forward pass, whatever the integrator and stepping
// mode; reset by Start and Reset after their mj_forward.
#include <gtest/gtest.h>

#include <vector>

#include "src/sim/error.h"
#include "src/sim/simulation.h"
#include "tests/sim/test_models.h"

namespace pg {
namespace {

// records the slider's qacc seen at every Advance and the time it was at
class RecordingState : public PlantState {
 public:
  std::string name() const override { return "recording"; }
  void Bind(const mjModel*) override { ++binds; }
  void Reset(const mjModel*, const mjData* d) override {
    ++resets;
    reset_qacc = d->qacc[0];
    times.clear();
    qacc.clear();
  }
  void Advance(const mjModel*, const mjData* d) override {
    times.push_back(d->time);
    qacc.push_back(d->qacc[0]);
  }
  int binds = 0, resets = 0;
  double reset_qacc = 0.0;
  std::vector<double> times, qacc;
};

// a constant 2 N push on the 1 kg slider: qacc = 2 m/s^2 at every step
class Push : public Controller {
 public:
  std::string name() const override { return "push"; }
  double period() const override { return 0.001; }
  void Bind(const mjModel*) override {}
  void Compute(const mjModel*, mjData* d) override { d->ctrl[0] = 2.0; }
};

struct Case {
  std::string integrator;
  StepMode mode;
};

class PlantStateTest : public ::testing::TestWithParam<Case> {};

TEST_P(PlantStateTest, AdvancedOncePerStepAfterIt) {
  SimulationOptions opt;
  opt.mode = GetParam().mode;
  Simulation sim(
      LoadModelString(test::SliderXml(GetParam().integrator), "slider"), opt);
  auto state = std::make_shared<RecordingState>();
  sim.AddController(std::make_shared<Push>());
  sim.AddPlantState(state);
  sim.Start();
  EXPECT_EQ(state->binds, 1);
  EXPECT_EQ(state->resets, 1);
  // Start's forward pass ran before the controller: no push yet
  EXPECT_EQ(state->reset_qacc, 0.0);
  for (int i = 0; i < 50; ++i) sim.Step();
  ASSERT_EQ(state->times.size(), 50u);
  // after the step: the time has advanced, the data is that step's pass
  EXPECT_NEAR(state->times[0], 0.001, 1e-15);
  EXPECT_NEAR(state->times[49], 0.050, 1e-12);
  for (double a : state->qacc) EXPECT_NEAR(a, 2.0, 1e-12);
  sim.Reset();
  EXPECT_EQ(state->resets, 2);
  EXPECT_TRUE(state->times.empty());
}

INSTANTIATE_TEST_SUITE_P(IntegratorsAndModes, PlantStateTest,
                         ::testing::Values(Case{"Euler", StepMode::kCallbacks},
                                           Case{"RK4", StepMode::kCallbacks},
                                           Case{"implicit",
                                                StepMode::kCallbacks},
                                           Case{"Euler", StepMode::kPlain},
                                           Case{"RK4", StepMode::kPlain}));

TEST(PlantStateTest, AddingAfterStartIsRejected) {
  Simulation sim(LoadModelString(test::SliderXml(), "slider"));
  sim.Start();
  EXPECT_THROW(sim.AddPlantState(std::make_shared<RecordingState>()), Error);
}

}  // namespace
}  // namespace pg
