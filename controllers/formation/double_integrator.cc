#include "controllers/formation/double_integrator.h"

#include <cmath>
#include <string>
#include <utility>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

Eigen::Matrix2d Proj(const Vec2& g) {
  return Eigen::Matrix2d::Identity() - g * g.transpose();
}

Vec2 Rot(double a, const Vec2& x) {
  return {std::cos(a) * x.x() - std::sin(a) * x.y(),
          std::sin(a) * x.x() + std::cos(a) * x.y()};
}

// bearing from i to j and its rate (5.4)
NeighbourBearingRate Measure(const Vec2& pi, const Vec2& vi, const Vec2& pj,
                             const Vec2& vj, const Vec2& target) {
  const Vec2 e = pj - pi;
  const double len = e.norm();
  if (!(len > 1e-9)) throw Error("formation: two agents coincide");
  const Vec2 g = e / len;
  return {g, Proj(g) * (vj - vi) / len, target};
}

}  // namespace

Vec2 BearingAcceleration(const std::vector<NeighbourBearingRate>& nbrs,
                         const DoubleIntegratorGains& gains) {
  Vec2 u = Vec2::Zero();
  for (const auto& n : nbrs) {
    u += -gains.kp_m_s2 * (Proj(n.g) * n.target) + gains.kv_m_s * n.g_rate;
  }
  return u;
}

NeighbourBearingRate VirtualNeighbour(const Vec2& p, const Vec2& v,
                                      const Vec2& q, const Vec2& w, double r,
                                      const Vec2& target) {
  const NeighbourBearingRate to_leader = Measure(p, v, q, w, target);
  const double d = (q - p).norm();
  if (d <= r) {
    throw Error("formation: the first follower is inside the leader's disk");
  }
  const double alpha = std::asin(r / d);
  // d' = g . (w - v); alpha' = -r d' / (d^2 cos alpha)
  const double d_rate = to_leader.g.dot(w - v);
  const double alpha_rate = -r * d_rate / (d * d * std::cos(alpha));
  const Vec2 g_bar = Rot(alpha, to_leader.g);
  const Vec2 perp = Rot(alpha + M_PI / 2, to_leader.g);
  return {g_bar, Rot(alpha, to_leader.g_rate) + alpha_rate * perp, target};
}

Vec2 VirtualTarget(const Vec2& g21_target, double r_m, double d_m) {
  return Rot(std::asin(r_m / d_m), g21_target.normalized());
}

DoubleIntegratorFormation::DoubleIntegratorFormation(
    Graph graph, const std::vector<Vec2>& target, std::vector<Vec2> p0,
    const Vec2& leader_velocity, DoubleIntegratorGains gains, double disk_m)
    : graph_(std::move(graph)),
      p_(std::move(p0)),
      v_(p_.size(), leader_velocity),
      gains_(gains),
      disk_(disk_m) {
  if (!graph_.directed() || static_cast<int>(p_.size()) != graph_.agents() ||
      static_cast<int>(target.size()) != graph_.agents()) {
    throw Error("formation: a directed graph and one position per agent");
  }
  targets_.resize(p_.size());
  for (int i = 0; i < graph_.agents(); ++i) {
    for (int j : graph_.neighbours(i))
      targets_[i].push_back((target[j] - target[i]).normalized());
  }
  const Vec2 g21 = (target[0] - target[1]).normalized();
  if (disk_ > 0)
    virtual_target_ = VirtualTarget(g21, disk_, (target[0] - target[1]).norm());
}

std::vector<Vec2> DoubleIntegratorFormation::Accelerations(
    const std::vector<Vec2>& p, const std::vector<Vec2>& v) const {
  std::vector<Vec2> u(p.size(), Vec2::Zero());
  std::vector<NeighbourBearingRate> nbrs;
  for (int i = 1; i < graph_.agents(); ++i) {  // the leader: u = 0
    nbrs.clear();
    const auto& list = graph_.neighbours(i);
    for (size_t k = 0; k < list.size(); ++k) {
      nbrs.push_back(
          Measure(p[i], v[i], p[list[k]], v[list[k]], targets_[i][k]));
    }
    if (i == 1 && disk_ > 0) {
      nbrs.push_back(
          VirtualNeighbour(p[1], v[1], p[0], v[0], disk_, virtual_target_));
    }
    u[i] = BearingAcceleration(nbrs, gains_);
  }
  return u;
}

void DoubleIntegratorFormation::Step(double dt_s) {
  const size_t n = p_.size();
  using State = std::pair<std::vector<Vec2>, std::vector<Vec2>>;
  auto deriv = [&](const State& s) {
    return State{s.second, Accelerations(s.first, s.second)};
  };
  auto add = [&](const State& s, const State& k, double h) {
    State out = s;
    for (size_t i = 0; i < n; ++i) {
      out.first[i] += h * k.first[i];
      out.second[i] += h * k.second[i];
    }
    return out;
  };
  const State s{p_, v_};
  const State k1 = deriv(s);
  const State k2 = deriv(add(s, k1, 0.5 * dt_s));
  const State k3 = deriv(add(s, k2, 0.5 * dt_s));
  const State k4 = deriv(add(s, k3, dt_s));
  for (size_t i = 0; i < n; ++i) {
    p_[i] += dt_s / 6 *
             (k1.first[i] + 2 * k2.first[i] + 2 * k3.first[i] + k4.first[i]);
    v_[i] +=
        dt_s / 6 *
        (k1.second[i] + 2 * k2.second[i] + 2 * k3.second[i] + k4.second[i]);
  }
}

}  // namespace pg::formation
