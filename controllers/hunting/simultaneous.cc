#include "controllers/hunting/simultaneous.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "controllers/hunting/assignment.h"
#include "controllers/hunting/hungarian.h"
#include "src/sim/error.h"

namespace pg::hunt {

double MinJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double MinJerkDot(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

double MinJerkDdot(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau);
}

TimedArc::TimedArc(const Eigen::Vector3d& agent, const Eigen::Vector3d& vertex,
                   const Eigen::Vector3d& target, double duration, double t0)
    : target_(target),
      plane_(MakePlane(agent - target, vertex - target)),
      duration_(duration),
      t0_(t0) {
  if (duration < 0.0) throw pg::Error("TimedArc: duration must be >= 0 s");
  // |P'|^2 = dr^2 + r^2 theta^2, |P''|^2 = 4 dr^2 theta^2 + r^2 theta^4,
  // both largest at the larger radius
  const double dr = plane_.r_vertex - plane_.r_agent;
  const double r = std::max(plane_.r_agent, plane_.r_vertex);
  const double th = plane_.theta;
  max_d1_ = std::sqrt(dr * dr + r * r * th * th);
  max_d2_ = std::sqrt(4.0 * dr * dr * th * th + r * r * th * th * th * th);
}

void TimedArc::Derivs(double sigma, Eigen::Vector3d& p, Eigen::Vector3d& d1,
                      Eigen::Vector3d& d2) const {
  const double dr = plane_.r_vertex - plane_.r_agent;
  const double r = plane_.r_agent + sigma * dr;
  const double th = plane_.theta;
  const Eigen::Vector3d u =
      Eigen::AngleAxisd(sigma * th, plane_.axis) * plane_.a_hat;
  const Eigen::Vector3d w = plane_.axis.cross(u);  // du/dsigma / theta
  p = target_ + r * u;
  d1 = dr * u + r * th * w;
  d2 = 2.0 * dr * th * w - r * th * th * u;
}

Reference TimedArc::At(double t) const {
  Reference out;
  Eigen::Vector3d d1, d2;
  if (duration_ <= 0.0) {
    Derivs(1.0, out.p, d1, d2);
    return out;
  }
  const double tau = (t - t0_) / duration_;
  const double sd = MinJerkDot(tau) / duration_;
  const double sdd = MinJerkDdot(tau) / (duration_ * duration_);
  Derivs(MinJerk(tau), out.p, d1, d2);
  out.v = d1 * sd;
  out.a = d2 * sd * sd + d1 * sdd;
  return out;
}

std::vector<Eigen::Vector3d> TimedArc::Sample(double t, double dt,
                                              int count) const {
  std::vector<Eigen::Vector3d> w;
  for (int k = 1; k <= count; ++k) w.push_back(At(t + k * dt).p);
  return w;
}

double MinArcDuration(const Eigen::Vector3d& agent,
                      const Eigen::Vector3d& vertex,
                      const Eigen::Vector3d& target, double v_max,
                      double a_max) {
  if (!(v_max > 0.0 && a_max > 0.0)) {
    throw pg::Error("MinArcDuration: v_max and a_max must be > 0");
  }
  const TimedArc arc(agent, vertex, target, 1.0);
  const double d1 = arc.max_rate(), d2 = arc.max_curv();
  // |v| <= d1 1.875 / T, |a| <= (d2 1.875^2 + d1 5.77) / T^2
  const double t_v = kMinJerkPeakRate * d1 / v_max;
  const double t_a = std::sqrt(
      (d2 * kMinJerkPeakRate * kMinJerkPeakRate + d1 * kMinJerkPeakAccel) /
      a_max);
  return std::max(t_v, t_a);
}

DownwashReport CheckDownwash(const std::vector<TimedArc>& arcs,
                             const DownwashZone& zone, double dt) {
  if (!(dt > 0.0)) throw pg::Error("CheckDownwash: dt must be > 0 s");
  DownwashReport rep;
  double t_end = 0.0;
  for (const auto& a : arcs) t_end = std::max(t_end, a.arrival_time());
  const int n = static_cast<int>(arcs.size());
  std::set<std::pair<int, int>> pairs;
  std::vector<Eigen::Vector3d> p(n);
  const int steps = static_cast<int>(std::ceil(t_end / dt));
  for (int k = 0; k <= steps; ++k) {
    for (int i = 0; i < n; ++i) p[i] = arcs[i].At(k * dt).p;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const double dz = p[i].z() - p[j].z();  // i above j
        const double dh = (p[i] - p[j]).head<2>().norm();
        if (dz > 0.0 && dz < zone.depth && dh < zone.radius) {
          rep.exposure_s += dt;
          pairs.insert({i, j});
          rep.min_horizontal = std::min(rep.min_horizontal, dh);
        }
      }
    }
  }
  rep.pairs = static_cast<int>(pairs.size());
  return rep;
}

