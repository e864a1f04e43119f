// Host-to-drone commands with the names of Bitcraze's cflib Commander and
// HighLevelCommander, carried over a modelled radio link (fixed rate,
// latency, jitter, loss from an explicitly seeded random stream) into the
// firmware's commander with its set-point watchdog.
//
// Units as in cflib: metres, degrees, degrees per second, thrust in PWM
// counts (0..65535). Attitude signs are the firmware's internal ones: roll
// positive = right side down, pitch positive = nose up (legacy sign), yaw and
// yaw rate positive = counter-clockwise seen from above.
#ifndef CONTROLLERS_CRAZYFLIE_COMMANDER_H_
#define CONTROLLERS_CRAZYFLIE_COMMANDER_H_

#include <cstdint>
#include <deque>

#include "controllers/crazyflie/cascade.h"
#include "src/sim/random.h"

namespace pg::cf {

struct RadioConfig {
  // the host loop sends one packet per period [s] (seed 002 sec. 2.3: 10 ms)
  double period_s = 0.010;
  // one-way latency [s]: fixed part plus a uniform 0..jitter_s part
  double latency_s = 0.0;
  double jitter_s = 0.0;
  // probability that a packet is lost, 0..1, drawn per packet
  double loss = 0.0;
  std::uint64_t seed = 1;
  // resend the last low-level set-point every period (the cflib loop of
  // seed 002); false sends each send_*() call once
  bool stream = true;
};

// firmware commander.h COMMANDER_WDT_TIMEOUT_STABILIZE / _SHUTDOWN
struct WatchdogConfig {
  double stabilize_s = 0.5;  // then level: roll = pitch = 0, yaw rate 0
  double shutdown_s = 2.0;   // then null set-point: motors off
};

class Commander {
 public:
  explicit Commander(const RadioConfig& radio = {},
                     const WatchdogConfig& wd = {});

  // low-level set-points (cflib Commander)
  void send_position_setpoint(double x, double y, double z, double yaw_deg);
  void send_velocity_world_setpoint(double vx, double vy, double vz,
                                    double yawrate_dps);
  void send_setpoint(double roll_deg, double pitch_deg, double yawrate_dps,
                     double thrust_pwm);
  void send_zdistance_setpoint(double roll_deg, double pitch_deg,
                               double yawrate_dps, double z);
  void send_stop_setpoint();
  // the host stops sending (models a lost link or a crashed script)
  void stop_streaming() { streaming_ = have_pending_ = false; }

  // high-level commander (onboard planner; cflib HighLevelCommander)
  void takeoff(double height, double duration_s);
  void land(double height, double duration_s);
  void go_to(double x, double y, double z, double yaw_deg, double duration_s,
             bool relative = false);
  void stop();

  // Firmware side, once per 1 kHz tick at time t [s]: sends due packets,
  // delivers arrived ones, applies the watchdog and returns the set-point
  // for the controller. `st` is the estimate (start of planned moves).
  Setpoint Update(double t, const State& st);

  void Reset();

  // statistics (for tests and logs)
  long sent() const { return sent_; }
  long lost() const { return lost_; }
  long delivered() const { return delivered_; }
  double last_receive_time() const { return last_rx_; }
  bool high_level_active() const { return hl_active_; }

 private:
  enum class Kind { kLow, kStop, kTakeoff, kLand, kGoTo, kHlStop };
  struct Packet {
    Kind kind = Kind::kLow;
    Setpoint sp;
    double a[4] = {0, 0, 0, 0};
    double duration = 0;
    bool relative = false;
    double arrival = 0;
  };
  void Queue(const Packet& p);
  void Receive(const Packet& p, const State& st, double t);
  void StartMove(const State& st, double t, double x, double y, double z,
                 double yaw, double duration);
  Setpoint Planned(double t);

  RadioConfig radio_;
  WatchdogConfig wd_;
  Rng rng_;  // platform-independent stream (src/sim/random.h)
  double now_ = 0, next_slot_ = 0;
  bool have_pending_ = false, streaming_ = false;
  Packet pending_;
  std::deque<Packet> in_flight_;
  // firmware side
  Setpoint low_;
  double last_rx_ = -1e9;
  bool hl_active_ = false, hl_landing_ = false;
  double hl_t0_ = 0, hl_dur_ = 0;
  double hl_from_[4] = {0, 0, 0, 0}, hl_to_[4] = {0, 0, 0, 0};
  long sent_ = 0, lost_ = 0, delivered_ = 0;
};

// Rest-to-rest 7th-order smooth step s(tau) on tau in [0,1] with zero
// velocity, acceleration and jerk at both ends, and its derivative ds/dtau.
double SmoothStep7(double tau);
double SmoothStep7Dot(double tau);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_COMMANDER_H_
