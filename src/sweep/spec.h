// A sweep specification (a TOML file): which experiment, the parameters held
// fixed, the axes swept (lists, ranges, evenly spaced or uniform intervals),
// how points are drawn (full grid, random or Latin hypercube, seeded) and
// the replicate seeds. Keys are the experiment's own parameter keys
// (`<experiment> --help`); values are written as for `--set`.
//
//   experiment = "hunt"
//   seeds = [1, 2, 3]                # or: replicates = 3 (seeds 1..3)
//   video = false                    # default false: runs without video
//   run_time_limit_s = 600           # wall-clock limit of one run
//   [fixed]
//   run.duration_s = 20
//   [[axis]]
//   key = "hunt.hunters"
//   values = [4, 6, 8]
//   [[axis]]
//   key = "hunt.avoid_distance_m"
//   range = { from = 0.3, to = 0.5, step = 0.1 }   # or linspace = {from,to,n}
//   [sampling]                       # optional; default method = "grid"
//   method = "lhs"                   # grid | random | lhs
//   points = 16
//   seed = 7
//
// An axis `uniform = { min = a, max = b }` is a continuous interval; it is
// allowed with random and lhs sampling only.
//
// Instead of [sampling], an [optimise] table turns the sweep into a search:
// the axes (all uniform intervals) are the decision variables, and each
// iteration's candidates run as the sweep's points, on the same backends.
//   [optimise]
//   method = "pso"                   # pso | ga
//   metric = "flights.x.ise"         # a scalar of metrics.json (dotted)
//   goal = "minimise"                # minimise | maximise
//   population = 12                  # particles (pso) or members (ga)
//   iterations = 10                  # updates (pso) or generations (ga)
//   seed = 1                         # the search's own random numbers
// A candidate's cost is its metric averaged over the replicate seeds; a
// run that does not complete costs +infinity.
#ifndef PG_SWEEP_SPEC_H_
#define PG_SWEEP_SPEC_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pg::sweep {

struct Axis {
  std::string key;
  std::vector<std::string> values;  // discrete values, as --set text
  bool continuous = false;          // uniform interval [lo, hi]
  double lo = 0.0;
  double hi = 0.0;
};

enum class Sampling { kGrid, kRandom, kLatinHypercube };

struct OptimiseSpec {
  bool enabled = false;
  std::string method = "pso";  // pso | ga
  std::string metric;          // dotted name in metrics.json
  bool maximise = false;
  int population = 12;
  int iterations = 10;
  std::uint64_t seed = 1;
};

struct Spec {
  std::string path;        // the spec file, for messages
  std::string experiment;  // binary name in the same folder as `sweep`
  std::vector<std::pair<std::string, std::string>> fixed;  // key, --set text
  std::vector<Axis> axes;
  Sampling sampling = Sampling::kGrid;
  int samples = 0;  // random / lhs: points drawn
  std::uint64_t sampling_seed = 1;
  std::vector<std::int64_t> seeds = {1};  // run.seed of each replicate
  bool video = false;
  double run_time_limit_s = 3600.0;
  std::vector<std::string> plot_metrics;  // empty: every scalar metric
  OptimiseSpec optimise;
};

// Reads and checks `path`; throws pg::Error naming the file and the key
// (unknown key, empty axis, bad range, ...). Experiment keys are checked
// later against the experiment itself (plan.h).
Spec LoadSpec(const std::string& path);

// The shortest decimal text that reads back as `v` (axis values).
std::string NumberText(double v);

}  // namespace pg::sweep

#endif  // PG_SWEEP_SPEC_H_
