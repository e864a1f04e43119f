#include "src/sim/simulation.h"

#include <cmath>
#include <sstream>

#include "src/sim/error.h"
#include "src/sim/fault_injection.h"
#include "src/sim/model_writer.h"

namespace pg {
namespace {

// warnings that mean the physics can no longer be trusted
bool IsFatal(int warning) { return warning != mjWARN_VGEOMFULL; }

const char* WarningName(int warning) {
  switch (warning) {
    case mjWARN_INERTIA:
      return "INERTIA";
    case mjWARN_CONTACTFULL:
      return "CONTACTFULL";
    case mjWARN_CNSTRFULL:
      return "CNSTRFULL";
    case mjWARN_VGEOMFULL:
      return "VGEOMFULL";
    case mjWARN_BADQPOS:
      return "BADQPOS";
    case mjWARN_BADQVEL:
      return "BADQVEL";
    case mjWARN_BADQACC:
      return "BADQACC";
    case mjWARN_BADCTRL:
      return "BADCTRL";
    default:
      return "UNKNOWN";
  }
}

}  // namespace

double StepsToTime(std::int64_t steps, double dt) {
  const double rate = std::round(1.0 / dt);
  if (rate >= 1 && std::abs(1.0 / dt - rate) <= 1e-9 * rate) {
    return static_cast<double>(steps) / rate;
  }
  return static_cast<double>(steps) * dt;
}

Simulation::Simulation(ModelPtr model, SimulationOptions options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw Error("Simulation: null model");
  InstallMujocoHooks();
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw Error("Simulation: mj_makeData failed (out of memory)");
  if (options_.mode == StepMode::kCallbacks) {
    RegisterCallbackTarget(data_.get(), this);
  }
}

Simulation::~Simulation() {
  if (options_.mode == StepMode::kCallbacks) {
    UnregisterCallbackTarget(data_.get());
  }
}

void Simulation::AddController(std::shared_ptr<Controller> controller) {
  if (started_)
    throw Error("Simulation: add controllers before the first step");
  controllers_.push_back({std::move(controller), 1});
}

void Simulation::AddForceModel(std::shared_ptr<ForceModel> force_model) {
  if (started_)
    throw Error("Simulation: add force models before the first step");
  force_models_.push_back(std::move(force_model));
}

void Simulation::AddPlantState(std::shared_ptr<PlantState> plant_state) {
  if (started_)
    throw Error("Simulation: add plant states before the first step");
  plant_states_.push_back(std::move(plant_state));
}

void Simulation::Start() {
  if (started_) return;
  // --write-mjcf: the model as it is about to run (model_writer.h)
  NoteModelStarted(model_.get());
  // debug.nan_at_s, for every experiment alike (fault_injection.h)
  if (stepper_ && (!force_models_.empty() || !plant_states_.empty())) {
    throw Error(
        "Simulation: force models and plant states cannot be attached to a "
        "simulation whose physics is stepped elsewhere");
  }
  if (NanInjectionTime() >= 0 && !stepper_) {
    force_models_.push_back(
        std::make_shared<NanForceInjection>(NanInjectionTime()));
  }
  const double dt = model_->opt.timestep;
  for (auto& s : controllers_) {
    s.controller->Bind(model_.get());
    // the period must be a whole number of physics steps
    const double period = s.controller->period();
    const double ratio = period / dt;
    const double n = std::round(ratio);
    if (!(period > 0) || n < 1 || std::abs(ratio - n) > 1e-9 * ratio) {
      std::ostringstream msg;
      msg << "controller '" << s.controller->name() << "': period " << period
          << " s (" << 1.0 / period << " Hz) is not an integer multiple of "
          << "the physics step " << dt << " s";
      throw Error(msg.str());
    }
    s.divisor = static_cast<std::int64_t>(n);
  }
  for (auto& f : force_models_) f->Bind(model_.get());
  for (auto& p : plant_states_) p->Bind(model_.get());
  started_ = true;
  // the state set before the first step is kept; controllers start afresh
  tick_ = 0;
  control_done_tick_ = -1;
  mj_forward(model_.get(), data_.get());
  for (auto& p : plant_states_) p->Reset(model_.get(), data_.get());
  for (auto& s : controllers_) s.controller->Reset(model_.get(), data_.get());
  if (stepper_) stepper_->Start(model_.get(), data_.get());
}

void Simulation::SetStepper(std::shared_ptr<Stepper> stepper) {
  if (started_)
    throw Error("Simulation: set the stepper before the first step");
  stepper_ = std::move(stepper);
}

void Simulation::BeginStep() {
  if (!started_) Start();
  const mjModel* m = model_.get();
  if (options_.mode != StepMode::kPlain || m->opt.integrator == mjINT_RK4 ||
      stepper_) {
    throw Error(
        "Simulation: a step in two halves needs plain mode with Euler or "
        "implicit");
  }
  begun_at_ = data_->time;
  mj_step1(m, data_.get());
  RunDueControllers();
}

void Simulation::EndStep() {
  mjData* d = data_.get();
  const mjModel* m = model_.get();
  if (!force_models_.empty()) {
    mju_zero(d->qfrc_applied, m->nv);
    for (auto& f : force_models_) f->Apply(m, d, d->qfrc_applied);
  }
  mj_step2(m, d);
  for (auto& p : plant_states_) p->Advance(m, d);
  ++tick_;
  if (options_.check_divergence) CheckDivergence(begun_at_);
}

void Simulation::Reset(int key) {
  if (stepper_) throw Error("Simulation: Reset with an external stepper");
  if (key >= 0) {
    if (key >= model_->nkey) {
      throw Error("Simulation: keyframe " + std::to_string(key) +
                  " does not exist (model has " + std::to_string(model_->nkey) +
                  ")");
    }
    mj_resetDataKeyframe(model_.get(), data_.get(), key);
  } else {
    mj_resetData(model_.get(), data_.get());
  }
  tick_ = 0;
  control_done_tick_ = -1;
  control_hook_calls_ = 0;

  for (int i = 0; i < mjNWARNING; ++i) warnings_seen_[i] = 0;
  mj_forward(model_.get(), data_.get());
  for (auto& p : plant_states_) p->Reset(model_.get(), data_.get());
  for (auto& s : controllers_) s.controller->Reset(model_.get(), data_.get());
}

void Simulation::RunDueControllers() {
  for (auto& s : controllers_) {
    if (tick_ % s.divisor == 0)
      s.controller->Compute(model_.get(), data_.get());
  }
}

void Simulation::OnControl(const mjModel*, mjData*) {
  // mj_forward outside a step (reset, rendering) must not advance anything
  if (!in_step_) return;
  ++control_hook_calls_;
  // RK4 calls this once per stage: compute at the first, hold the rest
  if (control_done_tick_ == tick_) return;
  control_done_tick_ = tick_;
  RunDueControllers();
}

void Simulation::OnPassive(const mjModel* m, mjData* d) {
  for (auto& f : force_models_) f->Apply(m, d, d->qfrc_passive);
}

void Simulation::Step() {
  if (!started_) Start();
  mjData* d = data_.get();
  const mjModel* m = model_.get();
  const double t_before = d->time;
  if (stepper_) {
    RunDueControllers();
    stepper_->Step(m, d);
  } else if (options_.mode == StepMode::kPlain) {
    // euler and implicit split the step so controllers see sensors of the
    // current state; rk4 has no split, so its controllers see the sensors
    // of the previous step's forward pass
    const bool split = m->opt.integrator != mjINT_RK4;
    if (split) mj_step1(m, d);
    RunDueControllers();
    if (!force_models_.empty()) {
      mju_zero(d->qfrc_applied, m->nv);
      for (auto& f : force_models_) f->Apply(m, d, d->qfrc_applied);
    }
    if (split) {
      mj_step2(m, d);
    } else {
      mj_step(m, d);
    }
  } else {
    in_step_ = true;
    try {
      mj_step(m, d);
    } catch (...) {
      in_step_ = false;
      throw;
    }
    in_step_ = false;
  }
  for (auto& p : plant_states_) p->Advance(m, d);
  ++tick_;
  if (options_.check_divergence) CheckDivergence(t_before);
}

void Simulation::StepUntil(double t_end) {
  const double half = 0.5 * model_->opt.timestep;
  while (data_->time < t_end - half) Step();
}

void Simulation::CheckDivergence(double t_before) {
  const mjData* d = data_.get();
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number == warnings_seen_[i]) continue;
    const double t = t_before + model_->opt.timestep;
    warnings_seen_[i] = d->warning[i].number;
    if (!IsFatal(i)) continue;
    std::ostringstream msg;
    msg << "simulation diverged at t = " << t << " s: MuJoCo warning "
        << WarningName(i) << " (" << mju_warningText(i, d->warning[i].lastinfo)
        << ")";
    throw DivergenceError(msg.str(), t);
  }
  // mujoco checks qpos, qvel and qacc itself at every step (a bad number
  // raises BADQPOS/BADQVEL/BADQACC and resets the data), so the warning
  // counters above are the whole test; act reaches qacc through the forces
}

}  // namespace pg
