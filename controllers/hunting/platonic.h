// Encirclement geometry: the vertices of a platonic solid around the target.
// Seed 000 uses the tetrahedron V = t + (+-l, +-l, +-l) (even number of minus
// signs); here every platonic solid is offered so that 4, 6, 8, 12 or 20
// hunters can encircle.
//
// Convention: l is the circumradius, i.e. every vertex lies at distance l
// [m] from the target. (The seed's l is the half edge of the enclosing cube,
// a circumradius of sqrt(3) l; SeedTetrahedron reproduces it literally.)
// Positions are world frame (x, y horizontal, z up) [m].
#ifndef CONTROLLERS_HUNTING_PLATONIC_H_
#define CONTROLLERS_HUNTING_PLATONIC_H_

#include <Eigen/Dense>
#include <vector>

namespace pg::hunt {

enum class Solid {
  kTetrahedron,
  kOctahedron,
  kCube,
  kIcosahedron,
  kDodecahedron
};

// How the solid sits around the target before the extra yaw is applied.
enum class SolidOrientation {
  kCanonical,  // the coordinates below (the seed's tetrahedron axes)
  kVertexUp,   // vertex 0 straight above the target
  kFaceDown,   // one face horizontal below the target (flat bottom layer)
};

int VertexCount(Solid s);
int EdgeCount(Solid s);
const char* SolidName(Solid s);
// The solid with `hunters` vertices; throws pg::Error for counts other than
// 4, 6, 8, 12, 20.
Solid SolidForCount(int hunters);
// Edge length of the solid with circumradius l [m].
double EdgeLength(Solid s, double l);

// Unit-circumradius vertices in the canonical orientation. Tetrahedron in
// the seed's order: (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1), over sqrt 3.
std::vector<Eigen::Vector3d> UnitVertices(Solid s);

// Rotation that applies `orientation` then a yaw [rad] about world z.
Eigen::Matrix3d SolidRotation(Solid s, SolidOrientation orientation,
                              double yaw_rad = 0.0);

// Vertices at circumradius l [m] around `target`, rotated by `rotation`
// (about the target). Throws pg::Error for l <= 0.
std::vector<Eigen::Vector3d> SolidVertices(
    Solid s, const Eigen::Vector3d& target, double l,
    const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

// The seed's four vertices verbatim: t + (+-l, +-l, +-l) (circumradius
// sqrt(3) l).
std::vector<Eigen::Vector3d> SeedTetrahedron(const Eigen::Vector3d& target,
                                             double l);

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_PLATONIC_H_
