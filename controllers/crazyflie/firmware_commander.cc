#include "controllers/crazyflie/firmware_commander.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pg::cf {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTickS = 0.001;  // stabilizer loop, 1 kHz
constexpr long kHlEvery = 10;     // RATE_HL_COMMANDER 100 Hz
// crtp_commander_rpyt.c MIN_THRUST, MAX_THRUST
constexpr double kMinThrust = 1000.0, kMaxThrust = 60000.0;

double Normalize(double a) {  // math3d.h normalize_radians: (-pi, pi]
  return std::atan2(std::sin(a), std::cos(a));
}
double Shortest(double from, double to) {  // shortest_signed_angle_radians
  return Normalize(to - from);
}
double Rad(double deg) { return deg * kPi / 180.0; }
double Deg(double rad) { return rad * 180.0 / kPi; }

bool IsNull(const Setpoint& sp) {
  return sp.x == Mode::kDisable && sp.y == Mode::kDisable &&
         sp.z == Mode::kDisable && sp.roll == Mode::kDisable &&
         sp.pitch == Mode::kDisable && sp.yaw == Mode::kDisable &&
         sp.thrust == 0.0;
}

// Coefficients c4..c7 of sum_k c_k s^k on s in [0,1] meeting residual end
// conditions r = (position, velocity, acceleration, jerk) at s = 1: the
// inverse of the rows (s^k, k s^(k-1), k(k-1) s^(k-2), k(k-1)(k-2) s^(k-3))
// at s = 1 for k = 4..7, solved once by Gaussian elimination.
std::array<double, 4> SolveTail(const std::array<double, 4>& r) {
  double m[4][5];
  for (int k = 4; k <= 7; ++k) {
    const int j = k - 4;
    m[0][j] = 1.0;
    m[1][j] = k;
    m[2][j] = k * (k - 1.0);
    m[3][j] = k * (k - 1.0) * (k - 2.0);
  }
  for (int i = 0; i < 4; ++i) m[i][4] = r[i];
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int i = c + 1; i < 4; ++i)
      if (std::abs(m[i][c]) > std::abs(m[piv][c])) piv = i;
    for (int j = 0; j < 5; ++j) std::swap(m[c][j], m[piv][j]);
    for (int i = 0; i < 4; ++i) {
      if (i == c) continue;
      const double f = m[i][c] / m[c][c];
      for (int j = c; j < 5; ++j) m[i][j] -= f * m[c][j];
    }
  }
  return {m[0][4] / m[0][0], m[1][4] / m[1][1], m[2][4] / m[2][2],
          m[3][4] / m[3][3]};
}

}  // namespace

void Plan7::Eval(double t, double pos[4], double vel[4], double acc[4]) const {
  const bool ended = t - t0 >= duration;
  const double s = std::clamp((t - t0) / duration, 0.0, 1.0);
  for (int a = 0; a < 4; ++a) {
    double p = 0, v = 0, q = 0, sk = 1;  // sk = s^k
    for (int k = 0; k < 8; ++k) {
      p += c[a][k] * sk;
      if (k + 1 < 8) v += (k + 1) * c[a][k + 1] * sk;
      if (k + 2 < 8) q += (k + 2) * (k + 1) * c[a][k + 2] * sk;
      sk *= s;
    }
    pos[a] = p;
    vel[a] = ended ? 0.0 : v / duration;
    acc[a] = ended ? 0.0 : q / (duration * duration);
  }
}

Plan7 PlanNoJerk(double t0, double duration, const double p0[4],
                 const double v0[4], const double a0[4], const double p1[4],
                 const double v1[4], const double a1[4]) {
  Plan7 plan;
  plan.t0 = t0;
  plan.duration = std::max(duration, 1e-6);
  const double T = plan.duration;
  for (int a = 0; a < 4; ++a) {
    auto& c = plan.c[a];
    c = {};
    c[0] = p0[a];
    c[1] = v0[a] * T;
    c[2] = 0.5 * a0[a] * T * T;  // c[3] = 0: zero jerk at the start
    const std::array<double, 4> r = {p1[a] - c[0] - c[1] - c[2],
                                     v1[a] * T - c[1] - 2.0 * c[2],
                                     a1[a] * T * T - 2.0 * c[2], 0.0};
    const std::array<double, 4> tail = SolveTail(r);
    for (int k = 0; k < 4; ++k) c[4 + k] = tail[k];
  }
  return plan;
}

void FirmwareCommander::Reset() {
  // the trajectory memory stays: an upload before the first step (the
  // simulation's boot) is kept
  std::vector<float> memory = std::move(traj_memory_);
  *this = FirmwareCommander(wd_);
  traj_memory_ = std::move(memory);
}

