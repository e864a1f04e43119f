// Time per prediction of the Ceres flight fit (fit + covariance + RK4 to
// the hitting plane) on 165 fps observations, cold and warm-started,
// against seed 004's polynomial + Euler estimator in the same run.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "bench/ratio_reporter.h"
#include "controllers/ball/flight_fit.h"
#include "controllers/ball/seed_estimator.h"
#include "src/sim/random.h"

namespace pg {
namespace {

std::vector<BallObservation> Observations(double t_end) {
  BallFlightModel m;
  m.spin = {0, -100, 0};
  BallState s;
  s.pos = {-1.5, 0, 1.2};
  s.vel = {3.55, 0, 3.55};
  Rng rng(1);
  std::vector<BallObservation> obs;
  for (int k = 0; k / 165.0 <= t_end; ++k) {
    const double t = k / 165.0;
    while (s.t < t - 1e-12)
      s = BallFlightStep(m, s, std::min(0.00025, t - s.t));
    BallObservation b;
    b.t = t;
    b.sigma = {5e-4, 5e-3, 5e-4};
    for (int i = 0; i < 3; ++i)
      b.pos[i] = s.pos[i] + b.sigma[i] * rng.Gaussian();
    obs.push_back(b);
  }
  return obs;
}

const auto kTarget = PredictionTarget::AtPlane(0, 1.37);

void BM_SeedPredict(benchmark::State& state) {
  const auto obs = Observations(state.range(0) / 1000.0);
  for (auto _ : state) benchmark::DoNotOptimize(SeedPredict(obs, kTarget).ok);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SeedPredict)->Arg(300)->Arg(700)->Unit(benchmark::kMicrosecond);

void BM_FitColdPredict(benchmark::State& state) {
  const auto obs = Observations(state.range(0) / 1000.0);
  FlightFitOptions o;
  for (auto _ : state) {
    const FlightFitResult f = FitFlight(obs, o);
    benchmark::DoNotOptimize(PredictFlight(f, o, kTarget).ok);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FitColdPredict)->Arg(300)->Arg(700)->Unit(benchmark::kMillisecond);

// the pipeline's case: one new detection since the last fit
void BM_FitWarmPredict(benchmark::State& state) {
  auto obs = Observations(state.range(0) / 1000.0);
  FlightFitOptions o;
  const BallObservation last = obs.back();
  obs.pop_back();
  const FlightFitResult prev = FitFlight(obs, o);
  obs.push_back(last);
  for (auto _ : state) {
    const FlightFitResult f = FitFlight(obs, o, &prev);
    benchmark::DoNotOptimize(PredictFlight(f, o, kTarget).ok);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FitWarmPredict)->Arg(300)->Arg(700)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        for (const char* n :
             {"BM_FitColdPredict/300", "BM_FitColdPredict/700",
              "BM_FitWarmPredict/300", "BM_FitWarmPredict/700"}) {
          const double r = reporter.Rate(n);
          std::printf("%-24s %.3f ms per prediction (goal < 5 ms)\n", n,
                      r > 0 ? 1e3 / r : 0.0);
        }
        reporter.PrintRatio("BM_FitWarmPredict/700", "BM_SeedPredict/700");
      });
}
