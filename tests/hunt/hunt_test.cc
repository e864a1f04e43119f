// The hunt experiment's scene, metrics, report and sweeps: full runs on the
// plant, and determinism (the planner is tested in tests/hunting/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "controllers/hunting/hunt_decor.h"
#include "controllers/hunting/platonic.h"
#include "experiments/hunt/hunt_studies.h"

namespace pg::hunt_exp {
namespace {

using hunt::HuntSummary;

// Seed 000 prints no encirclement time (its figures 21/32 have no readable
// time axis); we allow 20 s of hunting, several times what design 1 needs.
constexpr double kEncircleLimitS = 20.0;

HuntSetup StaticFour(int design) {
  HuntSetup s;
  s.design = design;
  s.duration = s.hunt_start_s + kEncircleLimitS + 2.0;
  return s;
}

TEST(HuntRunTest, FourHuntersEncircleStaticTargetWithoutCollision) {
  for (int design : {1, 2}) {
    const HuntSummary m = RunHunt(StaticFour(design));
    EXPECT_TRUE(m.encircled) << "design " << design;
    EXPECT_LE(m.encircle_time_s, kEncircleLimitS) << "design " << design;
    EXPECT_TRUE(m.formed_at_end) << "design " << design;
    EXPECT_EQ(m.collisions, 0) << "design " << design;
    EXPECT_GT(m.min_distance_m, 0.15) << "design " << design;
    EXPECT_LT(m.final_error_max_m, 0.1) << "design " << design;
  }
}

// The seed claims the method generalises to other solids: octahedron,
// cube, icosahedron and dodecahedron on the plant, all with the defaults.
// 20 hunters sit 0.43 m apart on a dodecahedron of l = 0.6 m: the requested
// avoidance distance 0.4 m is capped at 0.6 of the edge (0.26 m), which
// keeps settled neighbours from pushing each other off their vertices (at
// 0.4 m: seeds 2-4 never encircled).
TEST(HuntRunTest, EverySolidEncirclesWithoutCollision) {
  for (const int n : {6, 8, 12, 20}) {
    HuntSetup s = StaticFour(1);
    s.hunters = n;
    const HuntSummary m = RunHunt(s);
    std::printf("%d hunters: encircled after %.2f s, min distance %.3f m\n", n,
                m.encircle_time_s, m.min_distance_m);
    EXPECT_TRUE(m.encircled) << n;
    EXPECT_LT(m.encircle_time_s, kEncircleLimitS) << n;
    EXPECT_TRUE(m.formed_at_end) << n;
    EXPECT_EQ(m.collisions, 0) << n;
    // the collision boxes are 0.1 m wide: 0.2 m leaves a body between
    // (20 hunters come to 0.22 m, pushed out of each other's jets)
    EXPECT_GT(m.min_distance_m, 0.2) << n;
  }
}

// 20 hunters, design 1, from the cluster start (the stranded
// hunters: one on the floor, one parked off its vertex), two seeds: every
// reference stays above the arena floor margin, nobody comes down, and the
// formation holds.
TEST(HuntRunTest, TwentyFromTheClusterHoldAboveTheFloor) {
  for (std::uint64_t seed : {2u, 3u}) {
    HuntSetup s = StaticFour(1);
    s.hunters = 20;
    s.cluster_start = true;
    s.seed = seed;
    s.duration = s.hunt_start_s + 15.0;
    const HuntSummary m = RunHunt(s);
    EXPECT_TRUE(m.encircled) << seed;
    EXPECT_TRUE(m.formed_at_end) << seed;
    EXPECT_GE(m.min_reference_z_m, s.arena.z_min - 1e-12) << seed;
    EXPECT_GT(m.min_hunter_z_m, 0.15) << seed;
    EXPECT_EQ(m.collisions, 0) << seed;
  }
}

TEST(HuntRunTest, SimultaneousPlanArrivesTogether) {
  HuntSetup s = StaticFour(1);
  s.improvement = true;
  const HuntSummary m = RunHunt(s);
  EXPECT_TRUE(m.encircled);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.switches, 0);
  const HuntSummary d1 = RunHunt(StaticFour(1));
  EXPECT_LT(m.arrival_spread_s, d1.arrival_spread_s);
}

// the same run twice with the visual geoms (video on), once without them
// (video off): the same trajectories and metrics, bit for bit
TEST(HuntRunTest, RunsAreBitIdenticalWithAndWithoutVideoGeoms) {
  HuntSetup s;
  s.design = 2;
  s.motion = TargetMotion::kCircle;
  s.aero.downwash = true;
  s.duration = 6.0;
  std::vector<double> trace[3];
  for (int r = 0; r < 3; ++r) {
    std::vector<double>& tr = trace[r];
    s.visuals = r < 2;
    HuntRun run(s);
    run.OnSample([&](Simulation&) {
      for (int i = 0; i <= s.hunters; ++i) {
        const Vec p = run.world().Position(i);
        tr.insert(tr.end(), {p.x(), p.y(), p.z()});
      }
    });
    run.Run();
    const HuntSummary m = run.Summary();
    tr.insert(tr.end(), {m.min_distance_m, static_cast<double>(m.switches)});
  }
  for (int r = 1; r < 3; ++r) {
    ASSERT_EQ(trace[0].size(), trace[r].size());
    EXPECT_EQ(0, std::memcmp(trace[0].data(), trace[r].data(),
                             trace[0].size() * sizeof(double)))
        << "run " << r;
  }
}

TEST(HuntRunTest, FirmwarePathFollowsACirclingTarget) {
  HuntSetup s = StaticFour(2);
  s.path = ControlPath::kFirmware;
  s.motion = TargetMotion::kCircle;
  const HuntSummary m = RunHunt(s);
  EXPECT_TRUE(m.encircled);
  EXPECT_TRUE(m.formed_at_end);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_LT(m.final_error_max_m, 0.02);
}

TEST(HuntVideoTest, DrawsVerticesAndTheEdgesOnceFormed) {
  HuntSetup s;
  s.duration = 9.0;  // design 1 has encircled by then
  HuntRun run(s);
  run.Run();
  ASSERT_TRUE(run.metrics().formed_now());
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(run.world().sim().model(), &scene, 100);
  scene.ngeom = 0;
  hunt::DrawHunt(run.world(), true, &scene);
  EXPECT_EQ(scene.ngeom, 4 + 6);  // vertex markers + tetrahedron edges
  for (int g = 4; g < scene.ngeom; ++g) {
    EXPECT_EQ(scene.geoms[g].type, mjGEOM_CAPSULE);
    // half the edge (hunters within the tolerance of their vertices)
    EXPECT_NEAR(scene.geoms[g].size[2],
                0.5 * hunt::EdgeLength(hunt::Solid::kTetrahedron, s.l), 0.05);
  }
  mjv_freeScene(&scene);
}

// Seed figure 19 on the plant: a longer pure-pursuit look-ahead cuts the
// arcs' corners, so the hunters fly shorter paths; every variant still
// encircles. The sweep writes its two plots.
TEST(HuntSweepTest, LongerLookAheadCutsCorners) {
  HuntSetup base;
  base.duration = 12.0;  // design 1 encircles within 6 s of hunting
  const std::vector<hunt::PlannerVariant> variants = hunt::LookaheadSweep();
  ASSERT_EQ(variants.size(), 3u);
  HuntSetup first = base, last = base;
  variants[0].apply(first);
  variants[2].apply(last);
  EXPECT_EQ(first.lookahead_m, 0.05);
  EXPECT_EQ(last.lookahead_m, 0.30);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "pg_hunt_sweep_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "plots");
  const nlohmann::json out =
      RunSweep("lookahead", "look-ahead", base, variants,
               [&](const std::string& f) { return (dir / f).string(); });
  ASSERT_EQ(out.size(), 3u);
  for (const auto& r : out) {
    EXPECT_TRUE(r["encircle_time_s"].is_number()) << r["label"];
    EXPECT_FALSE(r["flew_off"].get<bool>());
  }
  const double l5 = out[0]["mean_path_length_m"].get<double>();
  const double l15 = out[1]["mean_path_length_m"].get<double>();
  const double l30 = out[2]["mean_path_length_m"].get<double>();
  std::printf("mean path length: L=5 cm %.3f m, 15 cm %.3f m, 30 cm %.3f m\n",
              l5, l15, l30);
  // measured 1.48 / 1.41 / 1.36 m; 1 cm is far above the
  // hover jitter (1 mm positioning noise)
  EXPECT_GT(l5, l15 + 0.01);
  EXPECT_GT(l15, l30 + 0.01);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots/lookahead_error.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "plots/lookahead_3d.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pg::hunt_exp
