// The host side (cflib) of a formation flight, as a controller at the
// radio period (10 ms) that writes no ctrl: every drone takes off to the
// formation height, flies (go_to) to its slot, follows the moving formation
// by streamed position set-points (formation.h), and lands; each through
// its firmware's commander. Times in seconds of simulated time.
#ifndef CONTROLLERS_CRAZYFLIE_FORMATION_SCRIPT_H_
#define CONTROLLERS_CRAZYFLIE_FORMATION_SCRIPT_H_

#include <vector>

#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/formation.h"

namespace pg::cf {

struct FormationSchedule {
  double takeoff_s = 2.0;    // take-off duration
  double move_s = 0.0;       // floor-to-formation transfer (0: automatic)
  double land_s = 2.5;       // landing duration
  double duration_s = 14.0;  // the whole flight
  // the formation is streamed from here (0.5 s after take-off and move)
  double formation_start() const { return takeoff_s + 0.5 + move_s; }
  // ... to here, when landing starts
  double land_start() const { return duration_s - land_s - 0.5; }
};

// The transfer time for move_s = 0: the longest floor-to-slot path at
// 0.5 m/s, at least 2 s (FloorGrid starts); move_s itself otherwise.
double TransferTime(const FormationSchedule& s, const Formation& f);

class FormationScript : public Controller {
  // `formation` must outlive the script; `drones` in formation order
 public:
  FormationScript(const FormationSchedule& schedule, const Formation& formation,
                  std::vector<CrazyflieFirmware*> drones);
  std::string name() const override { return "formation_script"; }
  double period() const override { return 0.01; }
  void Bind(const mjModel*) override {}
  void Reset(const mjModel*, const mjData*) override { phase_ = 0; }
  void Compute(const mjModel* m, mjData* d) override;
  // set-point of drone i at time t [m] (NaN outside the formation phase)
  Vec3 Reference(int i, double t) const;

 private:
  FormationSchedule schedule_;
  const Formation& formation_;
  std::vector<CrazyflieFirmware*> drones_;
  int phase_ = 0;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_FORMATION_SCRIPT_H_
