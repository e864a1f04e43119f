#include "src/opt/genetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>

#include "src/sim/error.h"
#include "tests/opt/test_functions.h"

namespace pg::opt {
namespace {

using testing::Box;

GaOptions PayloadSettings() {  // the settings the payload retuning uses
  GaOptions o;
  o.population = 160;
  o.crossover_rate = 0.6;
  o.mutation_rate = 0.4;
  return o;
}

TEST(GeneticTest, SphereMinimumOverManySeeds) {
  // Elitism keeps the best; blend crossover contracts the population around
  // it and the mutation sigma (0.1 of the width, 1.0 here) only explores, so
  // precision comes from selection among 160 children per generation.
  // Measured worst over 20 seeds after 100 generations: 4e-9 (2-D), 4e-6
  // (5-D); bounds 1e-7 and 1e-4 keep ~25x margin, far below random search
  // of the same 15 800 points (~2e-3 in 2-D, ~1 in 5-D).
  for (int dim : {2, 5}) {
    double worst = 0.0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      GaOptions o = PayloadSettings();
      o.generations = 100;
      o.seed = seed;
      const OptResult r = MinimiseGa(testing::Sphere, Box(dim, -5, 5), o);
      worst = std::max(worst, r.best_f);
    }
    EXPECT_LT(worst, dim == 2 ? 1e-7 : 1e-4) << dim << "-D";
  }
}

TEST(GeneticTest, RosenbrockOverManySeeds) {
  // 2-D from [-2, 2]^2, 150 generations: measured worst of 20 seeds f =
  // 4.5e-5, |x - (1, 1)| = 0.015. f < 5e-4 with the Hessian's smallest
  // eigenvalue ~0.4 bounds |x - 1| by ~0.05, which we also check.
  double worst = 0.0, worst_x = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GaOptions o = PayloadSettings();
    o.generations = 150;
    o.seed = seed;
    const OptResult r = MinimiseGa(testing::Rosenbrock, Box(2, -2, 2), o);
    worst = std::max(worst, r.best_f);
    worst_x = std::max(worst_x, (r.best_x - Eigen::Vector2d(1, 1)).norm());
  }
  EXPECT_LT(worst, 5e-4);
  EXPECT_LT(worst_x, 0.05);
}

TEST(GeneticTest, BestNeverIncreasesAndIsTheReportedPoint) {
  GaOptions o = PayloadSettings();
  o.generations = 30;
  o.elite = 0;  // even without elitism the reported best is the best ever
  const OptResult r = MinimiseGa(testing::Rosenbrock, Box(3, -2, 2), o);
  ASSERT_EQ(r.best_per_iteration.size(), 31u);
  for (std::size_t n = 1; n < r.best_per_iteration.size(); ++n) {
    EXPECT_LE(r.best_per_iteration[n], r.best_per_iteration[n - 1]);
  }
  EXPECT_EQ(testing::Rosenbrock(r.best_x, 0), r.best_f);
}

TEST(GeneticTest, BitIdenticalWhateverTheWorkers) {
  for (std::uint64_t seed : {5u, 17u}) {
    std::vector<OptResult> runs;
    for (int workers : {1, 2, 4}) {
      GaOptions o = PayloadSettings();
      o.generations = 25;
      o.seed = seed;
      o.workers = workers;
      runs.push_back(MinimiseGa(testing::NoisySphere, Box(4, -3, 3), o));
    }
    for (std::size_t k = 1; k < runs.size(); ++k)
      testing::ExpectBitIdentical(runs[k], runs[0]);
  }
}

TEST(GeneticTest, BatchSeamGivesTheSameSearch) {
  // As for the PSO: the batch overload is the same search, bit for bit.
  GaOptions o;
  o.population = 12;
  o.generations = 8;
  o.seed = 9;
  const OptResult single = MinimiseGa(testing::NoisySphere, Box(3, -2, 2), o);
  const OptResult batched = MinimiseGa(
      [&](const std::vector<Eigen::VectorXd>& xs, std::uint64_t g) {
        std::vector<double> f;
        for (std::size_t i = 0; i < xs.size(); ++i) {
          f.push_back(testing::NoisySphere(xs[i], CandidateStream(9, g, i)));
        }
        return f;
      },
      Box(3, -2, 2), o);
  testing::ExpectBitIdentical(batched, single);
}

TEST(GeneticTest, CountsEvaluationsAndKeepsElites) {
  GaOptions o = PayloadSettings();
  o.generations = 10;
  o.elite = 4;
  const OptResult r = MinimiseGa(testing::Sphere, Box(2, -1, 1), o);
  EXPECT_EQ(r.evaluations, 160 + 10 * 156);  // elites are not re-evaluated
}

TEST(GeneticTest, RefusesBadOptions) {
  for (auto bad : {+[](GaOptions& o) { o.crossover_rate = 1.5; },
                   +[](GaOptions& o) { o.mutation_rate = -0.1; },
                   +[](GaOptions& o) { o.population = 1; },
                   +[](GaOptions& o) { o.elite = 160; },
                   +[](GaOptions& o) { o.workers = 0; }}) {
    GaOptions o = PayloadSettings();
    bad(o);
    EXPECT_THROW(MinimiseGa(testing::Sphere, Box(2, -1, 1), o), pg::Error);
  }
}

}  // namespace
}  // namespace pg::opt
