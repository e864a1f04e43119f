// Interfaces for what attaches to a Simulation: discrete controllers that run
// at their own rate, and continuous force models evaluated with the physics.
#ifndef PG_SIM_CONTROLLER_H_
#define PG_SIM_CONTROLLER_H_

#include <mujoco/mujoco.h>

#include <string>

namespace pg {

// A discrete-time controller. All of its state lives in the instance, so N
// drones are N instances. Simulation calls Compute() exactly once every
// period() seconds of simulated time, whatever the integrator (with RK4 the
// control written at the tick is held through all four stages).
class Controller {
 public:
  virtual ~Controller() = default;

  // Name used in error messages and logs.
  virtual std::string name() const = 0;

  // Control period in seconds; must be an integer multiple of the physics
  // step (checked by Simulation at start-up).
  virtual double period() const = 0;

  // Looks up the actuators, sensors and bodies the controller needs and reads
  // physical constants from the model. Throws pg::Error naming what is
  // missing.
  virtual void Bind(const mjModel* m) = 0;

  // Resets internal state (integrators, filters) for a new run.
  virtual void Reset(const mjModel* /*m*/, const mjData* /*d*/) {}

  // One control step at simulated time d->time: reads d (sensordata, qpos,
  // ...) and writes d->ctrl (or d->xfrc_applied / d->qfrc_applied).
  virtual void Compute(const mjModel* m, mjData* d) = 0;
};

// A continuous force model (drag, downwash, ground effect): evaluated at every
// force evaluation of the integrator (each RK4 stage) through mjcb_passive.
// It must be a pure function of the state in d: it keeps no per-call state.
class ForceModel {
 public:
  virtual ~ForceModel() = default;
  virtual std::string name() const = 0;
  virtual void Bind(const mjModel* m) = 0;
  // Adds generalised forces to `qfrc` (length m->nv): d->qfrc_passive when
  // run from mjcb_passive, d->qfrc_applied in plain stepping mode.
  virtual void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) = 0;
};

// Plant state kept outside mjData (motor lags applied through a ForceModel,
// sensors computed from the step's accelerations): Advance() runs once after
// every completed physics step, so forces evaluated during a step see the
// state at its start, whatever the integrator and mode. With Euler and
// implicit, d then still holds that step's forward pass (xmat, qacc of the
// state at its start); with RK4, its last stage's.
class PlantState {
 public:
  virtual ~PlantState() = default;
  virtual std::string name() const = 0;
  virtual void Bind(const mjModel* m) = 0;
  // Initial state, from the data after mj_forward (Simulation::Start and
  // Simulation::Reset).
  virtual void Reset(const mjModel* m, const mjData* d) = 0;
  // One step of length m->opt.timestep, from the inputs written during it.
  virtual void Advance(const mjModel* m, const mjData* d) = 0;
};

}  // namespace pg

#endif  // PG_SIM_CONTROLLER_H_
