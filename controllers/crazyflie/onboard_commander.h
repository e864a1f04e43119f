// The drone's commander (firmware commander.c with crtp_commander_high_level
// and planner.c): the set-point the controller flies, from the packets the
// radio delivers. Priorities: a streamed low-level set-point takes over from
// the high-level planner; stop packets and a finished landing give the null
// set-point (motors off). Watchdog on streamed set-points: after
// stabilize_s without a packet the drone levels (roll = pitch = 0, yaw
// rate 0), after shutdown_s the motors stop. The planner flies rest-to-rest
// 7th-order moves (take-off, land, go-to).
#ifndef CONTROLLERS_CRAZYFLIE_ONBOARD_COMMANDER_H_
#define CONTROLLERS_CRAZYFLIE_ONBOARD_COMMANDER_H_

#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/radio_link.h"

namespace pg::cf {

// firmware commander.h COMMANDER_WDT_TIMEOUT_STABILIZE / _SHUTDOWN
struct WatchdogConfig {
  double stabilize_s = 0.5;  // then level: roll = pitch = 0, yaw rate 0
  double shutdown_s = 2.0;   // then null set-point: motors off
};

class OnboardCommander {
 public:
  explicit OnboardCommander(const WatchdogConfig& wd = {}) : wd_(wd) {}

  // A packet delivered at time t [s]; `st` is the estimate (start of moves).
  void Receive(const Packet& p, const State& st, double t);
  // The set-point at time t (once per 1 kHz tick, after Receive).
  Setpoint Update(double t);

  void Reset();
  double last_receive_time() const { return last_rx_; }
  bool high_level_active() const { return hl_active_; }

 private:
  void StartMove(const State& st, double t, const double to[4],
                 double duration);
  Setpoint Planned(double t) const;

  WatchdogConfig wd_;
  Setpoint low_;
  double last_rx_ = -1e9;
  bool hl_active_ = false, hl_landing_ = false;
  double hl_t0_ = 0, hl_dur_ = 0;
  double hl_from_[4] = {0, 0, 0, 0}, hl_to_[4] = {0, 0, 0, 0};
};

// Rest-to-rest 7th-order smooth step s(tau) on tau in [0,1] with zero
// velocity, acceleration and jerk at both ends, and its derivative ds/dtau.
// The watchdog's first stage (the firmware's supervisor level-out, after
// WatchdogConfig::stabilize_s without a set-point): level attitude, no
// yaw rate, x-y control off; the rest of `sp` kept.
Setpoint LevelledOut(Setpoint sp);

double SmoothStep7(double tau);
double SmoothStep7Dot(double tau);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_ONBOARD_COMMANDER_H_
