// The bearing formation at scale: 64 Crazyflies (lean plant, firmware on
// every drone, the host's agents and telemetry) on the generated rigid
// sphere, timed in the law's phase, against a bare mj_step loop on the same
// model with the drones held up by a constant force, tilted 1 degree (see
// crazyflie_bench.cc for why), in the same run. Items are physics steps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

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
  const mjModel* m = flight.swarm().model();
  DataPtr d(mj_makeData(m));
  const double weight = cf::kMass * cf::kGravity;
  auto reset = [&] {
    mj_resetData(m, d.get());
    const double h = 0.5 * M_PI / 180;
    for (int j = 0; j < m->njnt; ++j) {
      mjtNum* q = d->qpos + m->jnt_qposadr[j];
      q[0] = 0.5 * (j % 8);
      q[1] = 0.5 * (j / 8);
      q[2] = 1.0;
      q[3] = std::cos(h);
      q[4] = std::sin(h);
      q[5] = q[6] = 0;
      d->qfrc_applied[m->jnt_dofadr[j] + 2] = weight;
    }
  };
  reset();
  long k = 0;
  for (auto _ : state) {
    mj_step(m, d.get());
    if (++k % 2000 == 0) reset();
  }
  state.SetItemsProcessed(state.iterations());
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
