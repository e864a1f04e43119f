// Seed 004's LPV design: cost of one control tick (theta(rho), phi, the
// scheduled gain, the filter states) against the manufacturer's PD,
// computed torque and one physics step of the arm scene, all measured in
// the same run; and the synthesis (identification, PCA, SDPA) against one
// second of simulated PD control. Usage: bench_lpv [benchmark flags].
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.h"
#include "controllers/arm/computed_torque.h"
#include "controllers/arm/lpv_controller.h"
#include "src/sim/model.h"
#include "src/sim/simulation.h"

namespace {

using pg::arm::ArmVector;

pg::ModelPtr Scene() {
  static const pg::ModelPtr m =
      pg::LoadModelFile(pg::MjcfPath("pingpong_arm.xml"));
  return m;
}

std::shared_ptr<const pg::arm::LpvDesign> Design() {
  static const auto d = pg::arm::DesignForModel(Scene().get());
  return d;
}

// Compute() of a controller on a moving arm state (sensors filled once)
void Tick(benchmark::State& state,
          const std::shared_ptr<pg::arm::JointController>& c) {
  const pg::ModelPtr m = Scene();
  pg::DataPtr d(mj_makeData(m.get()));
  const pg::arm::ArmModel arm = pg::arm::ArmModel::Bind(m.get(), "bench");
  ArmVector q;
  q << -1.5, 0.3, -1.0, 1.2, 0, 0;
  arm.SetState(d.get(), q, ArmVector::Constant(0.5));
  mj_forward(m.get(), d.get());
  c->Bind(m.get());
  c->Reset(m.get(), d.get());
  for (auto _ : state) {
    c->Compute(m.get(), d.get());
    benchmark::DoNotOptimize(d->ctrl[0]);
  }
  state.SetItemsProcessed(state.iterations());
}

std::shared_ptr<const pg::arm::JointReference> Ref() {
  ArmVector q;
  q << -1.5, 0.35, -1.05, 1.2, 0, 0;
  return std::make_shared<pg::arm::ConstantReference>(q);
}

void BM_LpvTick(benchmark::State& s) {
  Tick(s, std::make_shared<pg::arm::LpvController>(Ref(), Design()));
}
void BM_PdTick(benchmark::State& s) {
  Tick(s, std::make_shared<pg::arm::ManufacturerPd>(Ref()));
}
void BM_CtTick(benchmark::State& s) {
  Tick(s, std::make_shared<pg::arm::ComputedTorque>(Ref()));
}
void BM_PhysicsStep(benchmark::State& state) {
  const pg::ModelPtr m = Scene();
  pg::DataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  for (auto _ : state) mj_step(m.get(), d.get());
  state.SetItemsProcessed(state.iterations());
}
void BM_Synthesis(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(pg::arm::DesignForModel(Scene().get()));
  state.SetItemsProcessed(state.iterations());
}
// one simulated second of the arm under the PD (2000 physics steps)
void BM_PdSecond(benchmark::State& state) {
  for (auto _ : state) {
    pg::Simulation sim(Scene());
    sim.AddController(std::make_shared<pg::arm::ManufacturerPd>(Ref()));
    sim.Start();
    while (sim.time() < 1.0 - 1e-9) sim.Step();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_LpvTick);
BENCHMARK(BM_PdTick);
BENCHMARK(BM_CtTick);
BENCHMARK(BM_PhysicsStep);
BENCHMARK(BM_Synthesis)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PdSecond)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return pg::bench::RunBenchmarks(argc, argv, [](const auto& r) {
    r.PrintRatio("BM_LpvTick", "BM_PdTick");
    r.PrintRatio("BM_LpvTick", "BM_CtTick");
    r.PrintRatio("BM_LpvTick", "BM_PhysicsStep");
    r.PrintRatio("BM_Synthesis", "BM_PdSecond");
    const double tick = r.Rate("BM_LpvTick");
    if (tick > 0) {
      std::printf("LPV tick %.2f us: %.0f ticks fit in one 1 ms period\n",
                  1e6 / tick, tick / 1000);
    }
  });
}
