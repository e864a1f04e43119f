// The payload experiment's point-to-point run at the seed's 0.1 ms step
// (4 quadrotors, each with its EKBF, SOSMC and allocation share at 10 kHz,
// rotor and wind force models, the run's metrics; no video, no CSV) against
// a bare mj_step loop on the same model in the same run. Items are physics
// steps; the real-time factor is printed from each rate.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "bench/ratio_reporter.h"
#include "experiments/payload/scenario.h"
#include "src/run/run_loop.h"

namespace pg {
namespace {

using payload::PayloadSetup;
using payload::PayloadSim;
using payload::RunMetrics;

constexpr double kDuration = 10.0;

PayloadSetup Setup(int variant) {
  PayloadSetup s;
  if (variant == 1) s.estimator.enabled = false;  // SOSMC on the truth
  if (variant == 2) s.sim.integrator = "RK4";
  return s;
}

// variant 0: SOSMC + EKBF (the default), 1: on the truth, 2: RK4
void BM_PayloadRun(benchmark::State& state) {
  const PayloadSetup s = Setup(static_cast<int>(state.range(0)));
  long steps = 0;
  for (auto _ : state) {
    PayloadSim p(s, 1);
    RunMetrics m(p, kDuration);
    RunLoop loop(p.sim(), {kDuration, "bench", false});
    loop.Add([&](Simulation&) { m.Add(p); });
    steps += loop.Run().steps;
    benchmark::DoNotOptimize(m.Finish(p).steady_error_m);
  }
  state.SetItemsProcessed(steps);
}

// the same model and integrator with no hooks: rotors at their hover
// speed but no force model, so the frame falls freely; reset every 1 s
void BM_BareStep(benchmark::State& state) {
  PayloadSim p(Setup(static_cast<int>(state.range(0))), 1);
  const mjModel* m = p.sim().model();
  DataPtr d(mj_makeData(m));
  auto reset = [&] {
    mj_resetData(m, d.get());
    d->qpos[2] = 2.0;
    for (int k = 0; k < m->na; ++k) d->act[k] = d->ctrl[k] = 1360.0;
  };
  reset();
  long k = 0;
  for (auto _ : state) {
    mj_step(m, d.get());
    if (++k % 10000 == 0) reset();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_BareStep)->Arg(0)->Arg(2)->MinTime(2.0);
BENCHMARK(BM_PayloadRun)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        reporter.PrintRatio("BM_PayloadRun/0", "BM_BareStep/0");
        reporter.PrintRatio("BM_PayloadRun/1", "BM_BareStep/0");
        reporter.PrintRatio("BM_PayloadRun/2", "BM_BareStep/2");
        const double dt = pg::payload::PayloadSetup{}.sim.timestep_s;
        for (const char* name :
             {"BM_PayloadRun/0", "BM_PayloadRun/1", "BM_PayloadRun/2",
              "BM_BareStep/0", "BM_BareStep/2"}) {
          std::printf("real time %-16s = %.1fx\n", name,
                      reporter.Rate(name) * dt);
        }
      });
}
