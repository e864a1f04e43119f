// Formation patterns for a swarm flight: where each drone starts on the
// floor and where it should be at time t during the formation phase
// (positions in the world frame [m], z up).
#ifndef CONTROLLERS_CRAZYFLIE_FORMATION_H_
#define CONTROLLERS_CRAZYFLIE_FORMATION_H_

#include <array>
#include <string>
#include <vector>

namespace pg::cf {

using Vec3 = std::array<double, 3>;

struct FormationSpec {
  std::string pattern = "circle";  // "circle" (rotating ring) or "grid"
  int n = 4;
  double height = 0.8;    // m
  double radius = 0.0;    // m, circle; 0 picks the smallest safe one
  double spacing = 0.6;   // m, floor grid and "grid" pattern
  double speed = 0.25;    // m/s, speed of the moving pattern
  double sway = 0.4;      // m, amplitude of the grid's sideways sway
  double min_gap = 0.35;  // m, wanted distance between neighbours
};

// Floor positions on a square grid centred on the origin, z = 0.
std::vector<Vec3> FloorGrid(int n, double spacing);

// Circle radius with neighbours min_gap apart: min_gap / (2 sin(pi / n)).
double SafeRadius(int n, double min_gap);

class Formation {
 public:
  explicit Formation(const FormationSpec& spec);
  // Target of drone i at `tau` seconds into the formation phase.
  Vec3 Target(int i, double tau) const;
  // Slot (formation index) assigned to each drone: drones are matched to
  // slots in the order of their bearing from the centre, so paths from the
  // floor grid do not cross.
  const std::vector<int>& slots() const { return slot_; }
  double radius() const { return radius_; }
  const FormationSpec& spec() const { return spec_; }

 private:
  Vec3 Slot(int k, double tau) const;
  FormationSpec spec_;
  double radius_;
  std::vector<int> slot_;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_FORMATION_H_
