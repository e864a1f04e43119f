#include "controllers/formation/containment_plan.h"

#include <algorithm>
#include <string>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

Point2 P(const std::complex<double>& z) { return {z.real(), z.imag()}; }

// The roots of triangle t taken by its followers `who` (1 or 2 of them,
// starting at `from`): the nearer root for one, the pairing of least total
// distance for two.
std::vector<Point2> TakeRoots(const Triangle& t, const std::vector<int>& who,
                              const std::vector<Point2>& from,
                              const std::vector<Point2>& agents) {
  const auto z = GaussLucasRoots(agents[t[0]], agents[t[1]], agents[t[2]]);
  const Point2 r0 = P(z[0]), r1 = P(z[1]);
  if (who.size() == 1) {
    return {(r0 - from[who[0]]).norm() <= (r1 - from[who[0]]).norm() ? r0 : r1};
  }
  const Point2& a = from[who[0]];
  const Point2& b = from[who[1]];
  if ((a - r0).norm() + (b - r1).norm() <= (a - r1).norm() + (b - r0).norm())
    return {r0, r1};
  return {r1, r0};
}

}  // namespace

int ContainmentCapacity(int leaders, int levels) {
  int total = 0, triangles = leaders - 2;
  for (int k = 0; k < levels; ++k) {
    total += 2 * triangles;
    triangles *= 5;
  }
  return total;
}

std::vector<FollowerSlot> PlanContainment(const std::vector<Point2>& leaders,
                                          const std::vector<Point2>& followers,
                                          int levels) {
  const int n = static_cast<int>(leaders.size());
  const int m = static_cast<int>(followers.size());
  if (n < 3) throw Error("containment: needs at least 3 leaders");
  if (levels < 1) throw Error("containment: levels must be >= 1");
  if (m > ContainmentCapacity(n, levels) ||
      (levels > 1 && m <= ContainmentCapacity(n, levels - 1))) {
    throw Error(
        "containment: " + std::to_string(m) + " followers do not fit " +
        std::to_string(levels) + " level(s) over " + std::to_string(n) +
        " leaders (level " + std::to_string(levels) + " holds more than " +
        std::to_string(ContainmentCapacity(n, levels - 1)) + " and at most " +
        std::to_string(ContainmentCapacity(n, levels)) + ")");
  }
  // agent positions at planning time: leaders, then planned set-points
  std::vector<Point2> agents = leaders;
  std::vector<Triangle> triangles = FanTriangles(RaySweepOrder(leaders));
  std::vector<FollowerSlot> slots;
  int next = 0;
  for (int level = 1; level <= levels && next < m; ++level) {
    const int here = std::min(m - next, 2 * static_cast<int>(triangles.size()));
    const std::vector<int> capacity =
        FollowersPerTriangle(static_cast<int>(triangles.size()), here);
    const std::vector<Point2> mine(followers.begin() + next,
                                   followers.begin() + next + here);
    const std::vector<int> of =
        AssignToTriangles(mine, agents, triangles, capacity);
    std::vector<std::vector<int>> inside(triangles.size());
    for (int f = 0; f < here; ++f) inside[of[f]].push_back(f);
    agents.resize(n + next + here);
    for (size_t t = 0; t < triangles.size(); ++t) {
      if (inside[t].empty()) continue;
      const std::vector<Point2> roots =
          TakeRoots(triangles[t], inside[t], mine, agents);
      for (size_t k = 0; k < inside[t].size(); ++k) {
        const int agent = n + next + inside[t][k];
        agents[agent] = roots[k];
        slots.push_back({agent, level, triangles[t], roots[k]});
        inside[t][k] = agent;
      }
    }
    std::vector<Triangle> finer;
    for (size_t t = 0; t < triangles.size() && level < levels; ++t) {
      if (inside[t].size() != 2) continue;
      const double gap = (agents[inside[t][0]] - agents[inside[t][1]]).norm();
      const Triangle& tr = triangles[t];
      const double side = (agents[tr[0]] - agents[tr[1]]).norm();
      if (gap < 1e-6 * side) {
        throw Error("containment: triangle " + std::to_string(tr[0]) + "-" +
                    std::to_string(tr[1]) + "-" + std::to_string(tr[2]) +
                    " is equilateral: its two roots coincide and it cannot "
                    "be split for level " +
                    std::to_string(level + 1));
      }
      for (const Triangle& s :
           SplitWithTwoPoints(triangles[t], inside[t][0], inside[t][1], agents))
        finer.push_back(s);
    }
    triangles = finer;
    next += here;
  }
  std::sort(slots.begin(), slots.end(),
            [](const FollowerSlot& a, const FollowerSlot& b) {
              return a.agent < b.agent;
            });
  return slots;
}

Point2 ContainmentFollower::Setpoint(const Point2& self, const Point2& a,
                                     const Point2& b, const Point2& c) {
  const Point2 ref = choice_ == RootChoice::kContinuous ? last_ : self;
  last_ = FollowerSetpoint(ref, a, b, c);
  return last_;
}

}  // namespace pg::formation
