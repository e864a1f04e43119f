// The downlink from one drone to the host: cflib's log blocks stream the
// drone's own state estimate (stateEstimate.x/y/z, vx/vy/vz) at a fixed
// period; each report is lost with a probability and arrives after a fixed
// latency plus uniform jitter (an explicitly seeded stream). The host sees
// the newest report that has arrived: what a host script of seed 002 knows
// of a neighbour ("logging the position information of neighbour
// crazyflies", sec. 3.3). Positions world frame [m], velocities [m/s].
#ifndef CONTROLLERS_CRAZYFLIE_TELEMETRY_H_
#define CONTROLLERS_CRAZYFLIE_TELEMETRY_H_

#include <array>
#include <cstdint>
#include <deque>

#include "src/sim/random.h"

namespace pg::cf {

struct TelemetryConfig {
  double period_s = 0.010;  // log period (cflib's 10 ms minimum)
  double latency_s = 0.0;   // one-way, fixed part
  double jitter_s = 0.0;    // plus uniform 0..jitter_s
  double loss = 0.0;        // probability a report is lost, 0..1
  std::uint64_t seed = 1;
};

struct Report {
  double stamp_s = -1;  // drone time the estimate was taken; < 0: none yet
  std::array<double, 3> position{};
  std::array<double, 3> velocity{};
};

class Telemetry {
 public:
  explicit Telemetry(const TelemetryConfig& cfg = {});

  // Drone side, at time t [s]: logs the estimate when a period is due.
  void Log(double t, const std::array<double, 3>& position,
           const std::array<double, 3>& velocity);
  // Host side: the newest report arrived by time t (stamp < 0 if none).
  const Report& Latest(double t);

  long sent() const { return sent_; }
  long lost() const { return lost_; }

 private:
  struct InFlight {
    double arrival;
    Report report;
  };
  TelemetryConfig cfg_;
  Rng rng_;
  double next_ = 0;
  std::deque<InFlight> in_flight_;
  Report latest_;
  long sent_ = 0, lost_ = 0;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_TELEMETRY_H_
