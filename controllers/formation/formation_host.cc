#include "controllers/formation/formation_host.h"

#include <cmath>
#include <string>
#include <utility>

#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg::formation {

FormationHost::FormationHost(const FormationSchedule& schedule,
                             std::vector<std::array<double, 3>> starts,
                             std::vector<cf::CrazyflieFirmware*> drones,
                             std::shared_ptr<AgentLaw> law,
                             const cf::TelemetryConfig& telemetry,
                             std::uint64_t seed, double host_period_s)
    : schedule_(schedule),
      starts_(std::move(starts)),
      drones_(std::move(drones)),
      law_(std::move(law)),
      host_period_s_(host_period_s) {
  if (starts_.size() != drones_.size()) {
    throw Error("formation host: " + std::to_string(starts_.size()) +
                " start positions for " + std::to_string(drones_.size()) +
                " drones");
  }
  for (size_t i = 0; i < drones_.size(); ++i) {
    cf::TelemetryConfig c = telemetry;
    c.seed = StreamSeed(seed, "telemetry/" + std::to_string(i));
    telemetry_.emplace_back(c);
  }
}

void FormationHost::Bind(const mjModel*) {
  const double ticks = host_period_s_ / 0.001;
  ticks_per_host_ = std::lround(ticks);
  if (ticks_per_host_ < 1 || std::abs(ticks - ticks_per_host_) > 1e-9) {
    throw Error("formation host: the host period " +
                std::to_string(host_period_s_) +
                " s is not a whole number of 1 ms firmware ticks");
  }
}

long FormationHost::reports_sent() const {
  long n = 0;
  for (const auto& t : telemetry_) n += t.sent();
  return n;
}

long FormationHost::reports_lost() const {
  long n = 0;
  for (const auto& t : telemetry_) n += t.lost();
  return n;
}

void FormationHost::Compute(const mjModel*, mjData* d) {
  const double t = d->time;
  for (size_t i = 0; i < drones_.size(); ++i) {
    const cf::State& est = drones_[i]->estimate();
    telemetry_[i].Log(t, est.position, est.velocity);
  }
  const bool host_tick = ticks_++ % ticks_per_host_ == 0;
  if (!host_tick) return;
  // 1 ns of slack: simulated time accumulates rounding
  const double eps = 1e-9;
  if (phase_ == Phase::kGround) {
    for (auto* f : drones_)
      f->commander().takeoff(schedule_.height_m, schedule_.takeoff_s);
    phase_ = Phase::kTakeoff;
  }
  if (phase_ == Phase::kTakeoff && t >= schedule_.MoveStart() - eps) {
    for (size_t i = 0; i < drones_.size(); ++i) {
      const auto& p = starts_[i];
      drones_[i]->commander().go_to(p[0], p[1], p[2], 0.0, schedule_.move_s);
    }
    phase_ = Phase::kMove;
  }
  if (phase_ == Phase::kMove && t >= schedule_.LawStart() - eps)
    phase_ = Phase::kLaw;
  if (phase_ == Phase::kLaw && t >= schedule_.ReturnStart() - eps) {
    for (size_t i = 0; i < drones_.size(); ++i) {
      const auto& p = starts_[i];
      drones_[i]->commander().stop_streaming();
      drones_[i]->commander().go_to(p[0], p[1], p[2], 0.0, schedule_.move_s);
    }
    phase_ = Phase::kReturn;
  }
  if (phase_ == Phase::kReturn && t >= schedule_.LandStart() - eps) {
    for (auto* f : drones_) f->commander().land(0.0, schedule_.land_s);
    phase_ = Phase::kLand;
  }
  if (phase_ == Phase::kLaw) RunLaw(t);
}

void FormationHost::RunLaw(double t) {
  std::vector<const cf::Report*> nbrs;
  for (size_t i = 0; i < drones_.size(); ++i) {
    const int agent = static_cast<int>(i);
    nbrs.clear();
    for (int j : law_->Neighbours(agent))
      nbrs.push_back(&telemetry_[j].Latest(t));
    law_->Command(agent, t, schedule_.LawStart(), telemetry_[i].Latest(t), nbrs,
                  drones_[i]->commander());
  }
}

}  // namespace pg::formation
