// The drone's commander as the firmware runs it (crazyflie-firmware commit
// 2a18fc29, 2026-08), for hosts that speak cflib (cflib.h):
//  - set-point priorities (commander.h: DISABLE 0 at boot, HIGHLEVEL 1,
//    CRTP 2): a set-point is taken when its priority is at least the
//    current one (commander.c commanderSetSetpoint); a CRTP set-point
//    stops the high-level planner; notify-setpoint-stop drops the priority
//    to LOWEST (1) and tells the planner the current state
//    (commanderRelaxPriority), so the high-level commander takes over at
//    its next tick.
//  - the high-level commander (crtp_commander_high_level.c, planner.c) at
//    100 Hz (RATE_HL_COMMANDER, on stabilizer steps that are multiples of
//    10): idle it sends the null set-point (motors off), flying it sends
//    its plan; take-off only from idle, land from anything but landing, a
//    finished landing is idle again; group masks (isInGroup).
//  - the watchdog (supervisor.c COMMANDER_WDT_TIMEOUT_STABILIZE 500 ms,
//    _SHUTDOWN 2000 ms): a set-point older than 500 ms is levelled (x, y
//    off, roll = pitch = 0, yaw rate 0, z kept: supervisorOverrideSetpoint
//    in supervisorStateWarningLevelOut), older than 2 s while flying locks
//    the drone (ExceptFreeFall -> Locked: null set-point until Reset).
//  - the legacy RPYT thrust lock (crtp_commander_rpyt.c): locked at boot,
//    unlocked by a send_setpoint with thrust 0; thrust under 1000 is 0,
//    above 60000 is 60000.
// Plans are the planner's 7th-order polynomials (pos, vel, acc at the start,
// rest at the end, zero jerk at both ends; piecewise_plan_7th_order_no_jerk)
// in double, not the firmware's float. Uploaded trajectories (trajectory.h:
// define_trajectory, start_trajectory with time scale and relative
// position and yaw) as the firmware's; reversed and compressed ones are not
// modelled. Neither are arming, the tumble and crash checks, spirals and the
// quaternion set-point mode (full-state set-points fly their yaw as an
// absolute yaw).
// Units: metres, seconds, degrees (yaw of the planner in radians inside).
#ifndef CONTROLLERS_CRAZYFLIE_FIRMWARE_COMMANDER_H_
#define CONTROLLERS_CRAZYFLIE_FIRMWARE_COMMANDER_H_

#include <array>
#include <vector>

#include "controllers/crazyflie/cascade.h"
#include "controllers/crazyflie/onboard_commander.h"
#include "controllers/crazyflie/radio_link.h"
#include "controllers/crazyflie/trajectory.h"

namespace pg::cf {

// firmware commander.h
enum CommanderPriority {
  kPriorityDisable = 0,
  kPriorityHighLevel = 1,
  kPriorityCrtp = 2
};

// One 7th-order polynomial per axis (x, y, z [m], yaw [rad]) over a
// duration, in normalised time s = (t - t0) / duration.
struct Plan7 {
  double t0 = 0, duration = 1;
  std::array<std::array<double, 8>, 4> c{};
  // position, velocity and acceleration of axis k at time t; after the end
  // the end point with zero derivatives (pptraj.c piecewise_eval)
  void Eval(double t, double pos[4], double vel[4], double acc[4]) const;
};

// The plan from (p0, v0, a0) to (p1, v1, a1) with zero jerk at both ends in
// `duration` seconds (planner.c piecewise_plan_7th_order_no_jerk).
Plan7 PlanNoJerk(double t0, double duration, const double p0[4],
                 const double v0[4], const double a0[4], const double p1[4],
                 const double v1[4], const double a1[4]);

class FirmwareCommander {
 public:
  explicit FirmwareCommander(const WatchdogConfig& wd = {}) : wd_(wd) {}

  // The estimate at the first tick, before its packets: the planner's
  // last set-point starts there (the firmware's starts at 0 and learns the
  // state at its first 100 Hz tick, 10 ms after boot, before any host can
  // connect; here a script may send at t = 0). Later calls do nothing.
  void Boot(const State& st);
  // A packet delivered at time t [s] (any time within the tick).
  void Receive(const Packet& p, double t);
  // The set-point for the controller at the tick of time t [s] (1 kHz,
  // after Receive); `st` is the estimate.
  Setpoint Update(double t, const State& st);

  void Reset();
  int priority() const { return priority_; }
  bool locked() const { return locked_; }
  // planner idle (stopped): its set-point is the null one
  bool planner_idle() const { return plan_state_ == PlanState::kIdle; }
  bool planner_flying() const {
    return plan_state_ == PlanState::kFlying ||
           plan_state_ == PlanState::kLanding;
  }
  double last_setpoint_time() const { return sp_time_; }
  // The trajectory memory (crtpCommanderHighLevelWriteTrajectory): float32
  // words from byte `addr`; false if they do not fit or addr is not
  // float-aligned. Reset keeps the memory.
  bool WriteTrajectoryMemory(int addr, const std::vector<float>& words);

 private:
  enum class PlanState { kIdle, kDisabled, kFlying, kLanding };
  void SetSetpoint(const Setpoint& sp, int priority, double t);
  bool HighLevelSetpoint(double t, const State& st, Setpoint& out);
  void HighLevel(const Packet& p, double t);
  void TakeoffOrLand(const Packet& p, double t, PlanState next);
  void GoTo(const Packet& p, double t);
  void StartTrajectory(const Packet& p, double t);
  // the current plan (a move or an uploaded trajectory) at time t
  void EvalPlan(double t, double pos[4], double vel[4], double acc[4]) const;
  bool InGroup(int mask) const {
    return mask == 0 || (mask & group_mask_) != 0;
  }

  WatchdogConfig wd_;
  Setpoint sp_;
  double sp_time_ = 0;
  int priority_ = kPriorityDisable;
  bool thrust_locked_ = true, locked_ = false, booted_ = false;
  State last_state_;
  PlanState plan_state_ = PlanState::kIdle;
  Plan7 plan_;
  PiecewiseTrajectory traj_;
  bool flying_traj_ = false;  // plan is traj_, not plan_
  std::vector<float> traj_memory_ =
      std::vector<float>(kTrajectoryMemoryBytes / 4, 0.0f);
  struct Definition {
    bool defined = false;
    int offset = 0, n_pieces = 0;
  };
  std::array<Definition, kTrajectoryDefinitions> definitions_{};
  // the planner's "last set-point" (pos, vel [world], yaw [rad])
  std::array<double, 3> pos_{}, vel_{};
  double yaw_ = 0;
  int group_mask_ = 0;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_FIRMWARE_COMMANDER_H_
