// The hunting scene: hunters cf0..cf<n-1> and the target cf<n> (red LED
// ring), a swarm on the lean plant with one firmware per drone
// (controllers/crazyflie/swarm_builder.h), and the host script (the cflib
// side) at the 10 ms radio period that takes off, flies the target and
// streams every hunter's command from the planner
// (controllers/hunting/hunt_planner.h); and a run of it: the world, its
// metrics (controllers/hunting/hunt_metrics.h) and the run loop.
#ifndef PG_EXPERIMENTS_HUNT_HUNT_WORLD_H_
#define PG_EXPERIMENTS_HUNT_HUNT_WORLD_H_

#include <memory>
#include <vector>

#include "controllers/crazyflie/swarm_builder.h"
#include "controllers/hunting/hunt_metrics.h"
#include "controllers/hunting/hunt_planner.h"
#include "controllers/hunting/hunt_view.h"
#include "controllers/hunting/tracker.h"
#include "experiments/hunt/hunt_setup.h"
#include "src/run/run_loop.h"

namespace pg::hunt_exp {

using Vec = Eigen::Vector3d;
using hunt::HuntPlanner;

// Where the target should be at time t (its own flight path).
Vec TargetPoint(const HuntSetup& s, double t);
// Start (hover) position of hunter i before hunting.
Vec HunterStart(const HuntSetup& s, int i);

class HuntScript : public Controller {
 public:
  HuntScript(const HuntSetup& setup,
             std::vector<cf::CrazyflieFirmware*> drones);
  std::string name() const override { return "hunt_script"; }
  double period() const override { return 0.01; }
  void Bind(const mjModel*) override {}
  void Reset(const mjModel*, const mjData*) override;
  void Compute(const mjModel* m, mjData* d) override;

  const HuntPlanner& planner() const { return planner_; }
  bool hunting() const { return phase_ == 2; }

 private:
  HuntSetup setup_;
  std::vector<cf::CrazyflieFirmware*> drones_;  // hunters, then the target
  HuntPlanner planner_;
  std::vector<hunt::HunterTracker> trackers_;
  double position_kp_ = 2.0;  // firmware position loop gain [1/s]
  int phase_ = 0;
};

class HuntWorld : public hunt::HuntView {
 public:
  explicit HuntWorld(const HuntSetup& setup);
  Simulation& sim() { return swarm_->sim(); }
  const Simulation& sim() const { return swarm_->sim(); }
  const HuntSetup& setup() const { return setup_; }
  const HuntScript& script() const { return *script_; }
  // HuntView: true position of drone i (i = hunters(): the target)
  int hunters() const override { return setup_.hunters; }
  const HuntPlanner& planner() const override { return script_->planner(); }
  bool hunting() const override { return script_->hunting(); }
  Vec Position(int i) const override;
  Vec Velocity(int i) const;
  // drone-drone contacts in the current step
  int DroneContacts() const { return swarm_->DroneContacts(); }

 private:
  HuntSetup setup_;
  std::unique_ptr<cf::Swarm> swarm_;
  std::shared_ptr<HuntScript> script_;
};

// A run: the world, its metrics (collisions every step, vertex errors every
// 10 ms) and the run loop stepping it to the setup's duration (or Ctrl-C).
class HuntRun {
 public:
  explicit HuntRun(const HuntSetup& setup, bool progress = false);
  HuntWorld& world() { return world_; }
  const HuntWorld& world() const { return world_; }
  const hunt::HuntMetrics& metrics() const { return metrics_; }
  RunLoop& loop() { return loop_; }
  // physics steps between metric samples (10 ms)
  int sample_every() const { return sample_every_; }
  // `f` after each metric sample
  void OnSample(std::function<void(Simulation&)> f) {
    loop_.Add(std::move(f), sample_every_);
  }
  RunResult Run() { return loop_.Run(); }
  hunt::HuntSummary Summary() const { return metrics_.Summary(world_); }

 private:
  HuntWorld world_;
  hunt::HuntMetrics metrics_;
  int sample_every_;
  RunLoop loop_;
};

// Runs a whole hunt without outputs (tests, comparison).
hunt::HuntSummary RunHunt(const HuntSetup& setup);

}  // namespace pg::hunt_exp

#endif  // PG_EXPERIMENTS_HUNT_HUNT_WORLD_H_
