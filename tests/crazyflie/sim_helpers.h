// Helpers for the closed-loop Crazyflie tests: a generated model, its data,
// and a loop that calls each firmware's Compute() before every mj_step.
#ifndef TESTS_CRAZYFLIE_SIM_HELPERS_H_
#define TESTS_CRAZYFLIE_SIM_HELPERS_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <vector>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "src/sim/model.h"

namespace pg::cf::testing {

struct Rig {
  ModelPtr model;
  DataPtr data;
  std::vector<std::unique_ptr<CrazyflieFirmware>> fw;

  Rig(const SwarmConfig& sc, FirmwareConfig fc) {
    model = LoadModelString(CrazyflieMjcf(sc), "crazyflie_test");
    data.reset(mj_makeData(model.get()));
    const int n = static_cast<int>(ResolveDrones(sc).size());
    for (int i = 0; i < n; ++i) {
      fc.drone = i;
      fc.radio.seed = 100 + i;
      fc.positioning.seed = 200 + i;
      fw.push_back(std::make_unique<CrazyflieFirmware>(fc));
      fw.back()->Bind(model.get());
    }
    mj_forward(model.get(), data.get());
    for (auto& f : fw) f->Reset(model.get(), data.get());
  }

  // Runs until simulated time t_end [s]; `each` is called before each step.
  void RunUntil(double t_end,
                const std::function<void(double)>& each = nullptr) {
    const mjModel* m = model.get();
    mjData* d = data.get();
    while (d->time < t_end - 1e-9) {
      if (each) each(d->time);
      for (auto& f : fw) f->Compute(m, d);
      mj_step(m, d);
    }
  }

  const mjtNum* pos(int i) const {
    return data->xpos +
           3 * mj_name2id(model.get(), mjOBJ_BODY, DroneName(i).c_str());
  }
};

}  // namespace pg::cf::testing

#endif  // TESTS_CRAZYFLIE_SIM_HELPERS_H_
