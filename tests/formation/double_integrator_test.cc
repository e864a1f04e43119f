#include "controllers/formation/double_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "controllers/formation/henneberg.h"
#include "src/sim/error.h"

namespace pg::formation {
namespace {

std::vector<int> OutDegrees(const Graph& g) {
  std::vector<int> d;
  for (int i = 0; i < g.agents(); ++i)
    d.push_back(static_cast<int>(g.neighbours(i).size()));
  return d;
}

// Fig. 5.1 (0-indexed): edges 1->0, 2->0, 3->1, 3->0, 2->3.
TEST(Henneberg, SeedSquareHasTheFigureEdges) {
  const Graph g = HennebergGraph(SeedSquareSteps());
  EXPECT_EQ(g.agents(), 4);
  EXPECT_TRUE(g.directed());
  EXPECT_EQ(g.Describe(), "1->0 2->0 3->1 3->0 2->3");
  EXPECT_EQ(OutDegrees(g), (std::vector<int>{0, 1, 2, 2}));
}

// Random sequences of additions and splits keep the leader-first-follower
// degrees: leader 0, first follower 1, every other vertex 2.
TEST(Henneberg, RandomConstructionsKeepTheStatedDegrees) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<HennebergStep> steps;
    int n = 2;
    for (int s = 0; s < 12; ++s) {
      std::uniform_int_distribution<int> pick(0, n - 1);
      HennebergStep st;
      if (n >= 3 && rng() % 2) {
        st.kind = HennebergStep::Kind::kEdgeSplit;
        st.a = 2 + static_cast<int>(rng() % (n - 2));  // has two neighbours
        const Graph now = HennebergGraph(steps);
        st.b = now.neighbours(st.a)[rng() % 2];
        do st.c = pick(rng);
        while (st.c == st.b || st.c == st.a);
      } else {
        st.a = pick(rng);
        do st.b = pick(rng);
        while (st.b == st.a);
      }
      steps.push_back(st);
      ++n;
    }
    const std::vector<int> d = OutDegrees(HennebergGraph(steps));
    EXPECT_EQ(d[0], 0);
    EXPECT_EQ(d[1], 1);
    for (size_t i = 2; i < d.size(); ++i) EXPECT_EQ(d[i], 2) << trial;
  }
  EXPECT_THROW(HennebergGraph({{HennebergStep::Kind::kEdgeSplit, 1, 0, 0}}),
               Error);
  EXPECT_THROW(HennebergGraph({{HennebergStep::Kind::kVertexAddition, 0, 5}}),
               Error);
}

// The virtual neighbour's bearing rate against a central difference along
// straight-line motion (h = 1e-6 s: truncation ~1e-12, rounding ~1e-10).
TEST(DoubleIntegrator, VirtualNeighbourRateIsTheDerivative) {
  const Vec2 p(0.1, -0.2), v(0.3, 0.1), q(0.9, 0.3), w(-0.1, 0.2);
  const double r = 0.3, h = 1e-6;
  const auto n = VirtualNeighbour(p, v, q, w, r, Vec2(1, 0));
  const auto up = VirtualNeighbour(p + h * v, v, q + h * w, w, r, Vec2(1, 0));
  const auto dn = VirtualNeighbour(p - h * v, v, q - h * w, w, r, Vec2(1, 0));
  EXPECT_LT(((up.g - dn.g) / (2 * h) - n.g_rate).norm(), 1e-8);
  // the tangent: perpendicular to the radius at the tangent point
  const double d = (q - p).norm();
  const double along = std::sqrt(d * d - r * r);
  const Vec2 tangent_point = p + along * n.g;
  EXPECT_NEAR((tangent_point - q).norm(), r, 1e-12);
  EXPECT_THROW(VirtualNeighbour(p, v, p + Vec2(0.1, 0), w, r, Vec2(1, 0)),
               Error);
}

// The seed's square (g*_21 = [1, 0], d_21 = 0.8 m), leader at constant
// velocity, from perturbed starts: bearings reach their targets, d_21 the
// disk's 0.8 m (eq. 5.5) and every follower the leader's velocity. The
// seed gives no gains; k_p = 1 m/s^2, k_v = 2 m/s are ours (k_v = 1
// oscillates longer: d_21 within 1e-3 m after 120 s instead of 60 s). The
// distance converges slowest: the tangent bearing moves little with d_21
// (d alpha / d d = -r / (d^2 cos alpha) = -0.5 rad/m here).
struct SquareRun {
  double bearing_error, d21, speed_error;
};

SquareRun FlySquare(unsigned seed, double disk_m, double t_s) {
  const std::vector<Vec2> target = {{0.8, 0}, {0, 0}, {0, 0.8}, {0.8, 0.8}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<Vec2> p0 = target;
  for (auto& x : p0) x += Vec2(u(rng), u(rng));
  const Vec2 leader_v(0.1, 0.05);
  const Graph g = HennebergGraph(SeedSquareSteps());
  DoubleIntegratorFormation f(g, target, p0, leader_v, {1.0, 2.0}, disk_m);
  for (int k = 0; k < static_cast<int>(t_s / 0.005); ++k) f.Step(0.005);
  SquareRun r{0, (f.positions()[0] - f.positions()[1]).norm(), 0};
  for (int i = 0; i < 4; ++i) {
    for (int j : g.neighbours(i)) {
      const Vec2 now = (f.positions()[j] - f.positions()[i]).normalized();
      const Vec2 want = (target[j] - target[i]).normalized();
      r.bearing_error = std::max(r.bearing_error, (now - want).norm());
    }
    r.speed_error =
        std::max(r.speed_error, (f.velocities()[i] - leader_v).norm());
  }
  return r;
}

TEST(DoubleIntegrator, SeedSquareConvergesWithTheVirtualDisk) {
  // r_hat = 0.3 m fixes d_21 = 0.8 m (alpha* = asin 0.375)
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const SquareRun r = FlySquare(seed, 0.3, 120.0);
    EXPECT_LT(r.bearing_error, 1e-4) << seed;
    EXPECT_NEAR(r.d21, 0.8, 1e-4) << seed;
    EXPECT_LT(r.speed_error, 1e-4) << seed;
  }
}

// Without the disk the first follower may slide along its edge: the
// bearings still converge but d_21 ends wherever the start put it.
TEST(DoubleIntegrator, WithoutTheDiskTheScaleIsFree) {
  double lo = 1e9, hi = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const SquareRun r = FlySquare(seed, 0.0, 120.0);
    EXPECT_LT(r.bearing_error, 1e-3) << seed;
    lo = std::min(lo, r.d21);
    hi = std::max(hi, r.d21);
  }
  EXPECT_GT(hi - lo, 0.05);
}

}  // namespace
}  // namespace pg::formation
