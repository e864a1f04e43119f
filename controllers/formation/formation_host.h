// The host side of a decentralised formation flight (seed 002, chapters 3
// and 4): one script per drone, as on the thesis' PC, each running its
// agent's law at the cflib loop period from what the drone logs back over
// the radio (cf::Telemetry) and sending its commands through that drone's
// cflib-named commander. A law sees its own and its neighbours' reports
// only, never the simulated truth. The schedule: take-off, a move to the
// start positions, a hover, the law, a move back to the start positions
// (at least 0.2 m apart horizontally, so no drone lands on another), landing.
#ifndef CONTROLLERS_FORMATION_FORMATION_HOST_H_
#define CONTROLLERS_FORMATION_FORMATION_HOST_H_

#include <array>
#include <memory>
#include <vector>

#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/telemetry.h"
#include "src/sim/controller.h"

namespace pg::formation {

struct FormationSchedule {
  double height_m = 0.8;   // take-off height
  double takeoff_s = 2.0;  // take-off duration
  double move_s = 3.0;     // to the start positions
  double settle_s = 1.0;   // hover there before the law starts
  double law_s = 20.0;     // the law's phase
  double land_s = 2.5;
  double MoveStart() const { return takeoff_s + 0.5; }
  double LawStart() const { return MoveStart() + move_s + settle_s; }
  double ReturnStart() const { return LawStart() + law_s; }
  double LandStart() const { return ReturnStart() + move_s; }
  double End() const { return LandStart() + land_s + 0.5; }
  // everything but the law's phase [s]
  double Overhead() const { return End() - law_s; }
};

// One agent's decentralised law (an entry of the host's seam).
class AgentLaw {
 public:
  virtual ~AgentLaw() = default;
  // the agents whose reports agent i receives
  virtual const std::vector<int>& Neighbours(int i) const = 0;
  // Agent i's command at host time t [s] (t0: the law's start) from its own
  // report and its neighbours' (in Neighbours(i) order).
  virtual void Command(int i, double t, double t0, const cf::Report& self,
                       const std::vector<const cf::Report*>& neighbours,
                       cf::Commander& commander) = 0;
};

class FormationHost : public Controller {
 public:
  // `starts`: where each drone goes before the law [m, world]; the
  // telemetry template is seeded per drone from `seed` ("telemetry/<i>").
  FormationHost(const FormationSchedule& schedule,
                std::vector<std::array<double, 3>> starts,
                std::vector<cf::CrazyflieFirmware*> drones,
                std::shared_ptr<AgentLaw> law,
                const cf::TelemetryConfig& telemetry, std::uint64_t seed,
                double host_period_s = 0.010);

  std::string name() const override { return "formation_host"; }
  double period() const override { return 0.001; }  // the firmware tick
  void Bind(const mjModel* m) override;
  void Reset(const mjModel*, const mjData*) override {}
  void Compute(const mjModel* m, mjData* d) override;

  bool law_active() const { return phase_ == Phase::kLaw; }
  const FormationSchedule& schedule() const { return schedule_; }
  long reports_sent() const;
  long reports_lost() const;

 private:
  enum class Phase { kGround, kTakeoff, kMove, kLaw, kReturn, kLand };
  void RunLaw(double t);

  FormationSchedule schedule_;
  std::vector<std::array<double, 3>> starts_;
  std::vector<cf::CrazyflieFirmware*> drones_;
  std::shared_ptr<AgentLaw> law_;
  std::vector<cf::Telemetry> telemetry_;
  double host_period_s_;
  long ticks_ = 0, ticks_per_host_ = 10;
  Phase phase_ = Phase::kGround;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_FORMATION_HOST_H_
