// Target formations for the bearing law: the seed's two (Fig. 3.4a: two
// agents with g*_12 = [0, 1, 0]; Fig. 3.4b: the triangle with g*_12 =
// [1/2, sqrt3/2, 0], g*_23 = [1/2, -sqrt3/2, 0], g*_13 = [1, 0, 0]), the
// square of Figs. 3.1-3.2 (a 4-cycle: not rigid; with the diagonal 2-4:
// rigid), 3D solids and a generated rigid formation of any size.
// Positions world frame [m], centred on the origin, `size_m` the distance of
// the farthest agent from the centroid (the pair: half its separation).
#ifndef CONTROLLERS_FORMATION_SHAPES_H_
#define CONTROLLERS_FORMATION_SHAPES_H_

#include <string>

#include "controllers/formation/bearing.h"
#include "controllers/formation/graph.h"

namespace pg::formation {

struct Formation {
  std::string name;
  Graph graph;
  Positions target;
  int dimension = 3;  // 2: planar (fly at one altitude)
};

Formation SeedPair(double size_m);
Formation SeedTriangle(double size_m);
// Fig. 3.1: the square with the cycle 1-2-3-4 only (not rigid).
Formation SquareCycle(double size_m);
// Fig. 3.2: the square with the diagonal 2-4 added (rigid).
Formation SquareWithDiagonal(double size_m);
Formation Tetrahedron(double size_m);  // complete graph = its edges
Formation Octahedron(double size_m);   // its 12 edges
// The cube's 12 edges alone are not rigid (stretching along an axis keeps
// every bearing); one diagonal per face (18 edges) makes it rigid.
Formation CubeEdges(double size_m);
Formation Cube(double size_m);
// n agents (2..256) on a Fibonacci sphere; agent k >= 2 linked to its
// `links` (>= 2) nearest earlier agents: a bearing vertex addition at every
// step, so the framework is infinitesimally bearing rigid.
Formation Sphere(int n, double size_m, int links = 3);

// By name: pair, triangle, square_cycle, square, tetrahedron, octahedron,
// cube_edges, cube, sphere (n agents; the others have their own count, and
// n <= 0 takes it). Throws pg::Error naming the key and
// the value for an unknown name or a count that does not fit the shape.
Formation MakeFormation(const std::string& name, int n, double size_m,
                        const char* key = "formation.shape");

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_SHAPES_H_
