#include "controllers/formation/containment.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

std::complex<double> C(const Point2& p) { return {p.x(), p.y()}; }

double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

bool InTriangle(const Point2& x, const Point2& a, const Point2& b,
                const Point2& c) {
  const double d1 = Cross(a, b, x), d2 = Cross(b, c, x), d3 = Cross(c, a, x);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

}  // namespace

std::vector<int> RaySweepOrder(const std::vector<Point2>& leaders) {
  Point2 c = Point2::Zero();
  for (const auto& p : leaders) c += p;
  c /= static_cast<double>(leaders.size());
  std::vector<int> order(leaders.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const Point2 da = leaders[a] - c, db = leaders[b] - c;
    return std::atan2(da.y(), da.x()) < std::atan2(db.y(), db.x());
  });
  return order;
}

std::vector<Triangle> FanTriangles(const std::vector<int>& order) {
  if (order.size() < 3) {
    throw Error("containment: needs at least 3 leaders, got " +
                std::to_string(order.size()));
  }
  std::vector<Triangle> tri;
  for (size_t i = 1; i + 1 < order.size(); ++i) {
    tri.push_back({order[0], order[i], order[i + 1]});
  }
  return tri;
}

std::vector<int> FollowersPerTriangle(int triangles, int m) {
  if (m < 0 || m > 2 * triangles) {
    throw Error("containment: " + std::to_string(m) + " followers for " +
                std::to_string(triangles) + " triangles (at most 2 each: " +
                std::to_string(2 * triangles) + ")");
  }
  std::vector<int> count(triangles, 2);
  int k = 2 * triangles, i = 0;
  while (k != m) {
    --count[i];
    i = (i + 1) % triangles;
    --k;
  }
  return count;
}

std::vector<int> AssignToTriangles(const std::vector<Point2>& followers,
                                   const std::vector<Point2>& agents,
                                   const std::vector<Triangle>& triangles,
                                   const std::vector<int>& capacity) {
  std::vector<std::tuple<double, int, int>> pairs;
  for (size_t f = 0; f < followers.size(); ++f) {
    for (size_t t = 0; t < triangles.size(); ++t) {
      const Triangle& tr = triangles[t];
      const Point2 c = (agents[tr[0]] + agents[tr[1]] + agents[tr[2]]) / 3.0;
      pairs.emplace_back((followers[f] - c).norm(), static_cast<int>(f),
                         static_cast<int>(t));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> room = capacity, of(followers.size(), -1);
  for (const auto& [dist, f, t] : pairs) {
    if (of[f] >= 0 || room[t] == 0) continue;
    of[f] = t;
    --room[t];
  }
  for (size_t f = 0; f < of.size(); ++f) {
    if (of[f] < 0) {
      throw Error("containment: no triangle has room for follower " +
                  std::to_string(f));
    }
  }
  return of;
}

std::array<std::complex<double>, 2> GaussLucasRoots(const Point2& a,
                                                    const Point2& b,
                                                    const Point2& c) {
  const std::complex<double> z1 = C(a), z2 = C(b), z3 = C(c);
  const std::complex<double> qa = 3.0, qb = -2.0 * (z1 + z2 + z3),
                             qc = z1 * z2 + z2 * z3 + z3 * z1;
  const std::complex<double> disc = std::sqrt(qb * qb - 4.0 * qa * qc);
  return {(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)};
}

Point2 FollowerSetpoint(const Point2& self, const Point2& a, const Point2& b,
                        const Point2& c) {
  const auto roots = GaussLucasRoots(a, b, c);
  const Point2 r0(roots[0].real(), roots[0].imag());
  const Point2 r1(roots[1].real(), roots[1].imag());
  return (r0 - self).norm() <= (r1 - self).norm() ? r0 : r1;
}

std::vector<Triangle> SplitWithTwoPoints(const Triangle& t, int p, int q,
                                         const std::vector<Point2>& agents) {
  auto split = [&](const Triangle& tr, int x) -> std::vector<Triangle> {
    return {{tr[0], tr[1], x}, {tr[1], tr[2], x}, {tr[2], tr[0], x}};
  };
  std::vector<Triangle> out = split(t, p);
  for (size_t k = 0; k < out.size(); ++k) {
    const Triangle tr = out[k];
    if (!InTriangle(agents[q], agents[tr[0]], agents[tr[1]], agents[tr[2]]))
      continue;
    out.erase(out.begin() + static_cast<long>(k));
    for (const Triangle& s : split(tr, q)) out.push_back(s);
    return out;
  }
  throw Error("containment: point " + std::to_string(q) +
              " is outside the triangle it should split");
}

bool InsideConvexHull(const Point2& x, const std::vector<Point2>& hull_points,
                      double tol_m) {
  // with the points in ray-sweep order (a convex polygon), x is inside when
  // it is left of (or on) every edge
  const std::vector<int> order = RaySweepOrder(hull_points);
  const size_t n = order.size();
  for (size_t k = 0; k < n; ++k) {
    const Point2& a = hull_points[order[k]];
    const Point2& b = hull_points[order[(k + 1) % n]];
    const double len = (b - a).norm();
    if (len == 0) continue;
    if (Cross(a, b, x) / len < -tol_m) return false;
  }
  return true;
}

double DistanceOutside(const Point2& x,
                       const std::vector<Point2>& hull_points) {
  const std::vector<int> order = RaySweepOrder(hull_points);
  const size_t n = order.size();
  double depth = 0;
  for (size_t k = 0; k < n; ++k) {
    const Point2& a = hull_points[order[k]];
    const Point2& b = hull_points[order[(k + 1) % n]];
    const double len = (b - a).norm();
    if (len == 0) continue;
    depth = std::max(depth, -Cross(a, b, x) / len);
  }
  return depth;
}

}  // namespace pg::formation
