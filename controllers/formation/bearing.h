// Bearings and bearing rigidity (seed 002, section 3.1; Zhao and Zelazo,
// "Bearing rigidity and almost global bearing-only formation
// stabilization", IEEE TAC 2016, the thesis' reference [11]).
// Positions are world frame [m]; d is the dimension the agents move in
// (2: a plane at one altitude, 3: space). For d = 2 only x and y are used.
#ifndef CONTROLLERS_FORMATION_BEARING_H_
#define CONTROLLERS_FORMATION_BEARING_H_

#include <Eigen/Dense>
#include <vector>

#include "controllers/formation/graph.h"

namespace pg::formation {

using Positions = std::vector<Eigen::Vector3d>;

// g_ij = (p_j - p_i) / |p_j - p_i| (eq. 3.1). Throws pg::Error when the two
// agents coincide (closer than 1e-12 m).
Eigen::Vector3d Bearing(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j);

// P_x = I - x x^T / |x|^2 (eq. 3.2): projects onto the complement of x.
Eigen::Matrix3d Projection(const Eigen::Vector3d& x);

// The bearing g_ij of every edge (i, j) of `graph` in configuration p, in
// edge order.
std::vector<Eigen::Vector3d> EdgeBearings(const Graph& graph,
                                          const Positions& p);

// R(p) = diag(P_gk / |e_k|) (H (x) I_d) (eq. 3.12), dm x dn.
Eigen::MatrixXd BearingRigidityMatrix(const Graph& graph, const Positions& p,
                                      int d);

struct RigidityReport {
  int rank = 0;
  int required = 0;  // d n - d - 1 (Theorem 1)
  bool rigid() const { return rank == required; }
};

// Rank of R(p): the eigenvalues of R^T R above 1e-9 of the largest.
RigidityReport BearingRigidity(const Graph& graph, const Positions& p, int d);

// Throws pg::Error when `graph` at `p` is not infinitesimally bearing rigid
// in R^d, naming the rank found and the rank needed, so that the user knows
// the target formation is ambiguous (Fig. 3.1) and adds edges.
void RequireBearingRigid(const Graph& graph, const Positions& p, int d,
                         const char* what);

// e_F = 1/2 sum_k |g_k - g*_k|^2 over the edges (the seed's error function).
double BearingError(const Graph& graph, const Positions& p,
                    const std::vector<Eigen::Vector3d>& target_bearings);

// Centroid [m] and scale sqrt(sum |p_i - centroid|^2 / n) [m].
Eigen::Vector3d Centroid(const Positions& p);
double Scale(const Positions& p);

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_BEARING_H_
