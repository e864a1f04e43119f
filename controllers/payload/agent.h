// One quadrotor's share of the cooperative controller (seed 001, Section
// 4): it measures the frame's state with its own noisy sensors, estimates
// it with its own EKBF (eqs. (7)-(11)), computes the desired frame wrench
// with its own law (SOSMC or PID), takes its share through its block of the
// weighted pseudo-inverse (eq. (17)) and commands its four rotor speeds
// through eq. (2) inverted. N agents are N instances; none reads another's
// state, and the law never reads the truth unless `estimator` is off
// ("SOSMC on true states").
#ifndef PG_CONTROLLERS_PAYLOAD_AGENT_H_
#define PG_CONTROLLERS_PAYLOAD_AGENT_H_

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "controllers/payload/allocation.h"
#include "controllers/payload/coupled_model.h"
#include "controllers/payload/ekbf.h"
#include "controllers/payload/frame_law.h"
#include "src/io/param_binding.h"
#include "src/sim/controller.h"
#include "src/sim/free_body.h"
#include "src/sim/random.h"

namespace pg::payload {

// ekbf.*, sensor.* and control.*: the seed's Q, R, H = I (Section 5) and
// the sensor noise, rates.
struct EstimatorParams {
  bool enabled = true;  // false: the law runs on the true state
  std::array<double, 12> q{1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3,
                           1e-3, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
  std::array<double, 12> r{1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4,
                           1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
  double noise_std = 0.01;  // every measured component (sqrt of R)
  double sensor_period_s = 1e-4;
  double control_period_s = 1e-4;  // Remark 1: dt <= 0.1 ms
};
ParamBinding<EstimatorParams> EstimatorParamBlock();

struct AgentSetup {
  int quad = 0;
  QuadParams quad_params;
  CoupledModel design;        // the model the law and the filter assume
  Eigen::Matrix4d share;      // this quadrotor's block of G
  std::string law = "sosmc";  // "sosmc" or "pid"
  SosmcGains sosmc;
  PidGains pid;
  LawLimits limits;
  EstimatorParams estimator;
  std::function<Reference(double)> reference;
  std::uint64_t seed = 1;  // its sensor stream is "sensor.q<i>"
  int quads = 4;
};

class Agent : public Controller {
 public:
  explicit Agent(AgentSetup s);
  std::string name() const override;
  double period() const override { return s_.estimator.control_period_s; }
  void Bind(const mjModel* m) override;
  void Reset(const mjModel* m, const mjData* d) override;
  void Compute(const mjModel* m, mjData* d) override;

  // what it used last (for logs and metrics)
  const Vec12& estimate() const { return used_; }
  const LawOutput& last() const { return out_; }
  const std::array<double, 4>& rotor_command() const { return cmd_; }

 private:
  Vec12 Measure(const Vec12& truth);

  AgentSetup s_;
  std::unique_ptr<FrameLaw> law_;
  Ekbf<12, 12> ekbf_;
  Rng rng_;
  FreeJoint joint_;
  std::array<int, 4> actuator_{};
  Vec12 used_ = Vec12::Zero();
  LawOutput out_;
  std::array<double, 4> cmd_{};
  Mat12 q_, r_;
  int sensor_every_ = 1;
  std::int64_t calls_ = 0;
  bool initialised_ = false;
};

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_AGENT_H_
