// The partitioned swarm engine (partitioned_swarm.h) against the single
// world (the reference): free flights, a collision of two drones that start
// in different worlds, downwash from one world onto another, and the same
// bits with one and two threads.
#include "controllers/crazyflie/partitioned_swarm.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "controllers/crazyflie/swarm_builder.h"
#include "src/sim/error.h"
#include "src/sim/step_pool.h"

namespace pg::cf {
namespace {

struct Flight {
  std::vector<DroneSpec> drones;
  std::vector<std::array<double, 3>> goals;
  bool downwash = false;
  bool hover_start = false;  // motors at hover thrust (drones in the air)
};

std::unique_ptr<Swarm> Fly(const Flight& f, SwarmEngine engine,
                           int partitions = 2, int threads = 1) {
  SwarmSpec spec = LeanFirmwareSwarm("partition_test", f.drones, kMass, 0.001,
                                     /*visuals=*/false);
  spec.seed = 7;
  spec.aero.downwash = f.downwash;
  spec.engine = engine;
  spec.partitioning = {partitions, threads};
  auto s = std::make_unique<Swarm>(spec);
  s->Start();
  for (int i = 0; i < s->n(); ++i) {
    const auto& g = f.goals[i];
    s->firmware(i).commander().send_position_setpoint(g[0], g[1], g[2], 0);
    for (int k = 0; f.hover_start && k < 4; ++k)
      s->motors().Hold(s->model(), s->sim().data(), i, k, kMass * kGravity / 4);
  }
  return s;
}

// largest position difference of any drone over `steps` steps [m]
double MaxDeviation(Swarm& a, Swarm& b, int steps) {
  double worst = 0.0;
  for (int t = 0; t < steps; ++t) {
    a.sim().Step();
    b.sim().Step();
    for (int i = 0; i < a.n(); ++i) {
      const auto p = a.Position(i), q = b.Position(i);
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(p[k] - q[k]));
    }
  }
  return worst;
}

// six drones on a 0.5 m grid, each flying 0.4 m sideways and up
Flight Grid(double z) {
  Flight f;
  for (int i = 0; i < 6; ++i) {
    DroneSpec d;
    d.pos = {0.5 * (i % 3), 0.5 * (i / 3), z};
    f.drones.push_back(d);
    f.goals.push_back({d.pos[0] + 0.4, d.pos[1] - 0.2, 1.0});
  }
  f.hover_start = z > 0.5;
  return f;
}

TEST(PartitionedSwarm, FreeFlightInTheAirIsBitIdentical) {
  // no contact anywhere: each drone's dynamics are per body in MuJoCo (block
  // diagonal mass matrix, no constraint rows), so its world does not matter
  const Flight f = Grid(1.0);
  auto single = Fly(f, SwarmEngine::kSingle);
  auto parts = Fly(f, SwarmEngine::kPartitioned, 3);
  EXPECT_EQ(MaxDeviation(*single, *parts, 2000), 0.0);
  EXPECT_EQ(parts->engine()->migrations(), 0);
  EXPECT_GT(single->Position(0)[0], 0.3);  // it did fly
}

TEST(PartitionedSwarm, TakeOffFromTheFloorAgreesToSolverRounding) {
  // resting drones' floor contacts are solved with the other contacts of
  // their world; Newton stops on a relative improvement (tolerance 1e-8) of
  // the whole problem, so contact forces differ by rounding: measured 3e-14 m
  // over 3 s. 1e-9 m bounds it with a margin and is 1e-6 of the motion.
  const Flight f = Grid(kRestHeight);
  auto single = Fly(f, SwarmEngine::kSingle);
  auto parts = Fly(f, SwarmEngine::kPartitioned, 2);
  EXPECT_LT(MaxDeviation(*single, *parts, 2500), 1e-9);
  EXPECT_GT(single->Position(3)[2], 0.8);  // it took off
}

// two drones 0.6 m apart at 1 m, each told to fly through the other's place
Flight HeadOn() {
  Flight f;
  f.drones = {DroneSpec{{0.0, 0.0, 1.0}}, DroneSpec{{0.6, 0.0, 1.0}}};
  f.goals = {{0.8, 0.0, 1.0}, {-0.2, 0.0, 1.0}};
  f.hover_start = true;
  return f;
}

TEST(PartitionedSwarm, DronesOfTwoWorldsCollideAsInOne) {
  const Flight f = HeadOn();
  auto single = Fly(f, SwarmEngine::kSingle);
  auto parts = Fly(f, SwarmEngine::kPartitioned, 2);
  ASSERT_NE(parts->engine()->PartitionOf(0), parts->engine()->PartitionOf(1));
  int contacts_single = 0, contacts_parts = 0;
  double worst = 0.0, closest = 1.0;
  for (int t = 0; t < 1500; ++t) {
    single->sim().Step();
    parts->sim().Step();
    contacts_single += single->DroneContacts() > 0;
    contacts_parts += parts->DroneContacts() > 0;
    for (int i = 0; i < 2; ++i) {
      const auto p = single->Position(i), q = parts->Position(i);
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(p[k] - q[k]));
    }
    const auto a = parts->Position(0), b = parts->Position(1);
    closest =
        std::min(closest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  // they met in one world and MuJoCo kept them apart, in contact for as many
  // steps as in the single world
  EXPECT_EQ(parts->engine()->PartitionOf(0), parts->engine()->PartitionOf(1));
  EXPECT_EQ(parts->engine()->migrations(), 1);
  EXPECT_GT(contacts_parts, 10);
  EXPECT_EQ(contacts_parts, contacts_single);
  EXPECT_GT(closest, 0.08);  // boxes 0.1 m wide: touching, not through
  // the contact is solved in a world of two bodies either way: same bits
  EXPECT_EQ(worst, 0.0);
}

TEST(PartitionedSwarm, DownwashAcrossWorldsEqualsTheSingleWorld) {
  // drone 1 hovers 0.3 m under drone 0, in the other world
  Flight f;
  f.drones = {DroneSpec{{0.0, 0.0, 1.3}}, DroneSpec{{0.0, 0.0, 1.0}}};
  f.goals = {{0.0, 0.0, 1.3}, {0.0, 0.0, 1.0}};
  f.hover_start = true;
  f.downwash = true;
  auto single = Fly(f, SwarmEngine::kSingle);
  auto parts = Fly(f, SwarmEngine::kPartitioned, 2);
  Flight still = f;
  still.downwash = false;
  auto calm = Fly(still, SwarmEngine::kPartitioned, 2);
  ASSERT_NE(parts->engine()->PartitionOf(0), parts->engine()->PartitionOf(1));
  EXPECT_EQ(MaxDeviation(*single, *parts, 1000), 0.0);
  for (int t = 0; t < 1000; ++t) calm->sim().Step();
  // not vacuous: the jet pushed the lower drone down (cm at first, before
  // its position loop catches up), the upper one not at all
  EXPECT_LT(parts->Position(1)[2], calm->Position(1)[2] - 1e-3);
  EXPECT_EQ(parts->Position(0)[2], calm->Position(0)[2]);
}

TEST(PartitionedSwarm, OneAndTwoThreadsGiveTheSameBits) {
  Flight f = Grid(kRestHeight);
  const Flight h = HeadOn();
  f.drones.push_back({{h.drones[0].pos[0] + 3, 0, 1.0}});
  f.drones.push_back({{h.drones[1].pos[0] + 3, 0, 1.0}});
  f.goals.push_back({h.goals[0][0] + 3, 0, 1.0});
  f.goals.push_back({h.goals[1][0] + 3, 0, 1.0});
  f.downwash = true;
  auto one = Fly(f, SwarmEngine::kPartitioned, 3, 1);
  auto two = Fly(f, SwarmEngine::kPartitioned, 3, 2);
  EXPECT_EQ(two->engine()->threads(), 2);
  EXPECT_EQ(MaxDeviation(*one, *two, 1500), 0.0);
  EXPECT_EQ(one->engine()->migrations(), two->engine()->migrations());
}

TEST(PartitionedSwarm, RefusesWhatItCannotStep) {
  Flight f = Grid(1.0);
  SwarmSpec spec =
      LeanFirmwareSwarm("partition_test", f.drones, kMass, 0.001, false);
  spec.engine = SwarmEngine::kPartitioned;
  spec.plant = PlantKind::kFull;
  EXPECT_THROW(Swarm{spec}, pg::Error);
  spec.plant = PlantKind::kLean;
  spec.model.integrator = "RK4";
  EXPECT_THROW(Swarm{spec}, pg::Error);
}

TEST(StepPool, RunsEveryIndexOnceAndRethrowsTheLowest) {
  StepPool pool(2);
  for (int round = 0; round < 200; ++round) {
    std::vector<std::atomic<int>> hits(7);
    pool.Run(7, [&](int i) { hits[i].fetch_add(1); });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
  try {
    pool.Run(5, [](int i) {
      if (i >= 2) throw std::runtime_error("task " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 2");
  }
}

}  // namespace
}  // namespace pg::cf
