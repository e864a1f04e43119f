// Four Crazyflies, each with its firmware, take off to 0.5 m and hover: the
// playground's swarm as another project uses it through the installed
// package. Exits 1 unless every drone hovers at 0.5 m 3 s after take-off.
#include <cmath>
#include <cstdio>

#include "controllers/crazyflie/swarm_builder.h"

int main() {
  using namespace pg::cf;
  std::vector<DroneSpec> drones(4);
  for (int i = 0; i < 4; ++i) drones[i].pos = {0.5 * i, 0.0, kRestHeight};
  Swarm swarm(LeanFirmwareSwarm("consumer", drones, kMass, 0.001, false));
  swarm.Start();
  for (int i = 0; i < 4; ++i) swarm.firmware(i).commander().takeoff(0.5, 2.0);
  swarm.sim().StepUntil(5.0);
  int bad = 0;
  for (int i = 0; i < 4; ++i) {
    const double z = swarm.Position(i)[2];
    std::printf("cf%d z = %.4f m\n", i, z);
    // the firmware's z loop overshoots this take-off by 3.7 cm at 3 s and
    // settles over about 10 s (its integral; measured: 2.8 cm at 5 s), so
    // 5 cm tells a hover from resting on the floor or climbing away
    bad += std::abs(z - 0.5) > 0.05;
  }
  return bad == 0 ? 0 : 1;
}
