// The C++ baseline of bench/bench_python.py: the same swarm as
// playground.Swarm(n) (lean plant, firmware, 1 ms step, seed 1), every
// drone taking off with cflib's high-level commander, stepped `steps` times
// in a plain C++ loop. Prints the steps per second of process CPU time.
//   bench_python_loop N_DRONES STEPS
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "controllers/crazyflie/swarm_builder.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_python_loop N_DRONES STEPS\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const long steps = std::atol(argv[2]);
  if (n < 1 || steps < 1) {
    std::fprintf(stderr, "bench_python_loop: N_DRONES and STEPS >= 1\n");
    return 2;
  }
  namespace cf = pg::cf;
  std::vector<cf::DroneSpec> drones;
  for (int i = 0; i < n; ++i)
    drones.push_back(
        {{0.5 * i, 0.0, cf::kRestHeight}, 0.0, cf::WheelColour(i, n)});
  cf::SwarmSpec spec =
      cf::LeanFirmwareSwarm("python_swarm", drones, cf::kMass, 0.001, false);
  spec.seed = 1;
  cf::Swarm swarm(spec);
  std::vector<std::unique_ptr<cf::cflib::Crazyflie>> cfs;
  for (int i = 0; i < n; ++i)
    cfs.push_back(
        std::make_unique<cf::cflib::Crazyflie>(swarm.firmware(i).commander()));
  swarm.Start();
  for (auto& c : cfs) c->high_level_commander.takeoff(1.0, 2.0);
  const std::clock_t t0 = std::clock();
  for (long k = 0; k < steps; ++k) swarm.sim().Step();
  const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  std::printf("%.1f\n", steps / s);
  return 0;
}
