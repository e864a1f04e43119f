// The hunting experiment's default run (4 hunters, design 1, static target,
// LQR path, avoidance on, video off): a whole 25 s run per iteration —
// take-off, hunting, metrics and the 100 Hz CSV log — against a bare
// mj_step loop on the same model with the drones held up by a constant
// force, tilted 1 degree (see crazyflie_bench.cc for why), in the same run.
// Items are physics steps; the real-time factor is printed from the run's own
// rate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bench/bare_step.h"
#include "bench/ratio_reporter.h"
#include "controllers/crazyflie/params.h"
#include "controllers/hunting/hunt_trace.h"
#include "experiments/hunt/hunt_world.h"
#include "src/sim/model.h"

namespace pg {
namespace {

using hunt_exp::HuntSetup;

HuntSetup DefaultSetup() {
  HuntSetup s;
  s.duration = 25.0;
  s.visuals = false;  // as the experiment does without video
  return s;
}

std::string LogPath() {
  return (std::filesystem::temp_directory_path() / "pg_bench_hunt.csv")
      .string();
}

void BM_HuntRun(benchmark::State& state) {
  const HuntSetup setup = DefaultSetup();
  long steps = 0;
  for (auto _ : state) {
    hunt_exp::HuntRun run(setup);
    hunt::HuntTrace trace(setup.hunters);
    run.loop().Log(LogPath(), trace.Columns(), run.sample_every(),
                   [&](std::vector<double>& row) {
                     trace.Row(run.world(), run.metrics(),
                               run.world().sim().step_time(), row);
                   });
    steps += run.Run().steps;
    benchmark::DoNotOptimize(run.Summary().encircle_time_s);
  }
  std::filesystem::remove(LogPath());
  state.SetItemsProcessed(steps);
}

void BM_BareStep(benchmark::State& state) {
  // the hunt's own model (no motor actuators: the rotors are a force model),
  // every drone tilted 1 degree and held up by a constant applied force
  // equal to its weight
  hunt_exp::HuntWorld world(DefaultSetup());
  bench::BareHeldStepLoop(state, world.sim().model(),
                          DefaultSetup().plant.mass_kg * cf::kGravity);
}

BENCHMARK(BM_BareStep)->MinTime(2.0);
BENCHMARK(BM_HuntRun)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        reporter.PrintRatio("BM_HuntRun", "BM_BareStep");
        const double dt = pg::DefaultSetup().timestep;
        for (const char* name : {"BM_HuntRun", "BM_BareStep"}) {
          std::printf("real time %-12s = %.1fx\n", name,
                      reporter.Rate(name) * dt);
        }
      });
}
