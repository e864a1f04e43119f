#include "controllers/formation/shapes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "controllers/hunting/platonic.h"
#include "src/sim/error.h"

namespace pg::formation {
namespace {

// Centres p on the origin and scales its farthest agent to size_m.
Positions Normalised(Positions p, double size_m) {
  if (!(size_m > 0)) {
    throw Error("formation: size must be > 0 m, got " + std::to_string(size_m));
  }
  const Eigen::Vector3d c = Centroid(p);
  double far = 0;
  for (auto& x : p) {
    x -= c;
    far = std::max(far, x.norm());
  }
  for (auto& x : p) x *= size_m / far;
  return p;
}

// Edges between the pairs of `v` at the smallest distance (a solid's edges).
std::vector<Edge> ShortestPairs(const Positions& v) {
  double dmin = 1e300;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j)
      dmin = std::min(dmin, (v[i] - v[j]).norm());
  }
  std::vector<Edge> edges;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) {
      if ((v[i] - v[j]).norm() < dmin * (1 + 1e-9))
        edges.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  return edges;
}

Positions Square() {
  // the seed's numbering 1..4 counter-clockwise, here 0..3
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
}

Formation Solid(const char* name, hunt::Solid s, double size_m) {
  Positions v = hunt::UnitVertices(s);
  std::vector<Edge> edges = ShortestPairs(v);
  const int n = static_cast<int>(v.size());
  return {name, Graph(n, std::move(edges)), Normalised(std::move(v), size_m),
          3};
}

}  // namespace

Formation SeedPair(double size_m) {
  return {"pair", Graph(2, {{0, 1}}),
          Normalised({{0, 0, 0}, {0, 1, 0}}, size_m), 2};
}

Formation SeedTriangle(double size_m) {
  const double h = std::sqrt(3.0) / 2.0;
  return {"triangle", Graph::Complete(3),
          Normalised({{0, 0, 0}, {0.5, h, 0}, {1, 0, 0}}, size_m), 2};
}

Formation SquareCycle(double size_m) {
  return {"square_cycle", Graph::Cycle(4), Normalised(Square(), size_m), 2};
}

Formation SquareWithDiagonal(double size_m) {
  return {"square", Graph(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 3}}),
          Normalised(Square(), size_m), 2};
}

Formation Tetrahedron(double size_m) {
  return Solid("tetrahedron", hunt::Solid::kTetrahedron, size_m);
}

Formation Octahedron(double size_m) {
  return Solid("octahedron", hunt::Solid::kOctahedron, size_m);
}

Formation CubeEdges(double size_m) {
  return Solid("cube_edges", hunt::Solid::kCube, size_m);
}

Formation Cube(double size_m) {
  Formation f = CubeEdges(size_m);
  std::vector<Edge> edges = f.graph.edges();
  const Positions& v = f.target;
  const double edge = (v[edges[0].i] - v[edges[0].j]).norm();
  // one diagonal per face: the first pair at sqrt2 edge whose midpoint (the
  // face centre) no diagonal taken so far has
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      const double dist = (v[i] - v[j]).norm();
      if (std::abs(dist - std::sqrt(2.0) * edge) > 1e-9 * edge) continue;
      // the face of this diagonal: its midpoint; keep one diagonal a face
      const Eigen::Vector3d mid = 0.5 * (v[i] + v[j]);
      bool taken = false;
      for (const Edge& e : edges) {
        if ((0.5 * (v[e.i] + v[e.j]) - mid).norm() < 1e-9 * edge) taken = true;
      }
      if (!taken) edges.push_back({i, j});
    }
  }
  f.name = "cube";
  f.graph = Graph(8, std::move(edges));
  return f;
}

Formation Sphere(int n, double size_m, int links) {
  if (n < 2 || n > 256) {
    throw Error("formation: sphere needs 2..256 agents, got " +
                std::to_string(n));
  }
  if (links < 2) throw Error("formation: sphere needs links >= 2");
  Positions p(n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    p[k] = {r * std::cos(golden * k), r * std::sin(golden * k), z};
  }
  std::vector<Edge> edges;
  for (int k = 1; k < n; ++k) {
    std::vector<int> earlier(k);
    std::iota(earlier.begin(), earlier.end(), 0);
    std::stable_sort(earlier.begin(), earlier.end(), [&](int a, int b) {
      return (p[a] - p[k]).norm() < (p[b] - p[k]).norm();
    });
    const int count = std::min(k, links);
    for (int c = 0; c < count; ++c) edges.push_back({earlier[c], k});
  }
  return {"sphere", Graph(n, std::move(edges)),
          Normalised(std::move(p), size_m), 3};
}

Formation MakeFormation(const std::string& name, int n, double size_m,
                        const char* key) {
  auto fixed = [&](int count, Formation f) {
    if (n > 0 && n != count) {
      throw Error(std::string(key) + " = \"" + name + "\" has " +
                  std::to_string(count) + " agents, but " + std::to_string(n) +
                  " were asked for");
    }
    return f;
  };
  if (name == "pair") return fixed(2, SeedPair(size_m));
  if (name == "triangle") return fixed(3, SeedTriangle(size_m));
  if (name == "square_cycle") return fixed(4, SquareCycle(size_m));
  if (name == "square") return fixed(4, SquareWithDiagonal(size_m));
  if (name == "tetrahedron") return fixed(4, Tetrahedron(size_m));
  if (name == "octahedron") return fixed(6, Octahedron(size_m));
  if (name == "cube_edges") return fixed(8, CubeEdges(size_m));
  if (name == "cube") return fixed(8, Cube(size_m));
  if (name == "sphere") return Sphere(n, size_m);
  throw Error(std::string(key) + ": unknown formation \"" + name +
              "\" (pair, triangle, square_cycle, square, tetrahedron, "
              "octahedron, cube_edges, cube, sphere)");
}

}  // namespace pg::formation
