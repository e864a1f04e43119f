#include "controllers/hunting/simultaneous.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "controllers/hunting/platonic.h"
#include "controllers/hunting/pursuit.h"
#include "src/sim/error.h"

namespace pg::hunt {
namespace {

TEST(MinJerk, ProfileAndPeaks) {
  EXPECT_EQ(MinJerk(0.0), 0.0);
  EXPECT_EQ(MinJerk(1.0), 1.0);
  EXPECT_NEAR(MinJerk(0.5), 0.5, 1e-15);
  EXPECT_NEAR(MinJerkDot(0.5), kMinJerkPeakRate, 1e-12);
  const double tau = 0.5 - std::sqrt(3.0) / 6.0;  // peak acceleration
  EXPECT_NEAR(MinJerkDdot(tau), kMinJerkPeakAccel, 1e-12);
  double dmax = 0, amax = 0;
  for (double s = 0; s <= 1.0; s += 1e-4) {
    dmax = std::max(dmax, MinJerkDot(s));
    amax = std::max(amax, std::abs(MinJerkDdot(s)));
  }
  EXPECT_LE(dmax, kMinJerkPeakRate + 1e-12);
  EXPECT_LE(amax, kMinJerkPeakAccel + 1e-12);
}

TEST(TimedArc, FollowsTheDesignOneCurveWithConsistentDerivatives) {
  const Eigen::Vector3d t(0.2, 0.3, 1.5);
  const Eigen::Vector3d agent = t + Eigen::Vector3d(-1.4, 0.5, -0.3);
  const Eigen::Vector3d vertex = t + Eigen::Vector3d(0.3, 0.3, 0.3);
  const TimedArc arc(agent, vertex, t, 4.0, 1.0);
  EXPECT_LT((arc.At(0.0).p - agent).norm(), 1e-12);  // before t0: held
  EXPECT_LT((arc.At(5.0).p - vertex).norm(), 1e-12);
  EXPECT_EQ(arc.At(5.0).v, Eigen::Vector3d::Zero());
  // every point lies on the design-#1 curve (its 20-waypoint samples are
  // the same curve at sigma = i / 20)
  const auto w = ArcWaypoints(agent, vertex, t, 20);
  for (int i = 1; i <= 20; ++i) {
    // time at which sigma = i / 20: invert the monotone law by bisection
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (MinJerk(mid) < i / 20.0 ? lo : hi) = mid;
    }
    EXPECT_LT((arc.At(1.0 + 4.0 * lo).p - w[i - 1]).norm(), 1e-9) << i;
  }
  // v and a are the time derivatives of p (central differences, h = 1e-5:
  // truncation h^2 |p'''| ~ 1e-10, rounding 1e-16 / 1e-5 ~ 1e-11)
  const double h = 1e-5;
  for (double s = 1.2; s < 5.0; s += 0.37) {
    const Reference r = arc.At(s);
    const Eigen::Vector3d v_num = (arc.At(s + h).p - arc.At(s - h).p) / (2 * h);
    const Eigen::Vector3d a_num = (arc.At(s + h).v - arc.At(s - h).v) / (2 * h);
    EXPECT_LT((v_num - r.v).norm(), 1e-8) << s;
    EXPECT_LT((a_num - r.a).norm(), 1e-7) << s;
  }
}

TEST(Simultaneous, CommonArrivalTimeWithinLimits) {
  const Eigen::Vector3d t(0, 0, 1.5);
  const auto v = SolidVertices(Solid::kOctahedron, t, 0.6);
  const std::vector<Eigen::Vector3d> h{t + Eigen::Vector3d(2.0, 0.1, 0.0),
                                       t + Eigen::Vector3d(-0.9, 0.2, 0.1),
                                       t + Eigen::Vector3d(0.1, 1.2, -0.2),
                                       t + Eigen::Vector3d(0.3, -2.5, 0.3),
                                       t + Eigen::Vector3d(0.2, 0.1, 1.0),
                                       t + Eigen::Vector3d(-0.1, -0.3, -1.1)};
  SimultaneousParams p;
  p.v_max = 0.5;
  p.a_max = 1.0;
  const SimultaneousPlan plan = PlanSimultaneous(h, v, t, p);
  // each hunter alone would need a different time: the scaling is needed
  std::vector<double> own;
  for (int i = 0; i < 6; ++i) {
    own.push_back(
        MinArcDuration(h[i], v[plan.vertex_of_hunter[i]], t, p.v_max, p.a_max));
  }
  const auto [lo, hi] = std::minmax_element(own.begin(), own.end());
  EXPECT_GT(*hi / *lo, 2.0);
  EXPECT_NEAR(plan.arrival_time, *hi, 1e-12);
  double vmax = 0, amax = 0;
  for (int i = 0; i < 6; ++i) {
    const TimedArc& arc = plan.arcs[i];
    // all arrive together, at rest, on their vertices
    EXPECT_EQ(arc.arrival_time(), plan.arrival_time);
    const Reference end = arc.At(plan.arrival_time);
    EXPECT_LT((end.p - v[plan.vertex_of_hunter[i]]).norm(), 1e-12);
    EXPECT_LT(end.v.norm() + end.a.norm(), 1e-12);
    // and not before: at 0.8 T the law has 5.8 % of each arc (>= 0.5 m
    // here) left, so every hunter is still > 1 cm away; an early arrival
    // (own minimum time, < T / 2 for the fastest) would be on its vertex
    const double gap = (arc.At(0.8 * plan.arrival_time).p - end.p).norm();
    EXPECT_GT(gap, 0.01) << i;
    for (double s = 0; s <= plan.arrival_time; s += 0.01) {
      const Reference r = arc.At(s);
      vmax = std::max(vmax, r.v.norm());
      amax = std::max(amax, r.a.norm());
    }
  }
  EXPECT_LE(vmax, p.v_max * (1 + 1e-9));
  EXPECT_LE(amax, p.a_max * (1 + 1e-9));
  // the bound is not loose for the binding hunter: within 40 %
  EXPECT_GT(std::max(vmax / p.v_max, amax / p.a_max), 0.6);
}

// four hunters where the Hungarian assignment makes one hunter fly through
// another's downwash column; a single swap removes it
TEST(Simultaneous, DownwashRepairBySwap) {
  const Eigen::Vector3d t(0, 0, 1.5);
  const auto v = SolidVertices(Solid::kTetrahedron, t, 0.6);
  const std::vector<Eigen::Vector3d> h{{0.360, -1.421, 1.150},
                                       {0.749, -0.659, 1.406},
                                       {-0.261, 0.866, 1.882},
                                       {0.679, -0.312, 0.971}};
  const SimultaneousPlan plan = PlanSimultaneous(h, v, t);
  EXPECT_GT(plan.hungarian_downwash.exposure_s, 0.5);
  EXPECT_GT(plan.hungarian_downwash.pairs, 0);
  EXPECT_EQ(plan.downwash.exposure_s, 0.0);
  EXPECT_EQ(plan.swaps, 1);
  EXPECT_GT(plan.angle_cost, plan.hungarian_cost);  // paid for in angle cost
  EXPECT_LE(plan.angle_cost - plan.hungarian_cost,
            SimultaneousParams{}.max_cost_increase);
  // no budget: the Hungarian assignment is kept
  SimultaneousParams strict;
  strict.max_cost_increase = 0.0;
  const SimultaneousPlan kept = PlanSimultaneous(h, v, t, strict);
  EXPECT_EQ(kept.swaps, 0);
  EXPECT_EQ(kept.downwash.exposure_s, kept.hungarian_downwash.exposure_s);
}

TEST(Simultaneous, RepairNeverHurtsOnRandomStarts) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const Eigen::Vector3d t(0, 0, 1.5);
  const auto v = SolidVertices(Solid::kTetrahedron, t, 0.6);
  double before = 0, after = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::Vector3d> h;
    for (int i = 0; i < 4; ++i)
      h.push_back(t + Eigen::Vector3d(u(rng), u(rng), 0.6 * u(rng)));
    const SimultaneousPlan plan = PlanSimultaneous(h, v, t);
    EXPECT_LE(plan.downwash.exposure_s, plan.hungarian_downwash.exposure_s);
    EXPECT_LE(plan.angle_cost - plan.hungarian_cost, 0.5 + 1e-12);
    before += plan.hungarian_downwash.exposure_s;
    after += plan.downwash.exposure_s;
  }
  EXPECT_LT(after, before);
}

TEST(Simultaneous, DownwashCheckGeometry) {
  // a hunter flying straight over a hovering one (arcs of zero angle:
  // radial lines) is flagged; the same path 0.3 m to the side is not
  const Eigen::Vector3d t(0, 0, 1);
  DownwashZone zone;  // radius 0.25 m, depth 1 m
  const TimedArc below({0.5, 0, 1.0}, {0.5, 0, 1.0}, t, 0.0);
  const TimedArc over({2.0, 0, 1.5}, {0.2, 0, 1.5 - 0.45}, t, 4.0);
  const DownwashReport r = CheckDownwash({over, below}, zone);
  EXPECT_GT(r.exposure_s, 0.0);
  EXPECT_EQ(r.pairs, 1);
  EXPECT_LT(r.min_horizontal, 0.01);
  const TimedArc side({2.0, 0.3, 1.5}, {0.2, 0.3, 1.05}, t, 4.0);
  EXPECT_EQ(CheckDownwash({side, below}, zone).exposure_s, 0.0);
  EXPECT_THROW(PlanSimultaneous({t}, {}, t), pg::Error);
}

}  // namespace
}  // namespace pg::hunt
