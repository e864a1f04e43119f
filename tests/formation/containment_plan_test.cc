#include "controllers/formation/containment_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

// The seed: 3 leaders give 2 followers, then 10 more (Fig. 4.2).
TEST(ContainmentPlan, CapacityPerLevel) {
  EXPECT_EQ(ContainmentCapacity(3, 1), 2);
  EXPECT_EQ(ContainmentCapacity(3, 2), 12);
  EXPECT_EQ(ContainmentCapacity(4, 1), 4);
  EXPECT_EQ(ContainmentCapacity(5, 3), 6 + 30 + 150);
}

std::vector<Point2> Ring(int n, double radius, double phase, double y_squash) {
  std::vector<Point2> p;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    p.push_back({radius * std::cos(a), y_squash * radius * std::sin(a)});
  }
  return p;
}

TEST(ContainmentPlan, TwoLevelsOverThreeLeadersPlaceTwelveInside) {
  // a scalene triangle (an equilateral one has a double root)
  const std::vector<Point2> leaders = {{0, 0}, {3, 0.4}, {0.7, 2.5}};
  const std::vector<Point2> followers = Ring(12, 5.0, 0.1, 1.0);
  const auto slots = PlanContainment(leaders, followers, 2);
  ASSERT_EQ(slots.size(), 12u);
  std::vector<Point2> agents = leaders;
  for (const auto& s : slots) agents.push_back(s.planned);
  int level1 = 0;
  for (size_t k = 0; k < slots.size(); ++k) {
    const FollowerSlot& s = slots[k];
    EXPECT_EQ(s.agent, 3 + static_cast<int>(k));
    level1 += s.level == 1;
    EXPECT_TRUE(
        InsideConvexHull(s.planned,
                         {agents[s.neighbours[0]], agents[s.neighbours[1]],
                          agents[s.neighbours[2]]},
                         1e-12));
    for (int j : s.neighbours) EXPECT_LT(j, s.agent);  // placed earlier
  }
  EXPECT_EQ(level1, 2);
  double gap = 1e9;
  for (size_t a = 3; a < agents.size(); ++a) {
    for (size_t b = a + 1; b < agents.size(); ++b)
      gap = std::min(gap, (agents[a] - agents[b]).norm());
  }
  EXPECT_GT(gap, 1e-3);  // no two planned set-points coincide
  EXPECT_THROW(PlanContainment(leaders, Ring(13, 5, 0, 1), 2), Error);
  EXPECT_THROW(PlanContainment(leaders, Ring(2, 5, 0, 1), 2), Error);
}

// Leaders (a squashed square) rotate and breathe; each follower tracks its
// set-point as a first-order lag. Gauss-Lucas keeps every set-point inside
// the leaders' hull at every instant; with smooth leader motion the
// continuous root choice moves set-points smoothly (no jump larger than a
// few leader steps), the seed's nearest-to-self choice too here (its roots
// stay apart).
TEST(ContainmentPlan, MovingLeadersKeepSetpointsInsideAndSmooth) {
  for (RootChoice choice :
       {RootChoice::kContinuous, RootChoice::kNearestToSelf}) {
    std::vector<Point2> leaders = Ring(4, 1.0, 0.2, 0.6);
    std::vector<Point2> followers = Ring(4, 3.0, 0.0, 1.0);
    const auto slots = PlanContainment(leaders, followers, 1);
    std::vector<ContainmentFollower> law;
    for (const auto& s : slots) law.emplace_back(choice, s.planned);
    const double dt = 0.01;
    double worst_jump = 0, worst_leader_step = 0;
    std::vector<Point2> last(4);
    int inside_steps = 0, steps = 0;
    for (int k = 0; k < 3000; ++k) {
      const double t = k * dt;
      const double scale = 1.0 + 0.3 * std::sin(0.5 * t);
      std::vector<Point2> now = Ring(4, scale, 0.2 + 0.4 * t, 0.6);
      if (k > 0) {
        for (int l = 0; l < 4; ++l)
          worst_leader_step =
              std::max(worst_leader_step, (now[l] - leaders[l]).norm());
      }
      leaders = now;
      std::vector<Point2> agents = leaders;
      agents.insert(agents.end(), followers.begin(), followers.end());
      bool all_inside = true;
      for (size_t f = 0; f < slots.size(); ++f) {
        const Triangle& n = slots[f].neighbours;
        const Point2 sp = law[f].Setpoint(followers[f], agents[n[0]],
                                          agents[n[1]], agents[n[2]]);
        EXPECT_TRUE(InsideConvexHull(sp, leaders, 1e-12));
        if (k > 0) worst_jump = std::max(worst_jump, (sp - last[f]).norm());
        last[f] = sp;
        followers[f] += 2.0 * dt * (sp - followers[f]);  // 0.5 s lag
        all_inside &= InsideConvexHull(followers[f], leaders, 0.0);
      }
      if (k * dt > 5.0) {
        ++steps;
        inside_steps += all_inside;
      }
    }
    EXPECT_LT(worst_jump, 3 * worst_leader_step);
    // after 5 s (10 lags) the followers trail their set-points by far less
    // than the set-points' distance to the hull: always inside
    EXPECT_EQ(inside_steps, steps);
  }
}

}  // namespace
}  // namespace pg::formation
