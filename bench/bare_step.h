// The bare baseline of the swarm benchmarks: mj_step on a model's own
// mjModel with every free body at 1 m, tilted 1 degree about x (an upright
// body steps faster than a flying one: see crazyflie_bench.cc) and held up
// by a constant applied force equal to its weight, reset every 2000 steps.
// Items are physics steps.
#ifndef PG_BENCH_BARE_STEP_H_
#define PG_BENCH_BARE_STEP_H_

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "src/sim/model.h"

namespace pg::bench {

inline void BareHeldStepLoop(benchmark::State& state, const mjModel* m,
                             double weight_n) {
  DataPtr d(mj_makeData(m));
  auto reset = [&] {
    mj_resetData(m, d.get());
    const double h = 0.5 * M_PI / 180;
    for (int j = 0; j < m->njnt; ++j) {
      mjtNum* q = d->qpos + m->jnt_qposadr[j];
      q[2] = 1.0;
      q[3] = std::cos(h);
      q[4] = std::sin(h);
      q[5] = q[6] = 0;
      d->qfrc_applied[m->jnt_dofadr[j] + 2] = weight_n;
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

}  // namespace pg::bench

#endif  // PG_BENCH_BARE_STEP_H_
