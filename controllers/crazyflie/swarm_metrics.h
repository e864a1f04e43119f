// Metrics of a swarm flight from the true state (swarm_builder.h):
// tracking error against each drone's reference, largest tilt, smallest
// distance between any two drones once airborne, drone-drone collisions
// (starts of contact), and the per-sample traces the plots draw. Positions
// in the world frame [m], angles [deg]. Deterministic (no wall clock).
#ifndef CONTROLLERS_CRAZYFLIE_SWARM_METRICS_H_
#define CONTROLLERS_CRAZYFLIE_SWARM_METRICS_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/crazyflie/formation.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/io/trace.h"

namespace pg::cf {

// Set-point of drone i at time t [s]; NaN components: none (not scored).
using ReferenceFn = std::function<Vec3(int i, double t)>;

class SwarmMetrics {
 public:
  // separation counts after `airborne_after_s` [s] of simulated time
  SwarmMetrics(const Swarm& swarm, ReferenceFn reference,
               double airborne_after_s);
  // CSV columns of Sample's rows: t_s, then per drone cf<i>_{x,y,z}_m,
  // cf<i>_ref_{x,y,z}_m, cf<i>_roll_deg, cf<i>_pitch_deg
  std::vector<std::string> Columns() const;
  // every physics step: counts the starts of drone-drone contacts
  void Contacts();
  // at the log rate: scores the current state and writes the CSV row
  // (its time is the step count times the step, Simulation::step_time)
  void Sample(std::vector<double>& row);
  // tracking_rmse_m, max_tilt_deg, min_separation_m, collisions
  void Put(nlohmann::json& metrics) const;
  // plots/top_view.png and plots/height_error_separation.png (at most 16
  // drones drawn); `path_of` maps a file name to its path
  void SavePlots(
      const std::function<std::string(const std::string&)>& path_of) const;

 private:
  const Swarm& swarm_;
  ReferenceFn reference_;
  double airborne_after_s_;
  double sq_err_ = 0, max_tilt_ = 0, min_sep_;
  long err_samples_ = 0;
  int collisions_ = 0;
  bool touching_ = false;
  // the plots' samples, bounded (memory flat with run length)
  BoundedTrace series_{3};            // t, separation, RMS error
  std::vector<BoundedTrace> drones_;  // per drone: t x y z
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_SWARM_METRICS_H_
