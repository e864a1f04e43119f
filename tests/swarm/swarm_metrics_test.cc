// SwarmMetrics (controllers/crazyflie/swarm_metrics.h) on drones held at
// known poses (no firmware, no step): errors, separation and tilt against
// their closed forms; and the swarm_flight parameters (bindings, renamed
// keys, the step check).
#include "controllers/crazyflie/swarm_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "experiments/swarm_flight/swarm.h"
#include "tests/error_of.h"

namespace pg {
namespace {

using test::ErrorOf;

// three drones on a line 0.5 m apart, 1 m up, upright
std::unique_ptr<cf::Swarm> ThreeOnALine() {
  cf::SwarmSpec spec;
  spec.with_firmware = false;
  for (int i = 0; i < 3; ++i) {
    cf::DroneSpec d;
    d.pos = {0.5 * i, 0.0, 1.0};
    spec.model.drones.push_back(d);
  }
  auto swarm = std::make_unique<cf::Swarm>(spec);
  swarm->Start();
  return swarm;
}

TEST(SwarmMetricsTest, ScoresPositionsAgainstTheirReferences) {
  auto swarm = ThreeOnALine();
  // references 3-4-5 off for drone 0 (error 0.05 m), exact for drone 1,
  // none for drone 2
  cf::SwarmMetrics m(
      *swarm,
      [](int i, double) -> Vec3 {
        if (i == 0) return {0.03, 0.04, 1.0};
        if (i == 1) return {0.5, 0.0, 1.0};
        return {NAN, NAN, NAN};
      },
      -1.0);
  std::vector<double> row;
  m.Sample(row);
  ASSERT_EQ(row.size(), m.Columns().size());
  EXPECT_EQ(m.Columns()[1], "cf0_x_m");
  EXPECT_EQ(m.Columns()[8], "cf0_pitch_deg");
  EXPECT_EQ(row[0], 0.0);  // t_s before the first step
  nlohmann::json j;
  m.Put(j);
  // RMS over the two scored drones: sqrt((0.05^2 + 0) / 2)
  EXPECT_NEAR(j["tracking_rmse_m"].get<double>(), 0.05 / std::sqrt(2.0), 1e-12);
  // neighbours on the line: 0.5 m (the body origins as placed)
  EXPECT_NEAR(j["min_separation_m"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["max_tilt_deg"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(j["collisions"].get<int>(), 0);
}

TEST(SwarmMetricsTest, NoSeparationBeforeTheDronesAreAirborne) {
  auto swarm = ThreeOnALine();
  cf::SwarmMetrics m(
      *swarm,
      [](int, double) {
        return Vec3{NAN, NAN, NAN};
      },
      1.0);
  std::vector<double> row;
  m.Sample(row);
  nlohmann::json j;
  m.Put(j);
  // NaN (written as null): not measured
  EXPECT_TRUE(std::isnan(j["min_separation_m"].get<double>()));
  EXPECT_TRUE(std::isnan(j["tracking_rmse_m"].get<double>()));
}

// four drones on the 0.6 m floor grid, a 3 m ring: drone (0.3, 0.3) takes
// slot 0 at (3, 0) (bearing order), the same distance for all by symmetry,
// flown at 0.5 m/s
TEST(FormationScriptTest, TransferTimeIsTheLongestPathAtHalfAMetrePerSecond) {
  FormationSpec spec;
  spec.radius = 3.0;
  const Formation f(spec);
  cf::FormationSchedule s;
  EXPECT_NEAR(cf::TransferTime(s, f), std::hypot(2.7, 0.3) / 0.5, 1e-12);
  spec.radius = 0.6;  // a short path: at least 2 s
  EXPECT_EQ(cf::TransferTime(s, Formation(spec)), 2.0);
  s.move_s = 7.0;  // given: kept
  EXPECT_EQ(cf::TransferTime(s, f), 7.0);
}

TEST(SwarmBuilderTest, WheelColoursStartRedAndStayInRange) {
  const auto c0 = cf::WheelColour(0, 3);
  EXPECT_NEAR(c0[0], 1.0, 1e-12);  // hue 0: cos 0 = 1
  EXPECT_NEAR(c0[1], 0.25, 1e-4);  // cos(-2 pi / 3) = -1/2 (6.2832 ~ 2 pi)
  for (int i = 0; i < 16; ++i) {
    for (double v : cf::WheelColour(i, 16)) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
}

TEST(SwarmParamsTest, DefaultsUnitsAndRenamedKeys) {
  ParamSet p;
  SwarmParams().Declare(p);
  const SwarmSetup s = SwarmParams().Read(p);
  EXPECT_EQ(s.formation.n, 4);
  EXPECT_EQ(s.plant.mass_kg, 0.027);
  EXPECT_EQ(s.sim.timestep_s, 0.001);
  EXPECT_TRUE(s.positioning.noise);
  EXPECT_FALSE(p.Has("sim.integrator"));  // not used: not offered
  p.SetAssignment("formation.speed_m_s=0.5", "--set");
  EXPECT_EQ(SwarmParams().Read(p).formation.speed, 0.5);
  for (const auto& [old_key, new_key] :
       {std::pair{"swarm.mass", "crazyflie.mass_kg"},
        {"sim.timestep", "sim.timestep_s"},
        {"formation.height", "formation.height_m"}}) {
    const std::string e =
        ErrorOf([&] { p.SetAssignment(std::string(old_key) + "=1", "--set"); });
    EXPECT_NE(e.find(new_key), std::string::npos) << e;
  }
}

TEST(SwarmParamsTest, StepMustDivideTheFirmwareTick) {
  ParamSet p;
  SwarmParams().Declare(p);
  for (const char* ok : {"0.001", "0.0005", "0.00025", "0.0001"}) {
    p.SetAssignment(std::string("sim.timestep_s=") + ok, "--set");
    EXPECT_EQ(ErrorOf([&] { ValidateSwarmParams(p); }), "") << ok;
  }
  for (const char* bad : {"0.0003", "0.0007", "0.002"}) {
    p.SetAssignment(std::string("sim.timestep_s=") + bad, "--set");
    const std::string e = ErrorOf([&] { ValidateSwarmParams(p); });
    EXPECT_NE(e.find("'sim.timestep_s'"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace pg
