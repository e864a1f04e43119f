// Our downwash-aware improvement on seed 000's open problems ("encirclement
// is not simultaneous", "trajectories cross -> downwash"):
//  1. every hunter flies its design-#1 arc (the continuous curve the
//     waypoints sample) under one minimum-jerk time law whose duration is
//     the slowest hunter's minimum, so all hunters reach their vertices at
//     the same time T, at rest;
//  2. the timed arcs are checked for downwash: hunter j inside the column
//     below hunter i (horizontal distance < radius, 0 < z_i - z_j < depth);
//  3. the assignment is repaired by pairwise vertex swaps that reduce the
//     downwash exposure while the seed's angle cost grows by at most a
//     bound.
// World frame, metres, seconds.
#ifndef CONTROLLERS_HUNTING_SIMULTANEOUS_H_
#define CONTROLLERS_HUNTING_SIMULTANEOUS_H_

#include <Eigen/Dense>
#include <vector>

#include "controllers/hunting/plane.h"
#include "controllers/hunting/spline.h"

namespace pg::hunt {

// minimum-jerk law s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on [0, 1]
double MinJerk(double tau);
double MinJerkDot(double tau);
double MinJerkDdot(double tau);
constexpr double kMinJerkPeakRate = 1.875;  // max ds/dtau
constexpr double kMinJerkPeakAccel =
    5.773502691896258;  // max |d2s/dtau2| = 10/sqrt(3)

// The design-#1 arc from agent to vertex, P(sigma) = target + (r_a + sigma
// (r_v - r_a)) R(sigma theta) a_hat, sigma in [0, 1], run on the time law
// sigma(t) = MinJerk((t - t0) / duration).
class TimedArc {
 public:
  TimedArc(const Eigen::Vector3d& agent, const Eigen::Vector3d& vertex,
           const Eigen::Vector3d& target, double duration, double t0 = 0.0);

  // position, velocity, acceleration at time t (held at the ends)
  Reference At(double t) const;
  // `count` positions at t + dt, t + 2 dt, ... (waypoints for the spline)
  std::vector<Eigen::Vector3d> Sample(double t, double dt, int count) const;
  double arrival_time() const { return t0_ + duration_; }
  double duration() const { return duration_; }
  // bounds of |dP/dsigma| [m] and |d2P/dsigma2| [m] over sigma in [0, 1]
  double max_rate() const { return max_d1_; }
  double max_curv() const { return max_d2_; }

 private:
  void Derivs(double sigma, Eigen::Vector3d& p, Eigen::Vector3d& d1,
              Eigen::Vector3d& d2) const;

  Eigen::Vector3d target_;
  AgentVertexPlane plane_;
  double duration_, t0_;
  double max_d1_ = 0.0, max_d2_ = 0.0;
};

// Shortest duration [s] for which the arc of agent -> vertex under the
// minimum-jerk law keeps |v| <= v_max [m/s] and |a| <= a_max [m/s^2]
// (bounds from max |P'| and |P''|, so conservative).
double MinArcDuration(const Eigen::Vector3d& agent,
                      const Eigen::Vector3d& vertex,
                      const Eigen::Vector3d& target, double v_max,
                      double a_max);

struct DownwashZone {
  double radius = 0.25;  // horizontal radius of the column [m]
  double depth = 1.0;    // how far below the upper drone it reaches [m]
};

struct DownwashReport {
  double exposure_s =
      0.0;        // sum over ordered pairs of time spent in the column [s]
  int pairs = 0;  // ordered pairs (upper, lower) ever in conflict
  double min_horizontal =
      1e9;  // smallest horizontal distance while stacked [m]
};

// Samples the timed arcs every dt [s] from 0 to the latest arrival.
DownwashReport CheckDownwash(const std::vector<TimedArc>& arcs,
                             const DownwashZone& zone, double dt = 0.01);

struct SimultaneousParams {
  double v_max = 0.5;  // [m/s]
  double a_max = 1.0;  // [m/s^2]
  DownwashZone zone;
  double check_dt = 0.01;  // [s]
  // largest growth of the total angle cost (sum of -cos) a repair may cost
  double max_cost_increase = 0.5;
  int max_swaps = 20;
};

struct SimultaneousPlan {
  std::vector<int> vertex_of_hunter;
  std::vector<TimedArc> arcs;
  double arrival_time = 0.0;  // common T [s]
  double angle_cost = 0.0;    // seed's cost of the final assignment
  double hungarian_cost = 0.0;
  DownwashReport hungarian_downwash;  // with the Hungarian assignment
  DownwashReport downwash;            // with the final one
  int swaps = 0;
};

// Hungarian assignment on the seed's cost, one common arrival time, then
// the downwash repair. Throws pg::Error for mismatched sizes.
SimultaneousPlan PlanSimultaneous(const std::vector<Eigen::Vector3d>& hunters,
                                  const std::vector<Eigen::Vector3d>& vertices,
                                  const Eigen::Vector3d& target,
                                  const SimultaneousParams& params = {});

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_SIMULTANEOUS_H_
