// The swarm builder (swarm_builder.h): one spec gives a model, plant,
// firmware and aerodynamic models whose drone counts and names agree, on
// both plants; the controller seam rejects unknown entries.
#include "controllers/crazyflie/swarm_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>

#include "controllers/crazyflie/flight_controller.h"
#include "src/sim/error.h"

namespace pg::cf {
namespace {

using ::testing::HasSubstr;

SwarmSpec Spec(int n, PlantKind plant) {
  SwarmSpec spec;
  spec.plant = plant;
  spec.model.visuals = false;
  for (int i = 0; i < n; ++i)
    spec.model.drones.push_back(DroneSpec{{0.4 * i, 0.1 * i, 1.0}});
  spec.aero = {true, true, true};  // every model binds every drone
  return spec;
}

int CountBodies(const mjModel* m) {
  int n = 0;
  while (mj_name2id(m, mjOBJ_BODY, DroneName(n).c_str()) >= 0) ++n;
  return n;
}

TEST(SwarmBuilder, CountsAndNamesAgreeOnBothPlants) {
  for (PlantKind plant : {PlantKind::kFull, PlantKind::kLean}) {
    for (int n : {1, 3, 7}) {
      Swarm swarm(Spec(n, plant));
      swarm.Start();  // binds firmware, rotors, accelerometers, aero
      EXPECT_EQ(swarm.n(), n);
      EXPECT_EQ(CountBodies(swarm.model()), n);
      ASSERT_EQ(static_cast<int>(swarm.firmwares().size()), n);
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(swarm.firmware(i).name(),
                  "crazyflie_firmware[cf" + std::to_string(i) + "]");
        // the spec's poses reach the model
        EXPECT_DOUBLE_EQ(swarm.Position(i)[0], 0.4 * i);
        EXPECT_DOUBLE_EQ(swarm.Position(i)[2], 1.0);
      }
      // full plant: 4 motor actuators per drone; lean: none
      EXPECT_EQ(swarm.model()->nu, plant == PlantKind::kFull ? 4 * n : 0);
    }
  }
}

TEST(SwarmBuilder, CountFromNAndSpacingWhenNoDronesAreListed) {
  SwarmSpec spec;
  spec.model.n = 5;
  spec.model.spacing = 0.7;
  Swarm swarm(spec);
  swarm.Start();
  EXPECT_EQ(swarm.n(), 5);
  EXPECT_EQ(CountBodies(swarm.model()), 5);
  EXPECT_DOUBLE_EQ(swarm.Position(4)[0] - swarm.Position(3)[0], 0.7);
}

TEST(SwarmBuilder, MotorBankHoldsThrustOnBothPlants) {
  for (PlantKind plant : {PlantKind::kFull, PlantKind::kLean}) {
    SwarmSpec spec = Spec(2, plant);
    spec.with_firmware = false;
    Swarm swarm(spec);
    swarm.Start();
    for (int k = 0; k < 4; ++k)
      swarm.motors().Hold(swarm.model(), swarm.sim().data(), 1, k, 0.07);
    // the lagged thrust is the held one, drone 0 untouched
    EXPECT_DOUBLE_EQ(
        swarm.motors().Thrust(swarm.model(), swarm.sim().data(), 1, 2), 0.07);
    EXPECT_DOUBLE_EQ(
        swarm.motors().Thrust(swarm.model(), swarm.sim().data(), 0, 2), 0.0);
  }
}

// A controller added with AddAfterFirmware runs after the firmware in the
// same physics step: it sees the PWM the firmware just computed.
class PwmSpy : public Controller {
 public:
  explicit PwmSpy(const Swarm& s) : swarm_(s) {}
  std::string name() const override { return "pwm_spy"; }
  double period() const override { return swarm_.sim().timestep(); }
  void Bind(const mjModel*) override {}
  void Compute(const mjModel*, mjData*) override {
    seen = swarm_.firmware(0).motor_pwm();
    ticks = swarm_.firmware(0).ticks();
  }
  std::array<double, 4> seen{};
  long ticks = -1;

 private:
  const Swarm& swarm_;
};

TEST(SwarmBuilder, AfterFirmwareControllersRunAfterItInTheSameStep) {
  SwarmSpec spec = Spec(1, PlantKind::kFull);
  spec.aero = {};
  Swarm swarm(spec);
  auto spy = std::make_shared<PwmSpy>(swarm);
  swarm.AddAfterFirmware(spy);
  swarm.Start();
  swarm.firmware(0).commander().send_setpoint(0.0, 0.0, 0.0, 40000.0);
  for (int k = 0; k < 20; ++k) {
    swarm.sim().Step();
    // the firmware's tick of this step is already counted and its PWM set
    EXPECT_EQ(spy->ticks, swarm.firmware(0).ticks());
    EXPECT_EQ(spy->seen, swarm.firmware(0).motor_pwm());
  }
  EXPECT_GT(spy->seen[0], 0.0);
  EXPECT_THROW(swarm.AddAfterFirmware(spy), Error);
}

// stream_seeds = false keeps the template's positioning seed: the noisy
// estimate then does not depend on the spec's seed (with streamed seeds it
// does).
TEST(SwarmBuilder, TemplateSeedsAreKeptWhenNotStreamed) {
  auto estimate_x = [](bool stream, std::uint64_t seed) {
    SwarmSpec spec = Spec(1, PlantKind::kLean);
    spec.aero = {};
    spec.seed = seed;
    spec.stream_seeds = stream;
    spec.firmware.positioning.noise = true;
    spec.firmware.positioning.seed = 77;
    Swarm swarm(spec);
    swarm.Start();
    swarm.firmware(0).commander().send_position_setpoint(0.0, 0.0, 1.0, 0.0);
    for (int k = 0; k < 200; ++k) swarm.sim().Step();
    return swarm.firmware(0).estimate().position[0];
  };
  EXPECT_EQ(estimate_x(false, 1), estimate_x(false, 2));
  EXPECT_NE(estimate_x(true, 1), estimate_x(true, 2));
}

TEST(FlightControllerSeam, PidIsTheFirstEntryAndUnknownNamesAreRejected) {
  ASSERT_FALSE(ControllerTable().empty());
  EXPECT_STREQ(ControllerTable()[0].name, "pid");
  EXPECT_EQ(MakeFlightController("pid", DefaultGains())->name(), "pid");
  SwarmSpec spec = Spec(1, PlantKind::kLean);
  spec.firmware.controller = "mellinger";
  try {
    Swarm swarm(spec);
    FAIL() << "expected pg::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'mellinger'"));
    EXPECT_THAT(e.what(), HasSubstr("valid: pid"));
  }
}

}  // namespace
}  // namespace pg::cf
