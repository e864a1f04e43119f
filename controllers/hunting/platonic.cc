#include "controllers/hunting/platonic.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "src/sim/error.h"

namespace pg::hunt {
namespace {

// golden ratio
const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

std::vector<Eigen::Vector3d> Normalised(std::vector<Eigen::Vector3d> v) {
  for (auto& p : v) p.normalize();
  return v;
}

// all sign combinations of (x, y, z); zero components are not doubled
void AddSigned(std::vector<Eigen::Vector3d>& out, double x, double y,
               double z) {
  for (double sx : {1.0, -1.0}) {
    if (x == 0.0 && sx < 0) continue;
    for (double sy : {1.0, -1.0}) {
      if (y == 0.0 && sy < 0) continue;
      for (double sz : {1.0, -1.0}) {
        if (z == 0.0 && sz < 0) continue;
        out.emplace_back(sx * x, sy * y, sz * z);
      }
    }
  }
}

// minimal rotation taking unit vector `from` onto unit vector `to`
Eigen::Matrix3d RotationOnto(const Eigen::Vector3d& from,
                             const Eigen::Vector3d& to) {
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

// outward unit normal of a face through vertex 0: the plane through v0 and
// two of its neighbours that has every vertex on its inner side
Eigen::Vector3d FaceNormalAtVertex0(const std::vector<Eigen::Vector3d>& v) {
  double edge = 1e9;
  for (size_t j = 1; j < v.size(); ++j)
    edge = std::min(edge, (v[j] - v[0]).norm());
  std::vector<int> nb;
  for (size_t j = 1; j < v.size(); ++j) {
    if ((v[j] - v[0]).norm() < edge * (1.0 + 1e-9))
      nb.push_back(static_cast<int>(j));
  }
  for (size_t i = 0; i < nb.size(); ++i) {
    for (size_t k = i + 1; k < nb.size(); ++k) {
      Eigen::Vector3d n = (v[nb[i]] - v[0]).cross(v[nb[k]] - v[0]).normalized();
      if (n.dot(v[0]) < 0) n = -n;  // outward: the centre is inside
      bool support = true;
      for (const auto& p : v) support = support && n.dot(p - v[0]) < 1e-9;
      if (support) return n;
    }
  }
  throw pg::Error("FaceNormalAtVertex0: no supporting face found");
}

}  // namespace

int VertexCount(Solid s) {
  switch (s) {
    case Solid::kTetrahedron:
      return 4;
    case Solid::kOctahedron:
      return 6;
    case Solid::kCube:
      return 8;
    case Solid::kIcosahedron:
      return 12;
    case Solid::kDodecahedron:
      return 20;
  }
  return 0;
}

int EdgeCount(Solid s) {
  switch (s) {
    case Solid::kTetrahedron:
      return 6;
    case Solid::kOctahedron:
      return 12;
    case Solid::kCube:
      return 12;
    case Solid::kIcosahedron:
      return 30;
    case Solid::kDodecahedron:
      return 30;
  }
  return 0;
}

const char* SolidName(Solid s) {
  switch (s) {
    case Solid::kTetrahedron:
      return "tetrahedron";
    case Solid::kOctahedron:
      return "octahedron";
    case Solid::kCube:
      return "cube";
    case Solid::kIcosahedron:
      return "icosahedron";
    case Solid::kDodecahedron:
      return "dodecahedron";
  }
  return "?";
}

Solid SolidForCount(int hunters) {
  for (Solid s : {Solid::kTetrahedron, Solid::kOctahedron, Solid::kCube,
                  Solid::kIcosahedron, Solid::kDodecahedron}) {
    if (VertexCount(s) == hunters) return s;
  }
  throw pg::Error("SolidForCount: " + std::to_string(hunters) +
                  " hunters; a platonic solid has 4, 6, 8, 12 or 20 vertices");
}

double EdgeLength(Solid s, double l) {
  // edge / circumradius of each solid
  switch (s) {
    case Solid::kTetrahedron:
      return l * std::sqrt(8.0 / 3.0);
    case Solid::kOctahedron:
      return l * std::sqrt(2.0);
    case Solid::kCube:
      return l * 2.0 / std::sqrt(3.0);
    case Solid::kIcosahedron:
      return l / std::sin(2.0 * std::numbers::pi / 5.0);
    case Solid::kDodecahedron:
      return l * 4.0 / (std::sqrt(3.0) * (1.0 + std::sqrt(5.0)));
  }
  return 0.0;
}

std::vector<Eigen::Vector3d> UnitVertices(Solid s) {
  std::vector<Eigen::Vector3d> v;
  switch (s) {
    case Solid::kTetrahedron:
      v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
      break;
    case Solid::kOctahedron:
      v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      break;
    case Solid::kCube:
      AddSigned(v, 1, 1, 1);
      break;
    case Solid::kIcosahedron:
      AddSigned(v, 0, 1, kPhi);
      AddSigned(v, 1, kPhi, 0);
      AddSigned(v, kPhi, 0, 1);
      break;
    case Solid::kDodecahedron:
      AddSigned(v, 1, 1, 1);
      AddSigned(v, 0, 1 / kPhi, kPhi);
      AddSigned(v, 1 / kPhi, kPhi, 0);
      AddSigned(v, kPhi, 0, 1 / kPhi);
      break;
  }
  return Normalised(v);
}

Eigen::Matrix3d SolidRotation(Solid s, SolidOrientation orientation,
                              double yaw_rad) {
  const std::vector<Eigen::Vector3d> v = UnitVertices(s);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (orientation == SolidOrientation::kVertexUp) {
    r = RotationOnto(v[0], Eigen::Vector3d::UnitZ());
  } else if (orientation == SolidOrientation::kFaceDown) {
    r = RotationOnto(FaceNormalAtVertex0(v), -Eigen::Vector3d::UnitZ());
  }
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())
             .toRotationMatrix() *
         r;
}

std::vector<Eigen::Vector3d> SolidVertices(Solid s,
                                           const Eigen::Vector3d& target,
                                           double l,
                                           const Eigen::Matrix3d& rotation) {
  if (!(l > 0.0)) throw pg::Error("SolidVertices: size l must be > 0 m");
  std::vector<Eigen::Vector3d> v = UnitVertices(s);
  for (auto& p : v) p = target + l * (rotation * p);
  return v;
}

std::vector<Eigen::Vector3d> SeedTetrahedron(const Eigen::Vector3d& target,
                                             double l) {
  return {
      target + Eigen::Vector3d(l, l, l), target + Eigen::Vector3d(l, -l, -l),
      target + Eigen::Vector3d(-l, l, -l), target + Eigen::Vector3d(-l, -l, l)};
}

}  // namespace pg::hunt
