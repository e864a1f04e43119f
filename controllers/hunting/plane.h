// Geometry of one (agent, vertex) pair seen from the target, shared by the
// offline waypoints (design #1) and the online look-ahead (design #2) of
// seed 000. Vectors are world-frame positions relative to the target [m].
#ifndef CONTROLLERS_HUNTING_PLANE_H_
#define CONTROLLERS_HUNTING_PLANE_H_

#include <Eigen/Dense>

namespace pg::hunt {

// The plane spanned by the agent vector a and the vertex vector v (both
// relative to the target): rotating a about `axis` by `theta` turns it
// onto v's direction.
struct AgentVertexPlane {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit normal a x v
  double theta = 0.0;     // angle from a to v [rad], in [0, pi]
  double r_agent = 0.0;   // |a| [m]
  double r_vertex = 0.0;  // |v| [m]
  Eigen::Vector3d a_hat = Eigen::Vector3d::UnitX();  // unit a (v's if a = 0)
};

// Builds the plane. Degenerate cases: a = 0 takes v's direction (theta 0);
// a and v anti-parallel (theta ~ pi) take a horizontal axis perpendicular to
// a (x if a is vertical), so the path goes over or under the target.
AgentVertexPlane MakePlane(const Eigen::Vector3d& a, const Eigen::Vector3d& v);

// Point at angle `angle` [rad] from a_hat towards v, at radius `radius` [m],
// relative to the target.
Eigen::Vector3d PointInPlane(const AgentVertexPlane& plane, double angle,
                             double radius);

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_PLANE_H_
