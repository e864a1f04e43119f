#include "controllers/formation/containment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

double Area(const Point2& a, const Point2& b, const Point2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// Hand-worked: P(z) = z (z - 1)(z - i), P'(z) = 3 z^2 - 2 (1 + i) z + i,
// discriminant 4 (1 + i)^2 - 12 i = -4 i, sqrt = sqrt2 (1 - i): roots
// (2 + 2 i +- sqrt2 (1 - i)) / 6.
TEST(Containment, GaussLucasRootsOfTheUnitRightTriangle) {
  const auto r = GaussLucasRoots({0, 0}, {1, 0}, {0, 1});
  const double s = std::sqrt(2.0);
  const std::complex<double> want0((2 + s) / 6, (2 - s) / 6);
  const std::complex<double> want1((2 - s) / 6, (2 + s) / 6);
  const bool direct = std::abs(r[0] - want0) < 1e-15;
  EXPECT_LT(std::abs(r[direct ? 0 : 1] - want0), 1e-15);
  EXPECT_LT(std::abs(r[direct ? 1 : 0] - want1), 1e-15);
}

// Over random triangles: P'(r) = 0, both roots inside the triangle (Gauss-
// Lucas), their midpoint the centroid (sum of roots = 2/3 sum z_k).
TEST(Containment, RootsAreInsideAndCentredOverRandomTriangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 2000; ++k) {
    const Point2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng));
    if (std::abs(Area(a, b, c)) < 1e-3) continue;
    const auto r = GaussLucasRoots(a, b, c);
    const std::complex<double> z1(a.x(), a.y()), z2(b.x(), b.y()),
        z3(c.x(), c.y());
    for (const auto& z : r) {
      const auto dp = 3.0 * z * z - 2.0 * (z1 + z2 + z3) * z +
                      (z1 * z2 + z2 * z3 + z3 * z1);
      EXPECT_LT(std::abs(dp), 1e-9);
      EXPECT_TRUE(InsideConvexHull({z.real(), z.imag()}, {a, b, c}, 1e-12));
    }
    const Point2 mid((r[0] + r[1]).real() / 2, (r[0] + r[1]).imag() / 2);
    EXPECT_LT((mid - (a + b + c) / 3.0).norm(), 1e-12);
  }
}

// P(z) = (z - c)^3 - r^3 for an equilateral triangle: P' = 3 (z - c)^2,
// a double root at the centroid, so its two followers would coincide.
TEST(Containment, EquilateralTriangleHasADoubleRootAtItsCentroid) {
  const double h = std::sqrt(3.0) / 2;
  const auto r = GaussLucasRoots({0, 0}, {1, 0}, {0.5, h});
  EXPECT_LT(std::abs(r[0] - r[1]), 1e-7);
  EXPECT_LT(std::abs(r[0] - std::complex<double>(0.5, h / 3)), 1e-7);
}

// The seed's pentagon (Fig. 4.4): any input order gives the cyclic order,
// and Algorithm 1 the fan (1,2,3), (1,3,4), (1,4,5).
TEST(Containment, RaySweepAndFanTriangulationOfAPentagon) {
  std::vector<Point2> ccw;
  for (int k = 0; k < 5; ++k) {
    const double a = -M_PI + 0.3 + 2 * M_PI * k / 5;
    ccw.push_back({std::cos(a), std::sin(a)});
  }
  const std::vector<Point2> shuffled = {ccw[3], ccw[0], ccw[4], ccw[1], ccw[2]};
  const std::vector<int> order = RaySweepOrder(shuffled);
  EXPECT_EQ(order, (std::vector<int>{1, 3, 4, 0, 2}));
  const auto tri = FanTriangles(order);
  ASSERT_EQ(tri.size(), 3u);
  EXPECT_EQ(tri[0], (Triangle{1, 3, 4}));
  EXPECT_EQ(tri[1], (Triangle{1, 4, 0}));
  EXPECT_EQ(tri[2], (Triangle{1, 0, 2}));
  double area = 0;
  for (const auto& t : tri) {
    const double at = Area(shuffled[t[0]], shuffled[t[1]], shuffled[t[2]]);
    EXPECT_GT(at, 0);  // counter-clockwise, non-degenerate
    area += at;
  }
  EXPECT_NEAR(area, 2.5 * std::sin(2 * M_PI / 5), 1e-12);
  EXPECT_THROW(FanTriangles({0, 1}), Error);
}

// Algorithm 2 by hand: 3 triangles, 4 followers: [2,2,2] -> [1,2,2] ->
// [1,1,2].
TEST(Containment, FollowersPerTriangleFollowsAlgorithmTwo) {
  EXPECT_EQ(FollowersPerTriangle(3, 4), (std::vector<int>{1, 1, 2}));
  EXPECT_EQ(FollowersPerTriangle(3, 6), (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(FollowersPerTriangle(2, 2), (std::vector<int>{1, 1}));
  EXPECT_EQ(FollowersPerTriangle(3, 1), (std::vector<int>{0, 0, 1}));
  EXPECT_THROW(FollowersPerTriangle(2, 5), Error);
}

TEST(Containment, NearestTriangleWithRoom) {
  const std::vector<Point2> agents = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Triangle> tri = {{0, 1, 2}, {0, 2, 3}};
  // three followers near the lower triangle, room for 2 there
  const std::vector<Point2> f = {{1.5, -1}, {1.6, -1.2}, {1.4, -0.9}};
  const std::vector<int> of = AssignToTriangles(f, agents, tri, {2, 2});
  EXPECT_EQ(std::count(of.begin(), of.end(), 0), 2);
  EXPECT_EQ(of[1], 1);  // the farthest from the lower centroid moves up
}

TEST(Containment, TwoPointsSplitATriangleIntoFive) {
  const std::vector<Point2> agents = {
      {0, 0}, {3, 0}, {0, 3}, {0.8, 0.5}, {0.5, 1.4}};
  const auto five = SplitWithTwoPoints({0, 1, 2}, 3, 4, agents);
  ASSERT_EQ(five.size(), 5u);
  double area = 0;
  for (const auto& t : five) {
    const double at = Area(agents[t[0]], agents[t[1]], agents[t[2]]);
    EXPECT_GT(at, 0);
    area += at;
  }
  EXPECT_NEAR(area, 4.5, 1e-12);
}

}  // namespace
}  // namespace pg::formation
