#include "controllers/formation/bearing_law.h"

#include <utility>

#include "src/sim/error.h"

namespace pg::formation {

Eigen::Vector3d BearingVelocity(const std::vector<NeighbourBearing>& nbrs,
                                double gain_m_s) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (const NeighbourBearing& n : nbrs) {
    // P(g) g* = g* - g (g . g*) for a unit g
    v -= n.target - n.measured * n.measured.dot(n.target);
  }
  return gain_m_s * v;
}

TargetTable TargetBearings(const Graph& graph, const Positions& target) {
  if (static_cast<int>(target.size()) != graph.agents()) {
    throw Error("formation: target has " + std::to_string(target.size()) +
                " agents, graph " + std::to_string(graph.agents()));
  }
  TargetTable table(graph.agents());
  for (int i = 0; i < graph.agents(); ++i) {
    for (int j : graph.neighbours(i)) {
      table[i].push_back(Bearing(target[i], target[j]));
    }
  }
  return table;
}

Positions BearingVelocities(const Graph& graph, const TargetTable& targets,
                            const Positions& p, double gain_m_s) {
  Positions v(p.size());
  std::vector<NeighbourBearing> nbrs;
  for (int i = 0; i < graph.agents(); ++i) {
    nbrs.clear();
    const auto& list = graph.neighbours(i);
    for (size_t k = 0; k < list.size(); ++k) {
      nbrs.push_back({Bearing(p[i], p[list[k]]), targets[i][k]});
    }
    v[i] = BearingVelocity(nbrs, gain_m_s);
  }
  return v;
}

SingleIntegratorFormation::SingleIntegratorFormation(Graph graph,
                                                     TargetTable targets,
                                                     Positions p0,
                                                     double gain_m_s,
                                                     bool planar)
    : graph_(std::move(graph)),
      targets_(std::move(targets)),
      p_(std::move(p0)),
      gain_(gain_m_s),
      planar_(planar) {
  if (static_cast<int>(p_.size()) != graph_.agents()) {
    throw Error("formation: initial configuration has " +
                std::to_string(p_.size()) + " agents, graph " +
                std::to_string(graph_.agents()));
  }
}

Positions SingleIntegratorFormation::Velocities(const Positions& p) const {
  Positions v = BearingVelocities(graph_, targets_, p, gain_);
  if (planar_) {
    for (auto& x : v) x.z() = 0;
  }
  return v;
}

void SingleIntegratorFormation::Step(double dt_s) {
  const size_t n = p_.size();
  auto shifted = [&](const Positions& k, double h) {
    Positions q(n);
    for (size_t i = 0; i < n; ++i) q[i] = p_[i] + h * k[i];
    return q;
  };
  const Positions k1 = Velocities(p_);
  const Positions k2 = Velocities(shifted(k1, 0.5 * dt_s));
  const Positions k3 = Velocities(shifted(k2, 0.5 * dt_s));
  const Positions k4 = Velocities(shifted(k3, dt_s));
  for (size_t i = 0; i < n; ++i) {
    p_[i] += dt_s / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
}

}  // namespace pg::formation
