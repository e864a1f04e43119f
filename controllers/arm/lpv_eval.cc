#include "controllers/arm/lpv_eval.h"

#include <numbers>

#include "src/sim/error.h"
#include "src/sim/simulation.h"

namespace pg::arm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ArmVector Deg(double a, double b, double c, double d) {
  ArmVector q;
  q << a, b, c, d, 0, 0;
  return q * kDeg;
}

}  // namespace

MotionRecord RunSeedMotion(ModelPtr model, const ControllerFactory& make,
                           int record_every) {
  return RunSeedMotionFrom(model, make, Deg(-90, 0, 0, 0), record_every);
}

MotionRecord RunSeedMotionFrom(ModelPtr model, const ControllerFactory& make,
                               const ArmVector& start, int record_every) {
  const ArmModel arm = ArmModel::Bind(model.get(), "seed_motion");
  auto ref = std::make_shared<SigmoidReference>(
      start, Deg(-90, 12.34, -65.81, 74.28), 0.3, 0.981, arm.qd_max);
  auto controller = make(ref);
  Simulation sim(model);
  arm.SetState(sim.data(), start, ArmVector::Zero());
  sim.AddController(controller);
  sim.Start();
  MotionRecord rec;
  bool retargeted = false;
  for (long step = 0; sim.time() < ref->t_end() - 1e-9; ++step) {
    if (!retargeted && sim.time() >= 0.7 - 1e-9) {
      ref->Retarget(Deg(-90, 19.68, -86.23, 73.43), 0.7, 0.981);
      retargeted = true;
    }
    sim.Step();
    const ArmVector q = arm.Position(sim.data());
    const ArmVector r = ref->Sample(sim.time()).q;
    if (sim.time() >= 0.3) rec.rmse.Add(r, q);
    if (step % record_every == 0) {
      rec.t.push_back(sim.time());
      rec.rho.push_back(SchedulingSignals({q, arm.Velocity(sim.data())}));
      rec.q.push_back(q);
      rec.r.push_back(r);
    }
  }
  rec.saturated_ticks = controller->saturated_ticks();
  rec.t_end = ref->t_end();
  return rec;
}

ModelPtr PerturbedArm(const mjModel* m, double mass_factor,
                      double friction_factor) {
  std::shared_ptr<mjModel> c = CopyModel(m);
  const int forearm = mj_name2id(c.get(), mjOBJ_BODY, "link4");
  if (forearm < 0) throw Error("PerturbedArm: no body link4");
  for (int b = 0; b < c->nbody; ++b) {
    // link4 and every body below it
    int p = b;
    while (p > 0 && p != forearm) p = c->body_parentid[p];
    if (p != forearm) continue;
    c->body_mass[b] *= mass_factor;
    for (int k = 0; k < 3; ++k) c->body_inertia[3 * b + k] *= mass_factor;
  }
  const ArmModel arm = ArmModel::Bind(c.get(), "perturbed_arm");
  for (int i = 0; i < kNumJoints; ++i) {
    c->dof_frictionloss[arm.dof_adr[i]] *= friction_factor;
  }
  return c;
}

}  // namespace pg::arm
