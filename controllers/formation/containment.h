// Containment control by the Gauss-Lucas theorem (seed 002, chapter 4):
// leaders span a convex polygon in the horizontal plane; followers go to
// roots of P'(z), P(z) = prod (z - z_k) over the leaders' positions as
// complex numbers z = x + i y, which lie in the leaders' convex hull.
// The seed's practical scheme: order the leaders around their centroid (ray
// sweep), fan-triangulate (Algorithm 1), give each triangle up to two
// followers (Algorithm 2), assign each follower the nearest triangle, and
// send it the root of its triangle's P' (eq. 4.10) nearer to it.
// Multi-level placement: a triangle with its two followers splits into five
// (insert one point, then the other); each new triangle takes two more.
// Positions world frame [m]; only x and y are used.
#ifndef CONTROLLERS_FORMATION_CONTAINMENT_H_
#define CONTROLLERS_FORMATION_CONTAINMENT_H_

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <vector>

namespace pg::formation {

using Point2 = Eigen::Vector2d;
// indices into the agent list (leaders first, then followers by level)
using Triangle = std::array<int, 3>;

// Leader indices sorted counter-clockwise by the angle about their centroid
// (the seed's ray sweep, Fig. 4.5).
std::vector<int> RaySweepOrder(const std::vector<Point2>& leaders);

// Algorithm 1: (L1, L(i+1), L(i+2)) for i = 1..n-2 over the ordered list.
std::vector<Triangle> FanTriangles(const std::vector<int>& order);

// Algorithm 2: followers per triangle (2 each, then one fewer per triangle
// cyclically until the total is m). Throws pg::Error when m > 2 triangles
// or m < 0.
std::vector<int> FollowersPerTriangle(int triangles, int m);

// Each follower to the nearest triangle centroid that has room (pairs taken
// by increasing distance, ties by index): returns the triangle of each
// follower.
std::vector<int> AssignToTriangles(const std::vector<Point2>& followers,
                                   const std::vector<Point2>& agents,
                                   const std::vector<Triangle>& triangles,
                                   const std::vector<int>& capacity);

// The two roots of P'(z) = 3 z^2 - 2 (z1 + z2 + z3) z + (z1 z2 + z2 z3 +
// z3 z1) (eq. 4.10). They coincide (at the centroid) for an equilateral
// triangle: the seed's "two followers never coincide" needs a triangle
// that is not equilateral (Marden: the roots are the foci of the Steiner
// inellipse, a circle exactly then).
std::array<std::complex<double>, 2> GaussLucasRoots(const Point2& a,
                                                    const Point2& b,
                                                    const Point2& c);

// The root of the triangle's P' nearer to `self`: a follower's set-point
// from its three neighbours' positions alone.
Point2 FollowerSetpoint(const Point2& self, const Point2& a, const Point2& b,
                        const Point2& c);

// The five triangles of `t` after inserting the interior points p then q
// (indices), each insertion splitting the triangle that holds the point.
std::vector<Triangle> SplitWithTwoPoints(const Triangle& t, int p, int q,
                                         const std::vector<Point2>& agents);

// True when x lies in the convex polygon whose vertices are `hull_points`
// (in any order, but in convex position, as the leaders are), within tol_m.
bool InsideConvexHull(const Point2& x, const std::vector<Point2>& hull_points,
                      double tol_m = 1e-9);
// How far x lies outside that polygon [m]: the largest distance beyond an
// edge's line (0 inside; the distance itself where the nearest point is on
// an edge, a lower bound near a vertex).
double DistanceOutside(const Point2& x, const std::vector<Point2>& hull_points);

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_CONTAINMENT_H_
