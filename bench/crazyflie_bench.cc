// Crazyflie swarms: steps/s with the full plant and the firmware cascade
// for every drone (commander, estimator, PID cascade, mixer; video off)
// against a bare mj_step loop on the same model with constant hover
// controls, for N = 1, 4, 16, 64 drones, in the same run. BM_Scale: the
// lean firmware swarm on the single world against the partitioned engine
// with 1 and 2 threads, N = 4 .. 1024 (wall clock: threads).
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/ratio_reporter.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "controllers/crazyflie/thrust_map.h"

namespace pg {
namespace {

// n drones of the full plant hovering 1 m up on a grid 0.5 m apart
ModelPtr SwarmModel(int n) {
  cf::SwarmConfig sc;
  for (int i = 0; i < n; ++i) {
    cf::DroneSpec d;
    d.pos = {0.5 * (i % 8), 0.5 * (i / 8), 1.0};
    sc.drones.push_back(d);
  }
  return LoadModelString(cf::CrazyflieMjcf(sc), "bench_swarm");
}

void HoverActuators(const mjModel* m, mjData* d) {
  const double hover = cf::kMass * cf::kGravity / 4;
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = hover;
  for (int i = 0; i < m->na; ++i) d->act[i] = hover;
}

// every drone tilted by `deg` about x (free joints are laid out 7 per drone)
void Tilt(const mjModel* m, mjData* d, double deg) {
  const double h = 0.5 * deg * M_PI / 180;
  for (int j = 0; j < m->njnt; ++j) {
    mjtNum* q = d->qpos + m->jnt_qposadr[j] + 3;
    q[0] = std::cos(h);
    q[1] = std::sin(h);
    q[2] = q[3] = 0;
  }
}

// Bare mj_step with constant hover thrust. Exactly upright drones are a
// special case for MuJoCo: the site transmission skips the zero components
// of each rotor's wrench, so an upright swarm steps faster than a flying
// one. The fair baseline (Arg tilt 1) tilts every drone by 1 degree, which
// a flying drone always is; tilt 0 is reported for reference. The drones
// are reset every 2 s of simulated time, before they drift far.
void BM_BareHover(benchmark::State& state) {
  ModelPtr m = SwarmModel(static_cast<int>(state.range(0)));
  const double tilt = static_cast<double>(state.range(1));
  DataPtr d(mj_makeData(m.get()));
  auto reset = [&] {
    mj_resetData(m.get(), d.get());
    HoverActuators(m.get(), d.get());
    Tilt(m.get(), d.get(), tilt);
  };
  reset();
  long k = 0;
  for (auto _ : state) {
    mj_step(m.get(), d.get());
    if (++k % 2000 == 0) reset();
  }
  state.SetItemsProcessed(state.iterations());
}

// the firmware swarm (swarm_builder.h) hovering where the bare one does,
// motors started at hover thrust
void FirmwareHover(benchmark::State& state, cf::PlantKind plant) {
  const int n = static_cast<int>(state.range(0));
  cf::SwarmSpec spec;
  spec.plant = plant;
  // the lean plant without visual geoms, motor actuators, accelerometer
  // sensors and broadphase (cf::Rotors and cf::Accelerometers stand in)
  spec.model.visuals = plant == cf::PlantKind::kFull;
  for (int i = 0; i < n; ++i)
    spec.model.drones.push_back(
        cf::DroneSpec{{0.5 * (i % 8), 0.5 * (i / 8), 1.0}});
  spec.seed = 10;
  cf::Swarm swarm(spec);
  swarm.Start();
  const double hover = cf::kMass * cf::kGravity / 4;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k)
      swarm.motors().Hold(swarm.model(), swarm.sim().data(), i, k, hover);
    swarm.firmware(i).commander().send_position_setpoint(0.5 * (i % 8),
                                                         0.5 * (i / 8), 1.0, 0);
  }
  for (auto _ : state) swarm.sim().Step();
  state.SetItemsProcessed(state.iterations());
}

void BM_FirmwareHover(benchmark::State& state) {
  FirmwareHover(state, cf::PlantKind::kFull);
}

// the same firmware swarm on the lean plant (what hunt and swarm_flight run)
void BM_LeanFirmwareHover(benchmark::State& state) {
  FirmwareHover(state, cf::PlantKind::kLean);
}