namespace {

// common-time arcs for one assignment
std::vector<TimedArc> BuildArcs(const std::vector<Eigen::Vector3d>& hunters,
                                const std::vector<Eigen::Vector3d>& vertices,
                                const Eigen::Vector3d& target,
                                const std::vector<int>& assign,
                                const SimultaneousParams& pr,
                                double& t_common) {
  t_common = 0.0;
  for (size_t i = 0; i < hunters.size(); ++i) {
    t_common =
        std::max(t_common, MinArcDuration(hunters[i], vertices[assign[i]],
                                          target, pr.v_max, pr.a_max));
  }
  std::vector<TimedArc> arcs;
  for (size_t i = 0; i < hunters.size(); ++i) {
    arcs.emplace_back(hunters[i], vertices[assign[i]], target, t_common);
  }
  return arcs;
}

}  // namespace

SimultaneousPlan PlanSimultaneous(const std::vector<Eigen::Vector3d>& hunters,
                                  const std::vector<Eigen::Vector3d>& vertices,
                                  const Eigen::Vector3d& target,
                                  const SimultaneousParams& pr) {
  if (hunters.size() != vertices.size() || hunters.empty()) {
    throw pg::Error(
        "PlanSimultaneous: need as many vertices as hunters (>= 1)");
  }
  const Eigen::MatrixXd cost = AngleCost(hunters, vertices, target);
  SimultaneousPlan plan;
  plan.vertex_of_hunter = SolveAssignment(cost).col_of_row;
  plan.hungarian_cost = AssignmentCost(cost, plan.vertex_of_hunter);
  plan.arcs = BuildArcs(hunters, vertices, target, plan.vertex_of_hunter, pr,
                        plan.arrival_time);
  plan.hungarian_downwash = CheckDownwash(plan.arcs, pr.zone, pr.check_dt);
  plan.downwash = plan.hungarian_downwash;
  plan.angle_cost = plan.hungarian_cost;
  // best pairwise swap while it lowers the exposure within the cost budget
  const int n = static_cast<int>(hunters.size());
  while (plan.swaps < pr.max_swaps && plan.downwash.exposure_s > 0.0) {
    double best_exp = plan.downwash.exposure_s, best_cost = 0.0;
    int bi = -1, bk = -1;
    for (int i = 0; i < n; ++i) {
      for (int k = i + 1; k < n; ++k) {
        std::vector<int> cand = plan.vertex_of_hunter;
        std::swap(cand[i], cand[k]);
        const double c = AssignmentCost(cost, cand);
        if (c - plan.hungarian_cost > pr.max_cost_increase) continue;
        double t_c = 0.0;
        const auto arcs = BuildArcs(hunters, vertices, target, cand, pr, t_c);
        const double e = CheckDownwash(arcs, pr.zone, pr.check_dt).exposure_s;
        if (e < best_exp - 1e-12 ||
            (bi >= 0 && e <= best_exp + 1e-12 && c < best_cost)) {
          best_exp = e;
          best_cost = c;
          bi = i;
          bk = k;
        }
      }
    }
    if (bi < 0) break;
    std::swap(plan.vertex_of_hunter[bi], plan.vertex_of_hunter[bk]);
    plan.arcs = BuildArcs(hunters, vertices, target, plan.vertex_of_hunter, pr,
                          plan.arrival_time);
    plan.downwash = CheckDownwash(plan.arcs, pr.zone, pr.check_dt);
    plan.angle_cost = AssignmentCost(cost, plan.vertex_of_hunter);
    ++plan.swaps;
  }
  return plan;
}

}  // namespace pg::hunt