void FirmwareCommander::Boot(const State& st) {
  if (booted_) return;
  booted_ = true;
  pos_ = st.position;
  vel_ = st.velocity;
  yaw_ = Rad(st.yaw_deg);
  last_state_ = st;
}

void FirmwareCommander::SetSetpoint(const Setpoint& sp, int priority,
                                    double t) {
  // commander.c commanderSetSetpoint
  if (priority < priority_) return;
  sp_ = sp;
  sp_time_ = t;
  priority_ = priority;
  // crtpCommanderHighLevelStop: the planner forgets its plan
  if (priority > kPriorityHighLevel) plan_state_ = PlanState::kIdle;
}

void FirmwareCommander::Receive(const Packet& p, double t) {
  using Kind = Packet::Kind;
  switch (p.kind) {
    case Kind::kLow: {
      Setpoint sp = p.sp;
      if (p.rpyt) {  // crtpCommanderRpytDecodeSetpoint, thrust
        if (priority_ == kPriorityDisable) thrust_locked_ = true;
        if (sp.thrust == 0.0) thrust_locked_ = false;
        sp.thrust = (thrust_locked_ || sp.thrust < kMinThrust)
                        ? 0.0
                        : std::min(sp.thrust, kMaxThrust);
      }
      SetSetpoint(sp, kPriorityCrtp, t);
      break;
    }
    case Kind::kStop:  // stopDecoder: the zeroed set-point
      SetSetpoint(Setpoint{}, kPriorityCrtp, t);
      break;
    case Kind::kNotifyStop:  // commanderRelaxPriority
      pos_ = last_state_.position;
      vel_ = last_state_.velocity;
      yaw_ = Rad(last_state_.yaw_deg);
      priority_ = kPriorityHighLevel;  // COMMANDER_PRIORITY_LOWEST
      break;
    default:
      HighLevel(p, t);
  }
}

void FirmwareCommander::HighLevel(const Packet& p, double t) {
  using Kind = Packet::Kind;
  switch (p.kind) {
    case Kind::kGroupMask:
      group_mask_ = p.group_mask;
      break;
    case Kind::kHlStop:
      if (InGroup(p.group_mask)) plan_state_ = PlanState::kIdle;
      break;
    case Kind::kTakeoff:  // plan_takeoff: only when idle
      if (InGroup(p.group_mask) && plan_state_ == PlanState::kIdle)
        TakeoffOrLand(p, t, PlanState::kFlying);
      break;
    case Kind::kLand:  // plan_land: unless already landing
      if (InGroup(p.group_mask) && plan_state_ != PlanState::kLanding)
        TakeoffOrLand(p, t, PlanState::kLanding);
      break;
    case Kind::kGoTo:
      if (InGroup(p.group_mask)) GoTo(p, t);
      break;
    case Kind::kDefineTrajectory:  // define_trajectory
      if (p.traj_id >= 0 && p.traj_id < kTrajectoryDefinitions)
        definitions_[p.traj_id] = {true, p.traj_offset, p.traj_pieces};
      break;
    case Kind::kStartTrajectory:
      if (InGroup(p.group_mask)) StartTrajectory(p, t);
      break;
    default:
      break;
  }
}

void FirmwareCommander::TakeoffOrLand(const Packet& p, double t,
                                      PlanState next) {
  // takeoff2 / land2 and planner.c plan_takeoff_or_landing: from the last
  // set-point (pos_, yaw_) straight up or down to the height, at rest
  const double hover_yaw = Normalize(p.use_current_yaw ? yaw_ : p.a[3]);
  const double curr_yaw = Normalize(yaw_);
  const double p0[4] = {pos_[0], pos_[1], pos_[2], curr_yaw};
  const double p1[4] = {pos_[0], pos_[1], p.a[2],
                        curr_yaw + Shortest(curr_yaw, hover_yaw)};
  const double zero[4] = {0, 0, 0, 0};
  plan_ = PlanNoJerk(t, p.duration, p0, zero, zero, p1, zero, zero);
  flying_traj_ = false;
  plan_state_ = next;
}

