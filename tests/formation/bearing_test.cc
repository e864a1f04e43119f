#include "controllers/formation/bearing.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "controllers/formation/shapes.h"
#include "src/sim/error.h"

namespace pg::formation {
namespace {

Positions RandomConfig(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Positions p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

// The stacked bearings F_B(p) (eq. 3.3) of a flattened configuration.
Eigen::VectorXd StackedBearings(const Graph& g, const Eigen::VectorXd& flat) {
  Positions p(g.agents());
  for (int i = 0; i < g.agents(); ++i) p[i] = flat.segment<3>(3 * i);
  Eigen::VectorXd out(3 * g.edge_count());
  const auto b = EdgeBearings(g, p);
  for (int k = 0; k < g.edge_count(); ++k) out.segment<3>(3 * k) = b[k];
  return out;
}

TEST(Bearing, UnitVectorFromIToJAndCoincidentAgentsRefused) {
  const Eigen::Vector3d g = Bearing({1, 1, 0}, {1, 4, 4});
  EXPECT_NEAR(g.x(), 0.0, 1e-15);
  EXPECT_NEAR(g.y(), 0.6, 1e-15);
  EXPECT_NEAR(g.z(), 0.8, 1e-15);
  EXPECT_THROW(Bearing({1, 2, 3}, {1, 2, 3}), Error);
}

TEST(Bearing, ProjectionIsSymmetricIdempotentWithEigenvalues011) {
  const Eigen::Matrix3d p = Projection({0.3, -1.2, 2.0});
  EXPECT_LT((p - p.transpose()).norm(), 1e-15);
  EXPECT_LT((p * p - p).norm(), 1e-15);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p);
  EXPECT_NEAR(eig.eigenvalues()[0], 0.0, 1e-15);
  EXPECT_NEAR(eig.eigenvalues()[1], 1.0, 1e-15);
  EXPECT_NEAR(eig.eigenvalues()[2], 1.0, 1e-15);
}

// R(p) of eq. (3.12) is the Jacobian of the bearings (3.4): compare with
// central differences (h = 1e-6 m: truncation ~h^2 = 1e-12, rounding
// ~1e-16 / h = 1e-10, so 1e-8 is a safe bound on O(1) entries).
TEST(Bearing, RigidityMatrixIsTheJacobianOfTheBearings) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Graph g = Graph::Complete(5);
    const Positions p = RandomConfig(5, seed);
    const Eigen::MatrixXd r = BearingRigidityMatrix(g, p, 3);
    Eigen::VectorXd flat(15);
    for (int i = 0; i < 5; ++i) flat.segment<3>(3 * i) = p[i];
    const double h = 1e-6;
    for (int c = 0; c < 15; ++c) {
      Eigen::VectorXd up = flat, down = flat;
      up[c] += h;
      down[c] -= h;
      const Eigen::VectorXd col =
          (StackedBearings(g, up) - StackedBearings(g, down)) / (2 * h);
      EXPECT_LT((col - r.col(c)).lpNorm<Eigen::Infinity>(), 1e-8)
          << "seed " << seed << " column " << c;
    }
  }
}

// Theorem 1's null space: translations 1 (x) I_d and the scaling p.
TEST(Bearing, TranslationsAndScalingAreInTheNullSpace) {
  const Graph g = Graph::Complete(6);
  const Positions p = RandomConfig(6, 7);
  const Eigen::MatrixXd r = BearingRigidityMatrix(g, p, 3);
  Eigen::VectorXd flat(18);
  for (int i = 0; i < 6; ++i) flat.segment<3>(3 * i) = p[i];
  EXPECT_LT((r * flat).norm(), 1e-12);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(18);
    for (int i = 0; i < 6; ++i) t[3 * i + axis] = 1;
    EXPECT_LT((r * t).norm(), 1e-12);
  }
  EXPECT_TRUE(BearingRigidity(g, p, 3).rigid());
}

TEST(Bearing, TheoremOneOnTheNamedFormations) {
  struct Case {
    Formation f;
    int rank;
    bool rigid;
  };
  // ranks by hand, rank = d n - nullity: the 2D 4-cycle's null space is
  // the 3 trivial motions and the rectangle stretch (8 - 4 = 4 of 5); the
  // cube's 12 edges keep every bearing under a stretch along each axis (3
  // translations + 3 stretches, the scaling being their sum: rank 24 - 6 =
  // 18 of 20); the seed's two planar formations are 2D (pair: 4 - 3 = 1)
  const Case cases[] = {
      {SeedPair(0.5), 1, true},     {SeedTriangle(0.5), 3, true},
      {SquareCycle(0.5), 4, false}, {SquareWithDiagonal(0.5), 5, true},
      {Tetrahedron(0.5), 8, true},  {Octahedron(0.5), 14, true},
      {CubeEdges(0.5), 18, false},  {Cube(0.5), 20, true}};
  for (const Case& c : cases) {
    const RigidityReport r =
        BearingRigidity(c.f.graph, c.f.target, c.f.dimension);
    EXPECT_EQ(r.rank, c.rank) << c.f.name;
    EXPECT_EQ(r.rigid(), c.rigid) << c.f.name;
  }
}

TEST(Bearing, GeneratedSphereIsRigidFromTwoTo128Agents) {
  for (int n = 2; n <= 128; n += (n < 16 ? 1 : 7)) {
    const Formation f = Sphere(n, 1.0);
    const RigidityReport r = BearingRigidity(f.graph, f.target, 3);
    EXPECT_TRUE(r.rigid()) << n << " agents: rank " << r.rank << " of "
                           << r.required;
    // each agent after the first two has 3 links (sparse, not complete)
    EXPECT_LE(f.graph.edge_count(), 3 * n) << n;
  }
}

TEST(Bearing, NonRigidGraphRefusedNamingTheRanks) {
  const Formation f = SquareCycle(0.5);
  try {
    RequireBearingRigid(f.graph, f.target, 2, "formation.shape");
    FAIL() << "a 4-cycle is not bearing rigid";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("formation.shape"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rank 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("= 5"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(RequireBearingRigid(SquareWithDiagonal(0.5).graph,
                                      SquareWithDiagonal(0.5).target, 2, "x"));
}

TEST(Bearing, BadNamesAndCountsRefused) {
  EXPECT_THROW(MakeFormation("pentagon", 5, 1.0), Error);
  EXPECT_THROW(MakeFormation("cube", 6, 1.0), Error);
  EXPECT_THROW(Graph(3, {{0, 3}}), Error);
  EXPECT_THROW(Graph(3, {{0, 1}, {1, 0}}), Error);
  EXPECT_THROW(Graph(3, {{1, 1}}), Error);
  EXPECT_EQ(MakeFormation("sphere", 20, 1.0).graph.agents(), 20);
}

}  // namespace
}  // namespace pg::formation
