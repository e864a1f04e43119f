// A MuJoCo simulation: one model, one mjData, the controllers and force
// models attached to it, and a fixed-step loop with divergence detection.
#ifndef PG_SIM_SIMULATION_H_
#define PG_SIM_SIMULATION_H_

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "src/sim/callbacks.h"
#include "src/sim/controller.h"
#include "src/sim/model.h"

namespace pg {

enum class StepMode {
  // controllers run from mjcb_control, force models from mjcb_passive
  // (forces re-evaluated at every integrator stage)
  kCallbacks,
  // no global hooks: with Euler/implicit, mj_step1, controllers, force
  // models into d->qfrc_applied, mj_step2 (bit-identical to kCallbacks);
  // with RK4 controllers and forces are computed before mj_step and held
  // through the four stages. For batch work.
  kPlain,
};

struct SimulationOptions {
  StepMode mode = StepMode::kCallbacks;
  // stop with DivergenceError on NaN/Inf state or MuJoCo warnings
  bool check_divergence = true;
};

// `steps` physics steps of `dt` as time, s, rounded like a decimal: with a
// whole step rate (1/dt = 2000 Hz) it is steps / rate, so 9 steps of 0.5 ms
// read 0.0045, not 0.0045000000000000005 (steps * dt) or MuJoCo's summed
// d->time (0.004500000000000001).
double StepsToTime(std::int64_t steps, double dt);

// Advances a Simulation's data in place of mj_step (an engine that steps the
// physics elsewhere, e.g. a swarm split over several MuJoCo worlds, and
// mirrors the state into this data). Called after the simulation's own
// controllers ran for the step; d->time must advance by one step.
class Stepper {
 public:
  virtual ~Stepper() = default;
  // once, at the end of Simulation::Start (after its mj_forward)
  virtual void Start(const mjModel* m, mjData* d) = 0;
  virtual void Step(const mjModel* m, mjData* d) = 0;
};

class Simulation : public CallbackTarget {
 public:
  explicit Simulation(ModelPtr model, SimulationOptions options = {});
  ~Simulation() override;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  // physics steps taken since Reset
  std::int64_t tick() const { return tick_; }
  // tick() steps as time, s (StepsToTime): what logs should print
  double step_time() const { return StepsToTime(tick_, timestep()); }

  // Attach before the first Step. Controllers run in the order added.
  void AddController(std::shared_ptr<Controller> controller);
  void AddForceModel(std::shared_ptr<ForceModel> force_model);
  // Advanced after every step, in the order added; Start() and Reset() reset
  // them after their mj_forward.
  void AddPlantState(std::shared_ptr<PlantState> plant_state);

  // Resets data (to keyframe `key` if >= 0) and every controller.
  void Reset(int key = -1);

  // Binds controllers and checks their periods against the physics step;
  // called by the first Step if not called before. The state in data() is
  // kept (set initial conditions before or after). Throws pg::Error. While
  // a model is to be written (--write-mjcf, model_writer.h) it writes the
  // model and throws ModelWritten instead.
  void Start();

  // One physics step. Throws DivergenceError on divergence.
  void Step();

  // The same step in two halves, for engines that exchange data between
  // simulations in mid-step (kPlain with Euler or implicit only; throws
  // pg::Error otherwise): BeginStep runs mj_step1 and the due controllers,
  // EndStep the force models, mj_step2, the plant states and the divergence
  // check. Step() is BeginStep(); EndStep() in that mode, bit for bit.
  void BeginStep();
  void EndStep();

  // Steps with `stepper` instead of mj_step (before Start; no force models
  // or plant states may be attached: the stepper owns the physics).
  void SetStepper(std::shared_ptr<Stepper> stepper);

  // Steps until time() >= t_end (within half a step).
  void StepUntil(double t_end);

  // Number of times mjcb_control reached this simulation (4 per step with
  // RK4, 1 with Euler/implicit), for tests and diagnostics.
  std::int64_t control_hook_calls() const { return control_hook_calls_; }

  void OnControl(const mjModel* m, mjData* d) override;
  void OnPassive(const mjModel* m, mjData* d) override;

 private:
  struct Scheduled {
    std::shared_ptr<Controller> controller;
    std::int64_t divisor = 1;  // period in physics steps
  };

  void RunDueControllers();
  void CheckDivergence(double t_before);

  ModelPtr model_;
  DataPtr data_;
  SimulationOptions options_;
  std::vector<Scheduled> controllers_;
  std::vector<std::shared_ptr<ForceModel>> force_models_;
  std::vector<std::shared_ptr<PlantState>> plant_states_;
  std::shared_ptr<Stepper> stepper_;
  double begun_at_ = 0.0;  // d->time at BeginStep
  std::array<int, mjNWARNING> warnings_seen_{};
  std::int64_t tick_ = 0;
  std::int64_t control_done_tick_ = -1;
  std::int64_t control_hook_calls_ = 0;
  bool started_ = false;
  bool in_step_ = false;
};

}  // namespace pg

#endif  // PG_SIM_SIMULATION_H_
