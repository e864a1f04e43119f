// The formation experiment's scenario (seed 002, chapters 3-4): its
// parameters, declared once, and the flight they build: Crazyflies on the
// lean plant with the firmware, each commanded by its own host-side agent
// (controllers/formation) from the reports its neighbours log back.
#ifndef EXPERIMENTS_FORMATION_SCENARIO_H_
#define EXPERIMENTS_FORMATION_SCENARIO_H_

#include <memory>
#include <string>
#include <vector>

#include "controllers/crazyflie/engine_params.h"
#include "controllers/crazyflie/estimator.h"
#include "controllers/crazyflie/imu_noise.h"
#include "controllers/crazyflie/ndi.h"
#include "controllers/crazyflie/param_blocks.h"
#include "controllers/crazyflie/radio_link.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "controllers/crazyflie/telemetry.h"
#include "controllers/formation/accel_agents.h"
#include "controllers/formation/agents.h"
#include "controllers/formation/shapes.h"
#include "src/io/param_binding.h"
#include "src/io/shared_params.h"

namespace pg::formation_exp {

struct Config {
  std::string mode = "bearing";  // bearing | containment | accel
  // bearing
  std::string shape = "triangle";
  int agents = 16;  // sphere only; other shapes have their own count
  double size_m = 0.5;
  double gain_m_s = 0.3;
  double start_spread_m = 0.6;
  // random: uniform in the box; perturbed: the target at the spread's size
  // plus uniform noise of start_noise_m per axis (local convergence)
  std::string start = "random";
  double start_noise_m = 0.15;
  bool allow_nonrigid = false;
  // containment
  int leaders = 4;
  int followers = 2;
  int levels = 1;
  double leader_radius_m = 0.9;
  std::string root_choice = "continuous";  // seed | continuous
  formation::LeaderMotion motion;
  // accel (chapter 5): the seed's square of side accel_side_m
  std::string accel_controller = "tilt";  // tilt | velocity | ndi1 | ndi2
  double accel_side_m = 0.8;
  formation::AccelAgentConfig accel;
  cf::NdiParams ndi;  // the firmware entries ndi1 / ndi2
  // accel mode studies (study.h): none | causes | sweep
  std::string accel_study = "none";
  // sweep: `sweep_points` values evenly over each range (lo, hi)
  std::array<double, 2> sweep_vibration_m_s2 = {0.0, 20.0};
  std::array<double, 2> sweep_latency_s = {0.0, 0.25};
  int sweep_points = 6;
  int study_seeds = 1;
  // the plant's accelerometer (off by default) and aerodynamics
  cf::ImuNoiseConfig imu;
  cf::AeroSwitches aero;
  cf::EngineParams engine;  // swarm.engine, swarm.partitions, swarm.threads
  // shared
  formation::FormationSchedule schedule;
  cf::TelemetryConfig telemetry;
  cf::RadioConfig radio;
  cf::PositioningConfig positioning;
  SimParams sim;
  LogParams log{10};
};

ParamBinding<Config> ConfigBinding();
void Declare(ParamSet& p);
// Checks across keys (before the run folder exists); throws naming the key.
void Validate(const ParamSet& p);

// The built flight: the swarm, its host and the agents' law.
class Flight {
 public:
  Flight(const Config& cfg, double duration_s, std::uint64_t seed,
         bool visuals);
  cf::Swarm& swarm() { return *swarm_; }
  const cf::Swarm& swarm() const { return *swarm_; }
  const formation::FormationHost& host() const { return *host_; }
  const Config& config() const { return cfg_; }
  // bearing mode (null otherwise) and containment mode (null otherwise)
  const formation::Formation* formation() const { return formation_.get(); }
  const formation::BearingAgents* bearing() const { return bearing_.get(); }
  const formation::ContainmentAgents* containment() const {
    return containment_.get();
  }
  const formation::AccelAgents* accel() const { return accel_.get(); }
  int n() const { return swarm_->n(); }

 private:
  std::vector<std::array<double, 3>> BearingStarts(std::uint64_t seed);
  std::vector<std::array<double, 3>> ContainmentStarts(std::uint64_t seed);
  std::vector<std::array<double, 3>> AccelStarts(std::uint64_t seed);
  // each builds its mode's agents and fills the start positions
  using StartList = std::vector<std::array<double, 3>>;
  std::shared_ptr<formation::AgentLaw> MakeBearingLaw(std::uint64_t seed,
                                                      StartList& starts);
  std::shared_ptr<formation::AgentLaw> MakeAccelLaw(std::uint64_t seed,
                                                    StartList& starts);
  std::shared_ptr<formation::AgentLaw> MakeContainmentLaw(std::uint64_t seed,
                                                          StartList& starts);

  Config cfg_;
  std::unique_ptr<formation::Formation> formation_;
  std::shared_ptr<formation::BearingAgents> bearing_;
  std::shared_ptr<formation::ContainmentAgents> containment_;
  std::shared_ptr<formation::AccelAgents> accel_;
  std::unique_ptr<cf::Swarm> swarm_;
  std::shared_ptr<formation::FormationHost> host_;
};

}  // namespace pg::formation_exp

#endif  // EXPERIMENTS_FORMATION_SCENARIO_H_
