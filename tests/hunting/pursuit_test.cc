#include "controllers/hunting/pursuit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "src/sim/error.h"

namespace pg::hunt {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ArcWaypoints, CirclesAndRaysOfTheSeedConstruction) {
  const Eigen::Vector3d t(1.0, -0.5, 1.2);
  const Eigen::Vector3d agent = t + Eigen::Vector3d(2.0, 0.0, 0.0);
  const Eigen::Vector3d vertex = t + Eigen::Vector3d(0.0, 0.5, 0.5);
  const int n = 20;
  const auto w = ArcWaypoints(agent, vertex, t, n);
  ASSERT_EQ(static_cast<int>(w.size()), n);
  const Eigen::Vector3d a = agent - t, v = vertex - t;
  const double theta = std::acos(a.normalized().dot(v.normalized()));
  const Eigen::Vector3d normal = a.cross(v).normalized();
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d r = w[i - 1] - t;
    // i-th circle: radius linear from |a| to |v|
    EXPECT_NEAR(r.norm(), a.norm() + (v.norm() - a.norm()) * i / n, 1e-12);
    // i-th dashed line: angle i theta / n from a, in the agent-vertex plane
    EXPECT_NEAR(
        std::acos(std::clamp(r.normalized().dot(a.normalized()), -1.0, 1.0)),
        theta * i / n, 1e-9);  // acos near 0 loses ~sqrt(eps)
    EXPECT_NEAR(r.dot(normal), 0.0, 1e-12);
  }
  EXPECT_EQ(w.back(), vertex);
  // more waypoints sample the same curve more finely: the polyline length
  // converges from below (seed figure 16: 10, 20, 50 waypoints)
  const double l10 = PathLength(ArcWaypoints(agent, vertex, t, 10));
  const double l50 = PathLength(ArcWaypoints(agent, vertex, t, 50));
  const double l500 = PathLength(ArcWaypoints(agent, vertex, t, 500));
  EXPECT_LT(l10, l50);
  EXPECT_LT(l50, l500);
  EXPECT_THROW(ArcWaypoints(agent, vertex, t, 0), pg::Error);
}

TEST(ArcWaypoints, OppositeSideGoesOverOrUnderTheTarget) {
  const Eigen::Vector3d t(0, 0, 1);
  const auto w = ArcWaypoints(t + Eigen::Vector3d(1, 0, 0),
                              t + Eigen::Vector3d(-1, 0, 0), t, 4);
  // halfway (i = 2) the point is a quarter turn round, on the vertical
  // (horizontal rotation axis), radius 1
  EXPECT_NEAR(std::abs(w[1].z() - t.z()), 1.0, 1e-12);
  EXPECT_NEAR((w[1] - t).head<2>().norm(), 0.0, 1e-12);
}

TEST(PurePursuit, StraightLine) {
  // path along x at y = 0, z = 1; vehicle 0.1 m beside it
  const std::vector<Eigen::Vector3d> path{{0, 0, 1}, {1, 0, 1}, {3, 0, 1}};
  for (double l : {0.05, 0.15, 0.30}) {  // the seed's figure 19
    PurePursuit pp(path, l);
    const Eigen::Vector3d pos(0.5, 0.04, 1.0);
    const Eigen::Vector3d g = pp.LookAhead(pos);
    // on the line, at distance L, ahead of the projection
    EXPECT_NEAR(g.y(), 0.0, 1e-15);
    EXPECT_NEAR(g.z(), 1.0, 1e-15);
    EXPECT_NEAR((g - pos).norm(), l, 1e-12);
    EXPECT_NEAR(g.x(), 0.5 + std::sqrt(l * l - 0.04 * 0.04), 1e-12);
    EXPECT_NEAR(pp.progress(), 0.5, 1e-12);
  }
  // across the kink at x = 1 and near the end
  PurePursuit pp(path, 0.3);
  EXPECT_NEAR(pp.LookAhead({0.9, 0, 1}).x(), 1.2, 1e-12);
  EXPECT_EQ(pp.LookAhead({2.9, 0, 1}), path.back());
  // progress does not go back when the vehicle does: far behind (farther
  // than L from the rest of the path) the goal is the last closest point
  EXPECT_NEAR(pp.LookAhead({0.0, 0, 1}).x(), 2.9, 1e-12);
  EXPECT_NEAR(pp.progress(), 2.9, 1e-12);
}

TEST(PurePursuit, CircleChordAndCurvature) {
  // fine polyline of a circle of radius R (chord error R (1 - cos(pi/N)))
  const double r = 0.8;
  const int n = 3600;
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * kPi * i / n;
    path.emplace_back(r * std::cos(a), r * std::sin(a), 0.5);
  }
  const double sag = r * (1 - std::cos(kPi / n));  // 3e-7 m
  const double l = 0.3;
  PurePursuit pp(path, l);
  // vehicle on the circle at angle 0.5 rad
  const Eigen::Vector3d pos(r * std::cos(0.5), r * std::sin(0.5), 0.5);
  const Eigen::Vector3d g = pp.LookAhead(pos);
  EXPECT_NEAR((g - pos).norm(), l, 1e-12);
  // on the circle, at the chord angle 2 asin(L / 2R) further on
  EXPECT_NEAR(g.head<2>().norm(), r, 2 * sag);
  EXPECT_NEAR(std::atan2(g.y(), g.x()), 0.5 + 2 * std::asin(l / (2 * r)), 1e-5);
  // the pure-pursuit arc of a vehicle heading along the tangent is the
  // circle itself: curvature 1/R (tolerance from the chord error)
  EXPECT_NEAR(PursuitCurvature(pos, 0.5 + kPi / 2, g), 1.0 / r, 1e-4);
  // heading straight at the goal: no curvature
  const double at_goal = std::atan2(g.y() - pos.y(), g.x() - pos.x());
  EXPECT_NEAR(PursuitCurvature(pos, at_goal, g), 0.0, 1e-12);
}

TEST(PurePursuit, FollowingTheArcReachesTheVertex) {
  // kinematic vehicle moving at 0.5 m/s towards the look-ahead point, 100 Hz
  const Eigen::Vector3d t(0, 0, 1);
  const Eigen::Vector3d vertex = t + Eigen::Vector3d(0.5, 0.5, 0.5);
  Eigen::Vector3d p = t + Eigen::Vector3d(-1.5, 0.2, -0.3);
  PurePursuit pp(ArcWaypoints(p, vertex, t, 20), 0.15);
  double max_dev = 0.0;
  const auto fine = ArcWaypoints(p, vertex, t, 2000);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d d = pp.LookAhead(p) - p;
    const double step = std::min(d.norm(), 0.005);
    if (d.norm() > 0) p += step * d.normalized();
    double dmin = 1e9;
    for (const auto& q : fine) dmin = std::min(dmin, (q - p).norm());
    max_dev = std::max(max_dev, dmin);
  }
  EXPECT_LT((p - vertex).norm(), 1e-9);
  // cuts corners of the 20-segment polyline by less than a few cm
  EXPECT_LT(max_dev, 0.03);
}

}  // namespace
}  // namespace pg::hunt