// args: engine (0 single, 1 partitioned), N, threads, clock
void BM_Scale(benchmark::State& state) {
  const int n = static_cast<int>(state.range(1));
  cf::SwarmSpec spec;
  spec.plant = cf::PlantKind::kLean;
  spec.model.visuals = false;
  for (int i = 0; i < n; ++i)
    spec.model.drones.push_back(
        cf::DroneSpec{{0.5 * (i % 32), 0.5 * (i / 32), 1.0}});
  spec.seed = 10;
  if (state.range(0) == 1) {
    spec.engine = cf::SwarmEngine::kPartitioned;
    spec.partitioning.threads = static_cast<int>(state.range(2));
  }
  cf::Swarm swarm(spec);
  swarm.Start();
  const double hover = cf::kMass * cf::kGravity / 4;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k)
      swarm.motors().Hold(swarm.model(), swarm.sim().data(), i, k, hover);
    const auto p = swarm.Position(i);
    swarm.firmware(i).commander().send_position_setpoint(p[0], p[1], 1.0, 0);
  }
  for (int k = 0; k < 200; ++k) swarm.sim().Step();  // warm
  for (auto _ : state) swarm.sim().Step();
  state.SetItemsProcessed(state.iterations());
  state.counters["drone_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
}

// a fixed step count per size (one swarm built per case): 1e6 drone-steps.
// Args: engine, N, threads, clock (0: CPU time of the stepping thread, the
// whole work with one thread and the less noisy figure on a shared machine;
// 1: wall clock, what two threads are measured by)
#define PG_SCALE(n)                                   \
  BENCHMARK(BM_Scale)                                 \
      ->Apply([](benchmark::internal::Benchmark* b) { \
        if (n <= 256) b->Args({0, n, 1, 0});          \
      })                                              \
      ->Args({1, n, 1, 0})                            \
      ->Iterations(std::max(1000, 1000000 / n));      \
  BENCHMARK(BM_Scale)                                 \
      ->Apply([](benchmark::internal::Benchmark* b) { \
        if (n <= 256) b->Args({0, n, 1, 1});          \
      })                                              \
      ->Args({1, n, 1, 1})                            \
      ->Args({1, n, 2, 1})                            \
      ->Iterations(std::max(1000, 1000000 / n))       \
      ->UseRealTime()
PG_SCALE(4);
PG_SCALE(16);
PG_SCALE(64);
PG_SCALE(256);
PG_SCALE(1024);
#undef PG_SCALE
BENCHMARK(BM_BareHover)->ArgsProduct({{1, 4, 16, 64}, {0, 1}})->MinTime(1.0);
BENCHMARK(BM_FirmwareHover)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->MinTime(1.0);
BENCHMARK(BM_LeanFirmwareHover)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->MinTime(1.0);

// steps/s x N per engine, and the ratios the scaling goals are about
void PrintScale(const bench::RatioReporter& r) {
  auto rate = [&](int e, int n, int t, int wall) {
    return r.Rate("BM_Scale/" + std::to_string(e) + "/" + std::to_string(n) +
                  "/" + std::to_string(t) + "/" + std::to_string(wall));
  };
  std::printf(
      "scale N | steps/s x N: single_cpu partitioned_cpu single_wall "
      "partitioned_1t_wall partitioned_2t_wall | 2t/1t (wall) "
      "partitioned_2t/single (wall) real_time_2t\n");
  for (int n : {4, 16, 64, 256, 1024}) {
    const double sc = rate(0, n, 1, 0), pc = rate(1, n, 1, 0);
    const double sw = rate(0, n, 1, 1), p1 = rate(1, n, 1, 1),
                 p2 = rate(1, n, 2, 1);
    std::printf("scale %d | %.0f %.0f %.0f %.0f %.0f | %.3f %.3f %.2f\n", n,
                sc * n, pc * n, sw * n, p1 * n, p2 * n, p1 > 0 ? p2 / p1 : 0.0,
                sw > 0 ? p2 / sw : 0.0, p2 * 0.001);
  }
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(
      argc, argv, [](const pg::bench::RatioReporter& reporter) {
        for (const char* n : {"1", "4", "16", "64"}) {
          reporter.PrintRatio(std::string("BM_FirmwareHover/") + n,
                              std::string("BM_BareHover/") + n + "/1");
          reporter.PrintRatio(std::string("BM_FirmwareHover/") + n,
                              std::string("BM_BareHover/") + n + "/0");
          // lean plant with firmware against the full plant's bare step
          reporter.PrintRatio(std::string("BM_LeanFirmwareHover/") + n,
                              std::string("BM_BareHover/") + n + "/1");
        }
        pg::PrintScale(reporter);
      });
}
