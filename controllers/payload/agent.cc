#include "controllers/payload/agent.h"

#include <cmath>

#include "controllers/payload/payload_mjcf.h"
#include "controllers/payload/payload_plant.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg::payload {

ParamBinding<EstimatorParams> EstimatorParamBlock() {
  ParamBinding<EstimatorParams> b;
  b.Bind("ekbf.enabled", &EstimatorParams::enabled,
         "control on EKBF estimates (false: on the true state)");
  b.Bind("ekbf.q", &EstimatorParams::q, "",
         "diagonal of Q (state order phi, phi', ..., z, z')");
  b.Bind("ekbf.r", &EstimatorParams::r, "", "diagonal of R_k");
  b.Bind("sensor.noise_std", &EstimatorParams::noise_std, "", {0, 10},
         "standard deviation of every measured state component (SI)");
  b.Bind("sensor.period_s", &EstimatorParams::sensor_period_s, "s", {1e-5, 0.1},
         "measurement period (a multiple of control.period_s)");
  b.Bind("control.period_s", &EstimatorParams::control_period_s, "s",
         {1e-5, 0.1}, "filter and control period (Remark 1: <= 1e-4)");
  return b;
}

Agent::Agent(AgentSetup s)
    : s_(std::move(s)),
      rng_(StreamSeed(s_.seed, "sensor." + QuadName(s_.quad))) {
  law_ = s_.law == "pid" ? MakePid(s_.design, s_.pid, s_.limits)
                         : MakeSosmc(s_.design, s_.sosmc, s_.limits);
  q_ = Mat12::Zero();
  r_ = Mat12::Zero();
  for (int i = 0; i < 12; ++i) {
    q_(i, i) = s_.estimator.q[i];
    r_(i, i) = s_.estimator.r[i];
  }
  const double k = s_.estimator.sensor_period_s / s_.estimator.control_period_s;
  sensor_every_ = static_cast<int>(std::lround(k));
  if (sensor_every_ < 1 || std::abs(k - sensor_every_) > 1e-9) {
    throw Error(
        "sensor.period_s must be a whole multiple of "
        "control.period_s");
  }
}

std::string Agent::name() const { return "payload agent " + QuadName(s_.quad); }

void Agent::Bind(const mjModel* m) {
  joint_ = FindFreeJoint(m, "frame");
  for (int k = 0; k < 4; ++k) {
    actuator_[k] = RequireId(m, mjOBJ_ACTUATOR, RotorName(s_.quad, k), name());
  }
}

void Agent::Reset(const mjModel*, const mjData*) {
  law_->Reset();
  initialised_ = false;
  calls_ = 0;
}

Vec12 Agent::Measure(const Vec12& truth) {
  Vec12 z = truth;
  for (int i = 0; i < 12; ++i) z[i] += s_.estimator.noise_std * rng_.Gaussian();
  return z;
}

void Agent::Compute(const mjModel* m, mjData* d) {
  const double dt = s_.estimator.control_period_s;
  const Vec12 truth = FrameTruth(m, d, joint_);
  const double omega_res = s_.quads * ResidualSpeed(cmd_);
  if (!s_.estimator.enabled) {
    used_ = truth;
  } else if (!initialised_) {
    ekbf_.Reset(Measure(truth), r_);
    initialised_ = true;
  } else {
    const Vec12& x = ekbf_.x();
    ekbf_.PredictWithProduct(
        s_.design.Derivative(x, out_.wrench, omega_res),
        s_.design.JacobianTimes(x, out_.wrench, omega_res, ekbf_.P()), q_, dt);
    if (calls_ % sensor_every_ == 0) {
      ekbf_.UpdateIdentityDiagonal(Measure(truth), r_.diagonal());
    }
  }
  if (s_.estimator.enabled) used_ = ekbf_.x();
  ++calls_;
  out_ = law_->Compute(used_, s_.reference(d->time), dt, omega_res);
  cmd_ = RotorSpeedsForWrench(s_.quad_params, s_.share * out_.wrench);
  for (int k = 0; k < 4; ++k) d->ctrl[actuator_[k]] = cmd_[k];
}

}  // namespace pg::payload