void FirmwareCommander::GoTo(const Packet& p, double t) {
  // crtp_commander_high_level.c go_to2 and planner.c plan_go_to_from
  double pos[4], vel[4], acc[4] = {0, 0, 0, 0};
  if (plan_state_ == PlanState::kIdle || plan_state_ == PlanState::kDisabled) {
    for (int k = 0; k < 3; ++k) {
      pos[k] = pos_[k];
      vel[k] = vel_[k];
    }
    pos[3] = yaw_;
    vel[3] = 0.0;  // omega is zero in the go_to's static eval
  } else {
    EvalPlan(t, pos, vel, acc);
  }
  double goal[4] = {p.a[0], p.a[1], p.a[2], p.a[3]};
  if (p.relative)
    for (int k = 0; k < 4; ++k) goal[k] += pos[k];
  const double curr_yaw = Normalize(pos[3]);
  const double delta = Shortest(curr_yaw, Normalize(goal[3]));
  goal[3] = curr_yaw + delta;
  pos[3] = curr_yaw;
  const double zero[4] = {0, 0, 0, 0};
  if (p.linear) {
    double v[4];
    for (int k = 0; k < 4; ++k) v[k] = (goal[k] - pos[k]) / p.duration;
    plan_ = PlanNoJerk(t, p.duration, pos, v, zero, goal, v, zero);
  } else {
    plan_ = PlanNoJerk(t, p.duration, pos, vel, acc, goal, zero, zero);
  }
  flying_traj_ = false;
  plan_state_ = PlanState::kFlying;
}

void FirmwareCommander::EvalPlan(double t, double pos[4], double vel[4],
                                 double acc[4]) const {
  if (flying_traj_) {
    traj_.Eval(t, pos, vel, acc);
  } else {
    plan_.Eval(t, pos, vel, acc);
  }
}

void FirmwareCommander::StartTrajectory(const Packet& p, double t) {
  // start_trajectory2 and planner.c plan_start_trajectory (not reversed)
  if (p.traj_id < 0 || p.traj_id >= kTrajectoryDefinitions) return;
  const Definition& d = definitions_[p.traj_id];
  if (!d.defined) return;
  PiecewiseTrajectory traj;
  if (!ReadPieces(traj_memory_, d.offset, d.n_pieces, traj.pieces)) return;
  traj.t_begin = t;
  traj.timescale = p.time_scale;
  if (p.relative) {
    double pos[4], vel[4], acc[4];
    traj.Eval(t, pos, vel, acc);  // no shift yet: the start point
    for (int k = 0; k < 3; ++k) traj.shift[k] = pos_[k] - pos[k];
    if (p.relative_yaw)
      traj.shift_yaw = Shortest(Normalize(pos[3]), Normalize(yaw_));
  }
  traj_ = traj;
  flying_traj_ = true;
  plan_state_ = PlanState::kFlying;
}

bool FirmwareCommander::WriteTrajectoryMemory(int addr,
                                              const std::vector<float>& words) {
  if (addr < 0 || addr % 4 != 0) return false;
  const std::size_t first = static_cast<std::size_t>(addr) / 4;
  if (first + words.size() > traj_memory_.size()) return false;
  std::copy(words.begin(), words.end(), traj_memory_.begin() + first);
  return true;
}

bool FirmwareCommander::HighLevelSetpoint(double t, const State& st,
                                          Setpoint& out) {
  // crtpCommanderHighLevelGetSetpoint with planner.c plan_current_goal
  if (plan_state_ == PlanState::kLanding && t - plan_.t0 >= plan_.duration)
    plan_state_ = PlanState::kIdle;
  if (plan_state_ == PlanState::kIdle || plan_state_ == PlanState::kDisabled) {
    pos_ = st.position;
    vel_ = st.velocity;
    yaw_ = Rad(st.yaw_deg);
    if (plan_state_ != PlanState::kIdle) return false;
    out = Setpoint{};  // idle: the null set-point (motors off)
    return true;
  }
  double pos[4], vel[4], acc[4];
  EvalPlan(t, pos, vel, acc);
  out = Setpoint{};
  out.x = out.y = out.z = out.yaw = Mode::kAbs;
  for (int k = 0; k < 3; ++k) {
    out.position[k] = pos_[k] = pos[k];
    out.velocity[k] = vel_[k] = vel[k];
    out.acceleration[k] = acc[k];
  }
  out.acceleration_set = true;
  out.yaw_deg = Deg(pos[3]);
  out.yaw_rate = Deg(vel[3]);
  yaw_ = pos[3];
  return true;
}

Setpoint FirmwareCommander::Update(double t, const State& st) {
  // stabilizer.c: the high-level set-point, then commanderGetSetpoint
  const long step = std::lround(t / kTickS) + 1;
  Setpoint hl;
  if (step % kHlEvery == 0 && HighLevelSetpoint(t, st, hl))
    SetSetpoint(hl, kPriorityHighLevel, t);
  last_state_ = st;
  // supervisor: watchdog on the set-point's age, in ticks
  const long age = std::lround((t - sp_time_) / kTickS);
  const long shutdown = std::lround(wd_.shutdown_s / kTickS);
  if (!locked_ && age > shutdown && !IsNull(sp_)) locked_ = true;
  if (locked_ || age > shutdown) return Setpoint{};
  // supervisorStateWarningLevelOut
  return age > std::lround(wd_.stabilize_s / kTickS) ? LevelledOut(sp_) : sp_;
}

}  // namespace pg::cf
