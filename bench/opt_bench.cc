// Rollouts per second of the optimiser's parallel evaluation against the
// number of workers: PSO on the FL-LQR rollout fitness (one 5 s RK4
// closed-loop run of seed 003's model per candidate, 5000 steps). Wall-clock
// time (the point is the parallel speed-up), repeated with the worker counts
// interleaved, medians reported with the ratio to one worker of the same
// run. Usage: bench_opt [repetitions] [max_workers].
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>

#include "controllers/fl_lqr/tuning.h"
#include "src/opt/pso.h"

namespace {

double Seconds(int workers, double* best_f) {
  using pg::fl_lqr::FlLqrParams;
  const pg::opt::Objective cost = pg::fl_lqr::RolloutObjective(
      pg::fl_lqr::SeedQuadParams{}, FlLqrParams{},
      pg::fl_lqr::SeedInitialState(), pg::fl_lqr::RolloutFitness{});
  pg::opt::PsoOptions o;
  o.particles = 16;
  o.iterations = 4;  // 16 x 5 = 80 rollouts
  o.workers = workers;
  const pg::opt::Bounds box{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(10, 10)};
  const auto t0 = std::chrono::steady_clock::now();
  *best_f = pg::opt::MinimisePso(cost, box, o).best_f;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  const int max_workers = argc > 2 ? std::atoi(argv[2]) : 2;
  std::vector<int> counts;
  for (int w = 1; w <= max_workers; w *= 2) counts.push_back(w);
  std::map<int, std::vector<double>> rate;
  std::map<int, double> result;
  for (int r = 0; r < reps; ++r) {
    for (int w : counts) rate[w].push_back(80.0 / Seconds(w, &result[w]));
  }
  std::printf("hardware threads: %u\n", std::thread::hardware_concurrency());
  for (int w : counts) {
    std::vector<double>& v = rate[w];
    std::sort(v.begin(), v.end());
    const double med = v[v.size() / 2];
    std::sort(rate[1].begin(), rate[1].end());
    const double base = rate[1][rate[1].size() / 2];
    std::printf(
        "workers %d: %.1f rollouts/s (median of %d, min %.1f max %.1f)"
        "  speed-up %.3f  best cost %.17g%s\n",
        w, med, reps, v.front(), v.back(), med / base, result[w],
        result[w] == result[1] ? " (same bits as 1 worker)" : " DIFFERS");
  }
  return 0;
}
