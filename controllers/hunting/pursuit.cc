#include "controllers/hunting/pursuit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "controllers/hunting/plane.h"
#include "src/sim/error.h"

namespace pg::hunt {

std::vector<Eigen::Vector3d> ArcWaypoints(const Eigen::Vector3d& agent,
                                          const Eigen::Vector3d& vertex,
                                          const Eigen::Vector3d& target,
                                          int n) {
  if (n < 1) throw pg::Error("ArcWaypoints: need at least 1 waypoint");
  const AgentVertexPlane p = MakePlane(agent - target, vertex - target);
  std::vector<Eigen::Vector3d> w;
  w.reserve(n);
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    w.push_back(
        target +
        PointInPlane(p, s * p.theta, p.r_agent + s * (p.r_vertex - p.r_agent)));
  }
  w.back() = vertex;  // exact end, free of rounding
  return w;
}

double PathLength(const std::vector<Eigen::Vector3d>& path) {
  double s = 0.0;
  for (size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

PurePursuit::PurePursuit(std::vector<Eigen::Vector3d> path, double lookahead)
    : path_(std::move(path)), lookahead_(lookahead) {
  if (path_.empty()) throw pg::Error("PurePursuit: empty path");
  if (!(lookahead > 0.0))
    throw pg::Error("PurePursuit: look-ahead must be > 0 m");
  cumulative_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) {
    cumulative_[i] = cumulative_[i - 1] + (path_[i] - path_[i - 1]).norm();
  }
}

Eigen::Vector3d PurePursuit::PointAt(double s) const {
  if (s <= 0.0) return path_.front();
  if (s >= cumulative_.back()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const size_t i = static_cast<size_t>(it - cumulative_.begin()) - 1;
  const double len = cumulative_[i + 1] - cumulative_[i];
  const double t = len > 0.0 ? (s - cumulative_[i]) / len : 0.0;
  return path_[i] + t * (path_[i + 1] - path_[i]);
}

Eigen::Vector3d PurePursuit::LookAhead(const Eigen::Vector3d& position) {
  const int segs = static_cast<int>(path_.size()) - 1;
  if (segs <= 0) return path_.back();
  // closest point on the path from the current segment on
  double best_d = 1e300;
  int best_seg = segment_;
  double best_t = 0.0;
  for (int k = segment_; k < segs; ++k) {
    const Eigen::Vector3d d = path_[k + 1] - path_[k];
    const double dd = d.squaredNorm();
    double t = dd > 0.0 ? (position - path_[k]).dot(d) / dd : 0.0;
    if (k == segment_) {
      // no going back along the current segment
      const double t0 =
          dd > 0.0 ? (progress_ - cumulative_[k]) / std::sqrt(dd) : 0.0;
      t = std::max(t, std::clamp(t0, 0.0, 1.0));
    }
    t = std::clamp(t, 0.0, 1.0);
    const double dist = (path_[k] + t * d - position).norm();
    if (dist < best_d - 1e-12) {
      best_d = dist;
      best_seg = k;
      best_t = t;
    }
  }
  segment_ = best_seg;
  progress_ = cumulative_[best_seg] +
              best_t * (cumulative_[best_seg + 1] - cumulative_[best_seg]);
  // first exit of the look-ahead sphere at or after the closest point
  const double l2 = lookahead_ * lookahead_;
  for (int k = best_seg; k < segs; ++k) {
    const Eigen::Vector3d d = path_[k + 1] - path_[k];
    const double t_from = k == best_seg ? best_t : 0.0;
    if ((path_[k + 1] - position).squaredNorm() < l2) continue;  // still inside
    // |path_k + t d - position|^2 = L^2, larger root
    const Eigen::Vector3d f = path_[k] - position;
    const double a = d.squaredNorm();
    const double b = 2.0 * f.dot(d);
    const double c = f.squaredNorm() - l2;
    const double disc = std::max(0.0, b * b - 4.0 * a * c);
    const double t =
        std::clamp((-b + std::sqrt(disc)) / (2.0 * a), t_from, 1.0);
    return path_[k] + t * d;
  }
  return path_.back();
}

double PursuitCurvature(const Eigen::Vector3d& position, double heading_rad,
                        const Eigen::Vector3d& goal) {
  const Eigen::Vector2d d = (goal - position).head<2>();
  const double l = d.norm();
  if (l < 1e-12) return 0.0;
  const double alpha = std::atan2(d.y(), d.x()) - heading_rad;
  return 2.0 * std::sin(alpha) / l;
}

}  // namespace pg::hunt
