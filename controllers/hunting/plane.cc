#include "controllers/hunting/plane.h"

#include <cmath>
#include <numbers>

namespace pg::hunt {
namespace {

// below this a vector counts as zero [m] or two as parallel (sin theta)
constexpr double kTiny = 1e-12;

}  // namespace

AgentVertexPlane MakePlane(const Eigen::Vector3d& a, const Eigen::Vector3d& v) {
  AgentVertexPlane p;
  p.r_agent = a.norm();
  p.r_vertex = v.norm();
  const Eigen::Vector3d v_hat = p.r_vertex > kTiny
                                    ? Eigen::Vector3d(v / p.r_vertex)
                                    : Eigen::Vector3d::UnitX();
  if (p.r_agent <= kTiny) {
    // agent on the target: straight out along the vertex direction
    p.a_hat = v_hat;
    p.axis = v_hat.unitOrthogonal();
    p.theta = 0.0;
    return p;
  }
  p.a_hat = a / p.r_agent;
  const Eigen::Vector3d n = p.a_hat.cross(v_hat);
  const double s = n.norm();
  const double c = p.a_hat.dot(v_hat);
  p.theta = std::atan2(s, c);
  if (s > 1e-9) {
    p.axis = n / s;
  } else if (c < 0.0) {
    // anti-parallel: any plane holds both; take a horizontal axis
    Eigen::Vector3d h = p.a_hat.cross(Eigen::Vector3d::UnitZ());
    if (h.norm() < 1e-6) h = p.a_hat.cross(Eigen::Vector3d::UnitX());
    p.axis = h.normalized();
    p.theta = std::numbers::pi;
  } else {
    p.axis = p.a_hat.unitOrthogonal();
    p.theta = 0.0;
  }
  return p;
}

Eigen::Vector3d PointInPlane(const AgentVertexPlane& plane, double angle,
                             double radius) {
  return radius * (Eigen::AngleAxisd(angle, plane.axis) * plane.a_hat);
}

}  // namespace pg::hunt
