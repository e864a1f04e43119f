#include "src/opt/pso.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "src/sim/error.h"
#include "tests/error_of.h"
#include "tests/opt/test_functions.h"

namespace pg::opt {
namespace {

using testing::Box;

TEST(PsoTest, SphereMinimumOverManySeeds) {
  // Convex bowl: with w falling to 0.4 the swarm contracts geometrically
  // onto the best point. 150 updates of 20 particles from [-5, 5]^d:
  // worst of 30 seeds measured 3e-14 (2-D) and 5e-8 (5-D); the bounds
  // (1e-10, 1e-5) leave >100x margin yet fail a search that does not
  // converge: the best of the same 3020 uniform random points is ~1e-2 in
  // 2-D and ~2 in 5-D (ball-volume estimate).
  for (int dim : {2, 5}) {
    double worst = 0.0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      PsoOptions o;
      o.particles = 20;
      o.iterations = 150;
      o.seed = seed;
      const OptResult r = MinimisePso(testing::Sphere, Box(dim, -5, 5), o);
      worst = std::max(worst, r.best_f);
      EXPECT_EQ(r.evaluations, 20 * 151);
    }
    EXPECT_LT(worst, dim == 2 ? 1e-10 : 1e-5) << dim << "-D";
  }
}

TEST(PsoTest, RosenbrockValleyOverManySeeds) {
  // The curved valley is the standard hard case; 2-D from [-2, 2]^2 with 30
  // particles and 300 updates. Near the minimum f ~ (x - 1)^T H (x - 1) / 2
  // with H's smallest eigenvalue ~0.4, so f < 1e-6 implies |x - (1, 1)| <
  // ~2.3e-3. Measured worst of 30 seeds 1.1e-7, so every seed must reach
  // f < 1e-6 (~10x margin).
  int hits = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    PsoOptions o;
    o.particles = 30;
    o.iterations = 300;
    o.seed = seed;
    const OptResult r = MinimisePso(testing::Rosenbrock, Box(2, -2, 2), o);
    if (r.best_f < 1e-6) {
      ++hits;
      EXPECT_NEAR(r.best_x[0], 1.0, 3e-3);
      EXPECT_NEAR(r.best_x[1], 1.0, 6e-3);  // x2 ~ x1^2 along the valley
    }
  }
  EXPECT_EQ(hits, 30);
}

TEST(PsoTest, BestPerIterationNeverIncreases) {
  PsoOptions o;
  o.iterations = 60;
  const OptResult r = MinimisePso(testing::Rosenbrock, Box(3, -2, 2), o);
  ASSERT_EQ(r.best_per_iteration.size(), 61u);
  for (std::size_t n = 1; n < r.best_per_iteration.size(); ++n) {
    EXPECT_LE(r.best_per_iteration[n], r.best_per_iteration[n - 1]);
  }
  EXPECT_EQ(r.best_per_iteration.back(), r.best_f);
  EXPECT_EQ(testing::Rosenbrock(r.best_x, 0), r.best_f);
}

TEST(PsoTest, BitIdenticalWhateverTheWorkers) {
  for (std::uint64_t seed : {3u, 11u}) {
    std::vector<OptResult> runs;
    for (int workers : {1, 2, 4}) {
      PsoOptions o;
      o.particles = 25;
      o.iterations = 40;
      o.seed = seed;
      o.workers = workers;
      runs.push_back(MinimisePso(testing::NoisySphere, Box(4, -3, 3), o));
    }
    for (std::size_t k = 1; k < runs.size(); ++k)
      testing::ExpectBitIdentical(runs[k], runs[0]);
  }
}

