// The bearing formation at scale: 64 Crazyflies (lean plant, firmware on
// every drone, the host's agents and telemetry) on the generated rigid
// sphere, timed in the law's phase, against the bare held-up mj_step loop
// (bare_step.h) on the same model, in the same run. Items are physics steps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "bench/bare_step.h"
#include "bench/ratio_reporter.h"
#include "controllers/crazyflie/params.h"
#include "experiments/formation/scenario.h"
#include "src/sim/model.h"

namespace pg {
namespace {

using formation_exp::Config;
using formation_exp::Flight;

Config Sphere(int n) {
  Config c;
  c.shape = "sphere";
  c.agents = n;
  c.start = "perturbed";
  c.start_spread_m = 0.25 * std::sqrt(static_cast<double>(n));
  return c;
}

void BM_FormationLaw(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Flight flight(Sphere(n), 1000.0, 1, /*visuals=*/false);
  Simulation& sim = flight.swarm().sim();
  while (!flight.host().law_active()) sim.Step();  // not timed
  for (auto _ : state) sim.Step();
  state.SetItemsProcessed(state.iterations());
}

void BM_BareStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Flight flight(Sphere(n), 1000.0, 1, false);
  bench::BareHeldStepLoop(state, flight.swarm().model(),
                          cf::kMass * cf::kGravity);
}

BENCHMARK(BM_BareStep)->Arg(4)->Arg(64)->MinTime(2.0);
BENCHMARK(BM_FormationLaw)->Arg(4)->Arg(64)->MinTime(2.0);

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        for (const char* n : {"4", "64"}) {
          const std::string ours = std::string("BM_FormationLaw/") + n;
          const std::string bare = std::string("BM_BareStep/") + n;
          reporter.PrintRatio(ours, bare);
          std::printf("real time %-22s = %.1fx\n", ours.c_str(),
                      reporter.Rate(ours) * 0.001);
        }
      });
}
