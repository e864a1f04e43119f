#include "controllers/crazyflie/formation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "src/sim/error.h"

namespace pg::cf {

std::vector<Vec3> FloorGrid(int n, double spacing) {
  const int cols =
      static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    out.push_back({(c - 0.5 * (cols - 1)) * spacing,
                   (r - 0.5 * (rows - 1)) * spacing, 0.0});
  }
  return out;
}

double SafeRadius(int n, double min_gap) {
  if (n < 2) return 0.0;
  return min_gap / (2.0 * std::sin(std::numbers::pi / n));
}

Formation::Formation(const FormationSpec& spec) : spec_(spec) {
  if (spec.pattern != "circle" && spec.pattern != "grid") {
    throw Error("formation: unknown pattern '" + spec.pattern +
                "'; valid: circle, grid");
  }
  radius_ = spec.radius > 0 ? spec.radius
                            : std::max(0.6, SafeRadius(spec.n, spec.min_gap));
  slot_.resize(spec.n);
  std::iota(slot_.begin(), slot_.end(), 0);
  if (spec.pattern == "circle" && spec.n > 1) {
    // drones sorted by bearing take slots in the ring's order
    const std::vector<Vec3> floor = FloorGrid(spec.n, spec.spacing);
    std::vector<int> order(spec.n);
    std::iota(order.begin(), order.end(), 0);
    auto bearing = [&](int i) {
      const double a = std::atan2(floor[i][1], floor[i][0] + 1e-9);
      return a < 0 ? a + 2 * std::numbers::pi : a;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return bearing(a) < bearing(b); });
    for (int k = 0; k < spec.n; ++k) slot_[order[k]] = k;
  }
}

Vec3 Formation::Slot(int k, double tau) const {
  if (spec_.pattern == "circle") {
    const double a = 2 * std::numbers::pi * k / std::max(1, spec_.n) +
                     spec_.speed / radius_ * tau;
    return {radius_ * std::cos(a), radius_ * std::sin(a), spec_.height};
  }
  Vec3 p = FloorGrid(spec_.n, spec_.spacing)[k];
  // sway amplitude and period give a peak speed of `speed`
  const double period =
      2 * std::numbers::pi * spec_.sway / std::max(1e-6, spec_.speed);
  p[1] += spec_.sway * std::sin(2 * std::numbers::pi * tau / period);
  p[2] = spec_.height;
  return p;
}

Vec3 Formation::Target(int i, double tau) const { return Slot(slot_[i], tau); }

}  // namespace pg::cf
