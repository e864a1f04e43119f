// Bearing-only formation control of single integrators (seed 002, section
// 3.2): v_i = -sum_{j in N_i} P(g_ij) g*_ij (eq. 3.6). Each agent computes
// its velocity from the bearings it measures to its neighbours alone; the
// law keeps the centroid and the scale of the formation (3.13) and is
// bounded by |v_i| <= |N_i| [m/s per unit gain] (3.10).
#ifndef CONTROLLERS_FORMATION_BEARING_LAW_H_
#define CONTROLLERS_FORMATION_BEARING_LAW_H_

#include <Eigen/Dense>
#include <vector>

#include "controllers/formation/bearing.h"
#include "controllers/formation/graph.h"

namespace pg::formation {

// What agent i knows of one neighbour j: the measured bearing g_ij and the
// desired bearing g*_ij (both unit vectors, world frame).
struct NeighbourBearing {
  Eigen::Vector3d measured;
  Eigen::Vector3d target;
};

// Eq. (3.6) for one agent, times `gain_m_s` [m/s]: the seed's law is
// gain 1. For d = 2 pass bearings with z = 0.
Eigen::Vector3d BearingVelocity(const std::vector<NeighbourBearing>& nbrs,
                                double gain_m_s = 1.0);

// The desired bearing g*_ij for each ordered neighbour pair, taken from a
// target configuration: targets[i][k] is agent i's target bearing to its
// k-th neighbour (graph.neighbours(i)[k]).
using TargetTable = std::vector<std::vector<Eigen::Vector3d>>;
TargetTable TargetBearings(const Graph& graph, const Positions& target);

// Every agent's law evaluated on the true configuration p (for the ideal
// single-integrator plant and the tests: agent i still uses only its
// neighbours' bearings).
Positions BearingVelocities(const Graph& graph, const TargetTable& targets,
                            const Positions& p, double gain_m_s = 1.0);

// Ideal single integrators p' = v under the law, classic RK4 with step dt
// [s]; `planar` zeroes the z components (d = 2).
class SingleIntegratorFormation {
 public:
  SingleIntegratorFormation(Graph graph, TargetTable targets, Positions p0,
                            double gain_m_s = 1.0, bool planar = false);
  void Step(double dt_s);
  const Positions& positions() const { return p_; }
  const Graph& graph() const { return graph_; }

 private:
  Positions Velocities(const Positions& p) const;
  Graph graph_;
  TargetTable targets_;
  Positions p_;
  double gain_;
  bool planar_;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_BEARING_LAW_H_
