#include "controllers/formation/bearing_law.h"

#include <gtest/gtest.h>

#include <random>

#include "controllers/formation/shapes.h"

namespace pg::formation {
namespace {

Positions RandomStart(int n, unsigned seed, bool planar) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Positions p(n);
  for (auto& x : p) x = {u(rng), u(rng), planar ? 1.0 : u(rng)};
  return p;
}

SingleIntegratorFormation Make(const Formation& f, const Positions& p0) {
  return SingleIntegratorFormation(f.graph, TargetBearings(f.graph, f.target),
                                   p0, 1.0, f.dimension == 2);
}

// The shape p reached, as p_i = c + s (target_i - c*): the largest
// deviation [m] from the best such fit with the run's own centroid and
// scale (which the law keeps, so the fit has no free parameter).
double ShapeError(const Positions& p, const Formation& f) {
  const Eigen::Vector3d c = Centroid(p), ct = Centroid(f.target);
  const double s = Scale(p) / Scale(f.target);
  double worst = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, (p[i] - c - s * (f.target[i] - ct)).norm());
  }
  return worst;
}

// Eq. (3.10): |v_i| <= |N_i| at any configuration (P has norm 1).
TEST(BearingLaw, VelocityBoundedByNeighbourCount) {
  const Formation f = Sphere(20, 1.0);
  const TargetTable t = TargetBearings(f.graph, f.target);
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const Positions v =
        BearingVelocities(f.graph, t, RandomStart(20, seed, false));
    for (int i = 0; i < 20; ++i) {
      EXPECT_LE(v[i].norm(),
                static_cast<double>(f.graph.neighbours(i).size()) + 1e-12);
    }
  }
}

// The one-agent law against eq. (3.6) written out: -(I - g g^T) g*.
TEST(BearingLaw, OneAgentMatchesTheProjectionForm) {
  const Eigen::Vector3d g = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Vector3d gs(0, 1, 0);
  const Eigen::Vector3d v = BearingVelocity({{g, gs}});
  EXPECT_LT((v + Projection(g) * gs).norm(), 1e-15);
  EXPECT_NEAR(v.dot(g), 0.0, 1e-15);  // perpendicular to the bearing
}

// From random starts, every rigid formation reaches its target shape with
// the start's centroid and scale (3.13); the centroid holds to rounding at
// every step (the agents' velocities cancel pairwise), the scale to RK4's
// error (v is perpendicular to p - c, so only the step's curvature moves
// it: dt = 0.01 s over 40 s gives ~1e-9 m here).
TEST(BearingLaw,
     RigidFormationsConvergeFromRandomStartsKeepingCentroidAndScale) {
  const Formation shapes[] = {SeedPair(0.5),           SeedTriangle(0.5),
                              SquareWithDiagonal(0.5), Tetrahedron(0.5),
                              Octahedron(0.5),         Cube(0.5),
                              Sphere(24, 1.0)};
  int runs = 0, converged = 0;
  for (const Formation& f : shapes) {
    for (unsigned seed = 1; seed <= 12; ++seed) {
      const Positions p0 =
          RandomStart(f.graph.agents(), seed, f.dimension == 2);
      SingleIntegratorFormation sim = Make(f, p0);
      const Eigen::Vector3d c0 = Centroid(p0);
      const double s0 = Scale(p0);
      for (int k = 0; k < 4000; ++k) sim.Step(0.01);
      const Positions& p = sim.positions();
      EXPECT_LT((Centroid(p) - c0).norm(), 1e-12) << f.name << " " << seed;
      EXPECT_NEAR(Scale(p), s0, 1e-7) << f.name << " " << seed;
      const double err =
          BearingError(f.graph, p, EdgeBearings(f.graph, f.target));
      ++runs;
      if (err < 1e-6 && ShapeError(p, f) < 1e-2) {
        ++converged;
      } else {
        ADD_FAILURE() << f.name << " seed " << seed << ": e_F " << err
                      << ", shape error " << ShapeError(p, f) << " m";
      }
    }
  }
  // almost-global stability (Zhao and Zelazo 2016): every run converges;
  // "converged" is e_F < 1e-6 (bearings within ~1e-3 rad) and the shape
  // within 1 cm of the target's at the start's centroid and scale: the
  // 24-agent sphere, slowest, is at e_F ~1e-8 after 40 s
  EXPECT_EQ(converged, runs);
}

// Fig. 3.1: a 4-cycle's bearings hold for any rectangle, so two starts end
// in two shapes; with the diagonal (Fig. 3.2) both end in the square.
TEST(BearingLaw, FourCycleIsAmbiguousAndTheDiagonalRemovesIt) {
  const Positions wide = {
      {0, 0, 1}, {2.2, 0.3, 1}, {2.0, 0.8, 1}, {-0.1, 0.9, 1}};
  const Positions tall = {
      {0, 0, 1}, {0.7, -0.2, 1}, {0.9, 2.0, 1}, {0.2, 2.1, 1}};
  auto aspect = [](const Positions& p) {
    return (p[1] - p[0]).norm() / (p[3] - p[0]).norm();
  };
  double cycle_aspect[2], square_aspect[2];
  const Positions* starts[2] = {&wide, &tall};
  for (int k = 0; k < 2; ++k) {
    for (const Formation& f : {SquareCycle(0.5), SquareWithDiagonal(0.5)}) {
      SingleIntegratorFormation sim = Make(f, *starts[k]);
      for (int s = 0; s < 4000; ++s) sim.Step(0.01);
      EXPECT_LT(BearingError(f.graph, sim.positions(),
                             EdgeBearings(f.graph, f.target)),
                1e-10)
          << f.name;
      (f.name == "square" ? square_aspect : cycle_aspect)[k] =
          aspect(sim.positions());
    }
  }
  EXPECT_NEAR(square_aspect[0], 1.0, 1e-5);
  EXPECT_NEAR(square_aspect[1], 1.0, 1e-5);
  // the cycle keeps each start's proportions: two different rectangles
  EXPECT_GT(cycle_aspect[0], 1.5);
  EXPECT_LT(cycle_aspect[1], 0.6);
}

}  // namespace
}  // namespace pg::formation
