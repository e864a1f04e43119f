// The swarm_flight scenario end to end on the full plant with the firmware:
// take-off, rotating ring, landing, against closed forms where they exist.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controllers/crazyflie/cascade.h"
#include "experiments/swarm_flight/swarm.h"

namespace pg {
namespace {

TEST(FormationTest, SafeRadiusKeepsNeighboursApart) {
  // chord between neighbours = 2 R sin(pi / n)
  for (int n : {3, 4, 16, 64}) {
    const double r = cf::SafeRadius(n, 0.35);
    EXPECT_NEAR(2 * r * std::sin(M_PI / n), 0.35, 1e-12) << n;
  }
  FormationSpec spec;
  spec.n = 16;
  Formation f(spec);
  // slots are a permutation
  std::vector<int> seen(16, 0);
  for (int s : f.slots()) ++seen[s];
  for (int c : seen) EXPECT_EQ(c, 1);
}

TEST(SwarmFlightTest, RingIsTrackedWithThePositionLoopLag) {
  SwarmSetup setup;
  setup.formation.n = 4;
  setup.schedule.duration_s = 14.0;
  setup.positioning.noise = false;
  SwarmFlight flight(setup);
  Simulation& sim = flight.sim();
  const cf::FormationScript& script = flight.script();
  double err_sum = 0;
  int err_n = 0, contacts = 0;
  const double t_steady = flight.setup().schedule.formation_start() + 3.0;
  while (sim.time() < setup.schedule.duration_s - 1e-9) {
    sim.Step();
    contacts += flight.swarm().DroneContacts();
    const double t = sim.time();
    if (t > t_steady && t < flight.setup().schedule.land_start() &&
        sim.tick() % 10 == 0) {
      for (int i = 0; i < 4; ++i) {
        const Vec3 ref = script.Reference(i, t);
        if (std::isnan(ref[0])) continue;
        const Vec3 p = flight.swarm().Position(i);
        err_sum += std::hypot(p[0] - ref[0], p[1] - ref[1]);
        ++err_n;
      }
    }
  }
  ASSERT_GT(err_n, 100);
  // position-only set-points: the p-only position loop (kp = 2 /s) feeds a
  // velocity loop with an integrator, so in steady state the drone moves at
  // the ring speed v and trails its set-point by e = v / kp
  const double kp = cf::CascadeGains{}.x.kp;
  const double expected = setup.formation.speed / kp;
  // the set-point turns at v / R: the lag adds a radial term of relative
  // size (e / R)^2 / 2 ~ 2 %; 5 % allows it and the 500 Hz/100 Hz sampling
  std::printf("ring lag: mean %.5f m, v / kp %.5f m\n", err_sum / err_n,
              expected);
  EXPECT_NEAR(err_sum / err_n, expected, 0.05 * expected);
  EXPECT_EQ(contacts, 0);
  for (int i = 0; i < 4; ++i)
    EXPECT_LT(flight.swarm().Position(i)[2], 0.05) << "cf" << i;
}

}  // namespace
}  // namespace pg
