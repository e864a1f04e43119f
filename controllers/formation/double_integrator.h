// Bearing-only formation tracking of double integrators in the plane (seed
// 002, section 5.1): p' = v, v' = u, on a leader-first-follower graph; the
// leader moves at constant velocity and each follower applies law (5.6),
//   u_i = -k_p sum_j P(g_ij) g*_ij + k_v sum_j g'_ij,
// with the bearing rates (5.4) g'_ij = P(g_ij) (v_j - v_i) / |e_ij|. The
// first follower has one real neighbour (the leader) and a virtual one: the
// tangent point of a disk of radius r_hat about the leader (Fig. 5.2), at
// bearing g_bar = Rot(alpha) g_21 with sin alpha = r_hat / d_21, so that
// fixing g*_21 and g_bar*_21 fixes d_21 = r_hat / sin alpha* (eq. 5.5).
// Positions [m], velocities [m/s], world frame x-y.
#ifndef CONTROLLERS_FORMATION_DOUBLE_INTEGRATOR_H_
#define CONTROLLERS_FORMATION_DOUBLE_INTEGRATOR_H_

#include <Eigen/Dense>
#include <vector>

#include "controllers/formation/graph.h"

namespace pg::formation {

using Vec2 = Eigen::Vector2d;

struct NeighbourBearingRate {
  Vec2 g;       // measured bearing (unit)
  Vec2 g_rate;  // its time derivative [1/s]
  Vec2 target;  // g* (unit)
};

struct DoubleIntegratorGains {
  // the seed gives none; ours (tests/formation/double_integrator_test.cc)
  double kp_m_s2 = 1.0;  // k_p [m/s^2]
  double kv_m_s = 2.0;   // k_v [m/s]
};

// Law (5.6) for one agent [m/s^2].
Vec2 BearingAcceleration(const std::vector<NeighbourBearingRate>& nbrs,
                         const DoubleIntegratorGains& gains);

// The bearing from a follower at p (velocity v) to the tangent point of the
// disk of radius r about the leader at q (velocity w), rotated
// counter-clockwise from the bearing to the leader, and its rate.
// Throws pg::Error when the follower is inside the disk.
NeighbourBearingRate VirtualNeighbour(const Vec2& p, const Vec2& v,
                                      const Vec2& q, const Vec2& w, double r,
                                      const Vec2& target);

// The tangent bearing the first follower should see at distance d_m along
// g*_21 (alpha* = asin(r / d)).
Vec2 VirtualTarget(const Vec2& g21_target, double r_m, double d_m);

// Ideal double integrators under law (5.6); agent 0 is the leader (constant
// velocity), agent 1 the first follower with the virtual disk. RK4.
class DoubleIntegratorFormation {
 public:
  // `target`: the target shape (its bearings are g*), d_21 its distance
  // between agents 1 and 0; `disk_m` <= 0 leaves the virtual neighbour out.
  DoubleIntegratorFormation(Graph graph, const std::vector<Vec2>& target,
                            std::vector<Vec2> p0, const Vec2& leader_velocity,
                            DoubleIntegratorGains gains, double disk_m);
  void Step(double dt_s);
  const std::vector<Vec2>& positions() const { return p_; }
  const std::vector<Vec2>& velocities() const { return v_; }

  // Every agent's acceleration at (p, v): each from its neighbours only.
  std::vector<Vec2> Accelerations(const std::vector<Vec2>& p,
                                  const std::vector<Vec2>& v) const;

 private:
  Graph graph_;
  std::vector<std::vector<Vec2>> targets_;  // per agent, per neighbour
  Vec2 virtual_target_;
  std::vector<Vec2> p_, v_;
  DoubleIntegratorGains gains_;
  double disk_;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_DOUBLE_INTEGRATOR_H_
