#include "controllers/hunting/platonic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "src/sim/error.h"

namespace pg::hunt {
namespace {

const Solid kAll[] = {Solid::kTetrahedron, Solid::kOctahedron, Solid::kCube,
                      Solid::kIcosahedron, Solid::kDodecahedron};

// vertex coordinates are built from a handful of flops on O(1) numbers, so
// 1e-12 m is ~1e4 ulps of headroom on a 1.5 m solid
constexpr double kTol = 1e-12;

void ExpectRegular(const std::vector<Eigen::Vector3d>& v, Solid s,
                   const Eigen::Vector3d& target, double l) {
  ASSERT_EQ(static_cast<int>(v.size()), VertexCount(s)) << SolidName(s);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : v) {
    EXPECT_NEAR((p - target).norm(), l, kTol) << SolidName(s);
    centroid += p;
  }
  centroid /= static_cast<double>(v.size());
  EXPECT_LT((centroid - target).norm(), kTol) << SolidName(s);
  // edges: the pairs at the smallest distance; all of the same length, as
  // many as the solid has, each vertex with the same valence
  double dmin = 1e9;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j)
      dmin = std::min(dmin, (v[i] - v[j]).norm());
  }
  EXPECT_NEAR(dmin, EdgeLength(s, l), kTol) << SolidName(s);
  int edges = 0;
  std::vector<int> valence(v.size(), 0);
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) {
      // the next distance of every solid is >= 1.3 edges, so 1e-9 separates
      if ((v[i] - v[j]).norm() < dmin * (1.0 + 1e-9)) {
        ++edges;
        ++valence[i];
        ++valence[j];
      }
    }
  }
  EXPECT_EQ(edges, EdgeCount(s)) << SolidName(s);
  const int expected_valence = 2 * EdgeCount(s) / VertexCount(s);
  for (int k : valence) EXPECT_EQ(k, expected_valence) << SolidName(s);
}

TEST(Platonic, EverySolidIsRegularInEveryOrientation) {
  const Eigen::Vector3d target(0.3, -1.2, 1.5);
  const double l = 0.7;
  for (Solid s : kAll) {
    for (auto o : {SolidOrientation::kCanonical, SolidOrientation::kVertexUp,
                   SolidOrientation::kFaceDown}) {
      ExpectRegular(SolidVertices(s, target, l, SolidRotation(s, o, 0.4)), s,
                    target, l);
    }
  }
}

TEST(Platonic, OrientationOptions) {
  const Eigen::Vector3d t(0, 0, 2);
  for (Solid s : kAll) {
    // vertex up: vertex 0 straight above the target
    const auto up =
        SolidVertices(s, t, 1.0, SolidRotation(s, SolidOrientation::kVertexUp));
    EXPECT_LT((up[0] - (t + Eigen::Vector3d::UnitZ())).norm(), kTol)
        << SolidName(s);
    // face down: the lowest vertices share one height and form a face
    // (3, 4 or 5 of them, by the solid's face size)
    const auto fd =
        SolidVertices(s, t, 1.0, SolidRotation(s, SolidOrientation::kFaceDown));
    double zmin = 1e9;
    for (const auto& p : fd) zmin = std::min(zmin, p.z());
    int low = 0;
    for (const auto& p : fd) low += p.z() < zmin + 1e-9;
    const int face = s == Solid::kCube ? 4 : s == Solid::kDodecahedron ? 5 : 3;
    EXPECT_EQ(low, face) << SolidName(s);
  }
}

TEST(Platonic, SeedTetrahedronIsTheCanonicalOneScaled) {
  const Eigen::Vector3d t(1, 2, 3);
  const double l = 0.5;
  const auto seed = SeedTetrahedron(t, l);
  const auto ours = SolidVertices(Solid::kTetrahedron, t, std::sqrt(3.0) * l);
  ASSERT_EQ(seed.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_LT((seed[i] - ours[i]).norm(), kTol);
  EXPECT_NEAR((seed[0] - seed[1]).norm(), 2.0 * std::sqrt(2.0) * l, kTol);
}

TEST(Platonic, CountsAndErrors) {
  EXPECT_EQ(SolidForCount(4), Solid::kTetrahedron);
  EXPECT_EQ(SolidForCount(6), Solid::kOctahedron);
  EXPECT_EQ(SolidForCount(8), Solid::kCube);
  EXPECT_EQ(SolidForCount(12), Solid::kIcosahedron);
  EXPECT_EQ(SolidForCount(20), Solid::kDodecahedron);
  EXPECT_THROW(SolidForCount(5), pg::Error);
  EXPECT_THROW(SolidVertices(Solid::kCube, Eigen::Vector3d::Zero(), 0.0),
               pg::Error);
}

}  // namespace
}  // namespace pg::hunt
