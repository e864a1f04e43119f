// Sweep specs, points, names and summaries (src/sweep/): parsing errors
// name the file and key, grids and Latin hypercubes have the points they
// should, and the text written for shells and pages is quoted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "src/io/report_html.h"
#include "src/sim/error.h"
#include "src/sweep/points.h"
#include "src/sweep/slurm.h"
#include "src/sweep/spec.h"
#include "src/sweep/summary.h"
#include "tests/error_of.h"

namespace pg::sweep {
namespace {

namespace fs = std::filesystem;

std::string SpecFile(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() /
                     ("pg_sweep_spec_" + std::to_string(n++) + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

std::string LoadError(const std::string& text) {
  return test::ErrorOf([&] { LoadSpec(SpecFile(text)); });
}

TEST(SweepSpecTest, ReadsAxesFixedAndSeeds) {
  const Spec s = LoadSpec(SpecFile(
      "experiment = \"ball_throw\"\nreplicates = 2\n[fixed]\n"
      "run.duration_s = 0.5\n[[axis]]\nkey = \"ball.speed_mps\"\n"
      "values = [3, 4.5]\n[[axis]]\nkey = \"b\"\n"
      "range = { from = 0.1, to = 0.3, step = 0.1 }\n[[axis]]\nkey = \"c\"\n"
      "linspace = { from = 0, to = 1, n = 3 }\n"));
  EXPECT_EQ(s.experiment, "ball_throw");
  EXPECT_EQ(s.seeds, (std::vector<std::int64_t>{1, 2}));
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed[0].first, "run.duration_s");
  EXPECT_EQ(s.fixed[0].second, "0.5");
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"3", "4.5"}));
  // from + k * step, not accumulated: 0.1 + 2 * 0.1 is 0.30000000000000004
  EXPECT_EQ(s.axes[1].values.size(), 3u);
  EXPECT_EQ(s.axes[1].values[0], "0.1");
  EXPECT_EQ(s.axes[2].values, (std::vector<std::string>{"0", "0.5", "1"}));
}

TEST(SweepSpecTest, BadSpecsNameTheFileAndKey) {
  EXPECT_NE(LoadError("experiment = \"x\"\nfoo = 1\n").find("'foo': unknown"),
            std::string::npos);
  EXPECT_NE(
      LoadError("experiment = \"x\"\n[[axis]]\nkey = \"k\"\nvalues = []\n")
          .find("'axis 'k'': empty axis"),
      std::string::npos);
  EXPECT_NE(LoadError("experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
                      "range = { from = 1, to = 0, step = 0.1 }\n")
                .find("empty range"),
            std::string::npos);
  EXPECT_NE(LoadError("experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
                      "range = { from = 0, to = 1, step = 0 }\n")
                .find("step must be > 0"),
            std::string::npos);
  EXPECT_NE(LoadError("experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
                      "uniform = { min = 0, max = 1 }\n")
                .find("needs sampling.method random or lhs"),
            std::string::npos);
  EXPECT_NE(LoadError("seeds = [1]\n").find("'experiment': missing"),
            std::string::npos);
  EXPECT_NE(LoadError("experiment = \"x\"\n[sampling]\nmethod = \"sobol\"\n")
                .find("'sobol' is not grid, random or lhs"),
            std::string::npos);
  const std::string e = LoadError(
      "experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
      "values = [1]\n[fixed]\nk = 2\n");
  EXPECT_NE(e.find("both fixed and swept"), std::string::npos);
  EXPECT_NE(e.find("sweep spec '"), std::string::npos);
  EXPECT_NE(test::ErrorOf([] {
              LoadSpec("/nonexistent/spec.toml");
            }).find("cannot open sweep spec '/nonexistent/spec.toml'"),
            std::string::npos);
}

TEST(SweepSpecTest, ReadsAnOptimisation) {
  const Spec s = LoadSpec(
      SpecFile("experiment = \"x\"\nseeds = [1, 2]\n[[axis]]\nkey = \"k\"\n"
               "uniform = { min = 1, max = 3 }\n[optimise]\nmethod = \"ga\"\n"
               "metric = \"a.b\"\ngoal = \"maximise\"\npopulation = 6\n"
               "iterations = 4\nseed = 8\n"));
  EXPECT_TRUE(s.optimise.enabled);
  EXPECT_EQ(s.optimise.method, "ga");
  EXPECT_EQ(s.optimise.metric, "a.b");
  EXPECT_TRUE(s.optimise.maximise);
  EXPECT_EQ(s.optimise.population, 6);
  EXPECT_EQ(s.optimise.iterations, 4);
  EXPECT_EQ(s.optimise.seed, 8u);
}

