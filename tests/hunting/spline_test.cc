#include "controllers/hunting/spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/hunting/lookahead.h"
#include "src/sim/error.h"

namespace pg::hunt {
namespace {

// a cubic per axis and its derivatives
Eigen::Vector3d Cubic(double t) {
  return {1.0 + 2.0 * t - 0.5 * t * t + 0.3 * t * t * t, -0.2 * t * t * t + t,
          0.7 - 0.1 * t + 0.4 * t * t};
}
Eigen::Vector3d CubicD(double t) {
  return {2.0 - t + 0.9 * t * t, -0.6 * t * t + 1.0, -0.1 + 0.8 * t};
}
Eigen::Vector3d CubicDd(double t) { return {-1.0 + 1.8 * t, -1.2 * t, 0.8}; }

TEST(CubicSpline, NotAKnotReproducesACubicExactly) {
  // uneven knots, as an irregular waypoint stream would give
  const std::vector<double> t{0.0,  0.1, 0.25, 0.3, 0.5,
                              0.65, 0.8, 0.9,  1.0, 1.2};
  std::vector<Eigen::Vector3d> p;
  for (double ti : t) p.push_back(Cubic(ti));
  const CubicSpline s(t, p);
  for (double x = -0.1; x <= 1.3; x += 0.013) {  // also extrapolated
    const Reference r = s.At(x);
    // a dense 10x10 solve of O(1) data: errors of a few 1e-14 expected;
    // 1e-11 still fails for any wrong end condition (those miss by >1e-3)
    EXPECT_LT((r.p - Cubic(x)).norm(), 1e-11) << x;
    EXPECT_LT((r.v - CubicD(x)).norm(), 1e-10) << x;
    EXPECT_LT((r.a - CubicDd(x)).norm(), 1e-9) << x;
  }
  // the natural spline cannot (its end curvature is forced to zero)
  const CubicSpline nat(t, p, SplineEnd::kNatural);
  EXPECT_GT((nat.At(0.05).p - Cubic(0.05)).norm(), 1e-4);
  EXPECT_NEAR(nat.At(0.0).a.norm(), 0.0, 1e-12);
}

TEST(CubicSpline, LowKnotCountsAndErrors) {
  // two knots: the line; three knots: the parabola through them
  const CubicSpline line({0.0, 2.0},
                         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 4, 6)});
  EXPECT_LT((line.At(0.5).p - Eigen::Vector3d(0.5, 1, 1.5)).norm(), 1e-15);
  EXPECT_LT((line.At(1.3).v - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  auto par = [](double t) {
    return Eigen::Vector3d(t * t, 1 - t, 3 * t * t - t);
  };
  const CubicSpline p3({0.0, 0.4, 1.0}, {par(0.0), par(0.4), par(1.0)});
  EXPECT_LT((p3.At(0.7).p - par(0.7)).norm(), 1e-14);
  EXPECT_THROW(CubicSpline({0.0}, {Eigen::Vector3d::Zero()}), pg::Error);
  EXPECT_THROW(CubicSpline({0.0, 0.0},
                           {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               pg::Error);
}

TEST(CubicSpline, VelocityAndAccelerationAreContinuousAtKnots) {
  // rough data (not a polynomial): jumps across knots would show as O(1)
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<Eigen::Vector3d> p;
  for (double ti : t)
    p.emplace_back(std::sin(ti), std::cos(2 * ti), ti * ti * 0.1);
  const CubicSpline s(t, p);
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    const double e = 1e-9;  // one-sided evaluations
    const Reference l = s.At(t[i] - e), r = s.At(t[i] + e);
    EXPECT_LT((s.At(t[i]).p - p[i]).norm(), 1e-12);  // interpolates
    // over 2e-9 s: v changes by |a| 2e-9 < 1e-8, a by |jerk| 2e-9
    EXPECT_LT((l.v - r.v).norm(), 1e-7) << i;
    EXPECT_LT((l.a - r.a).norm(), 1e-7) << i;
  }
}

TEST(WaypointReference, SeedLeadOfFiveWaypointPeriods) {
  // waypoints of a constant-velocity motion: reference = that motion 0.5 s on
  const Eigen::Vector3d p0(0.1, 0.2, 1.0), vel(0.3, -0.1, 0.05);
  std::vector<Eigen::Vector3d> w;
  for (int k = 1; k <= 10; ++k) w.push_back(p0 + vel * (0.1 * k));
  const Reference r = WaypointReference(p0, w, 0.1);
  EXPECT_LT((r.p - (p0 + 0.5 * vel)).norm(), 1e-12);
  EXPECT_LT((r.v - vel).norm(), 1e-11);
  EXPECT_LT(r.a.norm(), 1e-10);
  // design #2's predicted look-aheads: 0.5 s is knot 5 (interpolated
  // exactly) and the velocity points towards the vertex
  const Eigen::Vector3d t(0, 0, 1), vertex(0.3, 0.3, 1.3);
  const Eigen::Vector3d start = p0 + Eigen::Vector3d(1, 0, 0);
  const auto pred = PredictLookAheads(start, vertex, t, {}, 10);
  const Reference r2 = WaypointReference(start, pred, 0.1);
  EXPECT_LT((r2.p - pred[4]).norm(), 1e-12);
  EXPECT_GT(r2.v.dot(vertex - r2.p), 0.0);
  EXPECT_THROW(WaypointReference(p0, w, 0.0), pg::Error);
}

}  // namespace
}  // namespace pg::hunt