TEST(PsoTest, BatchSeamGivesTheSameSearch) {
  // The batch overload (how the sweep engine evaluates candidates) must be
  // the same search: same candidates in the same order, so the same result
  // bit for bit, and every batch is one whole iteration of the swarm.
  PsoOptions o;
  o.particles = 9;
  o.iterations = 12;
  o.seed = 5;
  const OptResult single = MinimisePso(testing::NoisySphere, Box(3, -2, 2), o);
  std::vector<std::uint64_t> iterations;
  const OptResult batched = MinimisePso(
      [&](const std::vector<Eigen::VectorXd>& xs, std::uint64_t n) {
        EXPECT_EQ(xs.size(), 9u);
        iterations.push_back(n);
        std::vector<double> f;
        for (std::size_t i = 0; i < xs.size(); ++i) {
          f.push_back(testing::NoisySphere(xs[i], CandidateStream(5, n, i)));
        }
        return f;
      },
      Box(3, -2, 2), o);
  testing::ExpectBitIdentical(batched, single);
  ASSERT_EQ(iterations.size(), 13u);
  for (std::size_t n = 0; n < iterations.size(); ++n) {
    EXPECT_EQ(iterations[n], n);
  }
  EXPECT_NE(test::ErrorOf([&] {
              MinimisePso(
                  [](const std::vector<Eigen::VectorXd>&, std::uint64_t) {
                    return std::vector<double>{1.0};
                  },
                  Box(3, -2, 2), o);
            }).find("returned 1 costs for 9 candidates"),
            std::string::npos);
}

TEST(PsoTest, SeedsChangeTheSearchAndStreamsAreDistinct) {
  std::set<std::uint64_t> streams;
  std::mutex m;
  auto record = [&](const Eigen::VectorXd& x, std::uint64_t s) {
    std::lock_guard<std::mutex> lock(m);
    streams.insert(s);
    return x.squaredNorm();
  };
  PsoOptions o;
  o.particles = 10;
  o.iterations = 9;
  o.workers = 2;
  const OptResult a = MinimisePso(record, Box(2, -1, 1), o);
  EXPECT_EQ(streams.size(), 100u);  // one per (iteration, particle)
  o.seed = 2;
  const OptResult b = MinimisePso(testing::Sphere, Box(2, -1, 1), o);
  EXPECT_NE(a.best_x[0], b.best_x[0]);
}

TEST(PsoTest, InertiaWeightFallsLinearly) {
  // With c1 = c2 = 0, eq. (5) is v_n = w_n v_{n-1}: the step ratio of each
  // particle is the inertia weight of eq. (7), w_n = 0.9 - 0.5 n / T_max.
  // v_max is small so that neither the velocity nor the bounds clamp.
  std::map<std::pair<int, int>, double> x;  // (iteration, particle) -> x
  int iteration = 0, index = 0;
  auto record = [&](const Eigen::VectorXd& p, std::uint64_t) {
    x[{iteration, index}] = p[0];
    if (++index == 4) {
      index = 0;
      ++iteration;
    }
    return 1.0;
  };
  PsoOptions o;
  o.particles = 4;
  o.iterations = 10;
  o.c1 = o.c2 = 0.0;
  o.v_max_fraction = 0.001;  // |v| <= 0.01 on [-5, 5]: travel < 0.1
  MinimisePso(record, Box(1, -5, 5), o);
  for (int p = 0; p < 4; ++p) {
    for (int n = 2; n <= 10; ++n) {
      const double ratio =
          (x[{n, p}] - x[{n - 1, p}]) / (x[{n - 1, p}] - x[{n - 2, p}]);
      // the differences of positions near 1 lose ~1e-16 / 1e-3 relative
      EXPECT_NEAR(ratio, 0.9 - 0.5 * n / 10.0, 1e-9) << p << " " << n;
    }
  }
}

TEST(PsoTest, RefusesBadOptionsAndBounds) {
  PsoOptions o;
  o.particles = 1;
  EXPECT_THROW(MinimisePso(testing::Sphere, Box(2, -1, 1), o), pg::Error);
  o = PsoOptions();
  o.workers = 0;
  EXPECT_THROW(MinimisePso(testing::Sphere, Box(2, -1, 1), o), pg::Error);
  EXPECT_THROW(MinimisePso(testing::Sphere, Box(2, 1, -1), PsoOptions()),
               pg::Error);
  try {
    Bounds b = Box(3, -1, 1);
    b.upper[2] = -2;
    MinimisePso(testing::Sphere, b, PsoOptions());
    FAIL();
  } catch (const pg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("dimension 2"), std::string::npos);
  }
}

TEST(PsoTest, NanCostsCountAsWorst) {
  auto cost = [](const Eigen::VectorXd& x, std::uint64_t) {
    return x[0] < 0 ? std::nan("") : x.squaredNorm();
  };
  const OptResult r = MinimisePso(cost, Box(2, -1, 1), PsoOptions());
  EXPECT_GE(r.best_x[0], 0.0);
  EXPECT_TRUE(std::isfinite(r.best_f));
}

}  // namespace
}  // namespace pg::opt