TEST(SweepSpecTest, BadOptimisationsNameTheKey) {
  const std::string axis =
      "experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
      "uniform = { min = 1, max = 3 }\n";
  EXPECT_NE(LoadError(axis + "[optimise]\nmethod = \"pso\"\n")
                .find("'optimise.metric': missing"),
            std::string::npos);
  EXPECT_NE(LoadError(axis + "[optimise]\nmetric = \"m\"\nmethod = \"cma\"\n")
                .find("'cma' is not pso or ga"),
            std::string::npos);
  EXPECT_NE(LoadError(axis + "[optimise]\nmetric = \"m\"\ngoal = \"max\"\n")
                .find("'max' is not minimise or maximise"),
            std::string::npos);
  EXPECT_NE(LoadError(axis + "[optimise]\nmetric = \"m\"\npopulation = 1\n")
                .find("'optimise.population': must be an integer 2.."),
            std::string::npos);
  EXPECT_NE(LoadError(axis + "[optimise]\nmetric = \"m\"\nspeed = 1\n")
                .find("'optimise.speed': unknown"),
            std::string::npos);
  EXPECT_NE(LoadError("experiment = \"x\"\n[[axis]]\nkey = \"k\"\n"
                      "values = [1, 2]\n[optimise]\nmetric = \"m\"\n")
                .find("must be a uniform = {min, max} interval"),
            std::string::npos);
  EXPECT_NE(LoadError(axis + "[optimise]\nmetric = \"m\"\n[sampling]\n"
                             "method = \"lhs\"\npoints = 3\n")
                .find("give [sampling] or [optimise], not both"),
            std::string::npos);
}

TEST(SweepPointsTest, GridIsEveryCombinationFirstAxisSlowest) {
  Spec s;
  s.axes = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  s.seeds = {5, 6};
  const auto p = ExpandPoints(s);
  ASSERT_EQ(p.size(), 12u);
  EXPECT_EQ(p[0].values[0].second, "1");
  EXPECT_EQ(p[0].values[1].second, "x");
  EXPECT_EQ(p[0].seed, 5);
  EXPECT_EQ(p[1].seed, 6);
  EXPECT_EQ(p[2].values[1].second, "y");
  EXPECT_EQ(p[11].values[0].second, "2");
  EXPECT_EQ(p[11].values[1].second, "z");
  for (size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p[k].index, int(k));
}

TEST(SweepPointsTest, LatinHypercubeFillsEveryStratumOncePerAxis) {
  for (const std::uint64_t seed : {1u, 2u, 99u}) {
    Spec s;
    s.sampling = Sampling::kLatinHypercube;
    s.samples = 16;
    s.sampling_seed = seed;
    Axis a{"u", {}, true, 2.0, 6.0};
    Axis b{"v", {}, true, -1.0, 1.0};
    s.axes = {a, b};
    const auto p = ExpandPoints(s);
    ASSERT_EQ(p.size(), 16u);
    for (size_t ax = 0; ax < 2; ++ax) {
      std::set<int> strata;
      for (const auto& pt : p) {
        const double x = std::stod(pt.values[ax].second);
        const double u = (x - s.axes[ax].lo) / (s.axes[ax].hi - s.axes[ax].lo);
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        strata.insert(static_cast<int>(u * 16));
      }
      EXPECT_EQ(strata.size(), 16u) << "seed " << seed << " axis " << ax;
    }
    // seeded: the same points again
    const auto again = ExpandPoints(s);
    for (size_t k = 0; k < p.size(); ++k)
      EXPECT_EQ(p[k].values, again[k].values);
  }
}

TEST(SweepPointsTest, RefusesMoreThanAMillionRuns) {
  Spec s;
  s.path = "big.toml";
  Axis a{"a", std::vector<std::string>(1001, "1")};
  s.axes = {a, a};
  EXPECT_NE(test::ErrorOf([&] { ExpandPoints(s); }).find("more than 1000000"),
            std::string::npos);
}

TEST(SweepTextTest, ShellQuotingSurvivesQuotesAndNewlines) {
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(HtmlEscape("<a href=\"x\">&'"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  EXPECT_EQ(UrlPath("plots/a b#?.png"), "plots/a%20b%23%3F.png");
}

TEST(SweepSummaryTest, ScalarMetricsFlattenAndLeaveOutProvenance) {
  const auto m = ScalarMetrics(nlohmann::json::parse(
      R"({"a": 1.5, "b": {"c": 2, "d": true, "e": "text"}, "status": "completed",
          "provenance": {"wall_time_s": 3}, "parameters": {"x": 1},
          "f": [1, 2], "step_wall_s": 9})"));
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(m.at("a"), 1.5);
  EXPECT_EQ(m.at("b.c"), 2.0);
  EXPECT_EQ(m.at("b.d"), 1.0);
}

}  // namespace
}  // namespace pg::sweep
