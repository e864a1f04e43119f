#include "controllers/formation/bearing.h"

#include <cmath>
#include <string>

#include "src/sim/error.h"

namespace pg::formation {

Eigen::Vector3d Bearing(const Eigen::Vector3d& p_i,
                        const Eigen::Vector3d& p_j) {
  const Eigen::Vector3d e = p_j - p_i;
  const double len = e.norm();
  if (!(len > 1e-12)) {
    throw Error("formation: two agents coincide at (" +
                std::to_string(p_i.x()) + ", " + std::to_string(p_i.y()) +
                ", " + std::to_string(p_i.z()) +
                "): their bearing is undefined");
  }
  return e / len;
}

Eigen::Matrix3d Projection(const Eigen::Vector3d& x) {
  return Eigen::Matrix3d::Identity() - x * x.transpose() / x.squaredNorm();
}

std::vector<Eigen::Vector3d> EdgeBearings(const Graph& graph,
                                          const Positions& p) {
  std::vector<Eigen::Vector3d> g;
  g.reserve(graph.edges().size());
  for (const Edge& e : graph.edges()) g.push_back(Bearing(p[e.i], p[e.j]));
  return g;
}

Eigen::MatrixXd BearingRigidityMatrix(const Graph& graph, const Positions& p,
                                      int d) {
  if (d != 2 && d != 3) throw Error("formation: dimension must be 2 or 3");
  if (static_cast<int>(p.size()) != graph.agents()) {
    throw Error("formation: " + std::to_string(p.size()) +
                " positions for a graph of " + std::to_string(graph.agents()) +
                " agents");
  }
  const int m = graph.edge_count();
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(d * m, d * graph.agents());
  for (int k = 0; k < m; ++k) {
    const Edge& e = graph.edges()[k];
    Eigen::Vector3d edge = p[e.j] - p[e.i];
    if (d == 2) edge.z() = 0;
    const double len = edge.norm();
    if (!(len > 1e-12)) Bearing(p[e.i], p[e.j]);  // throws, naming them
    const Eigen::MatrixXd block = (Projection(edge) / len).topLeftCorner(d, d);
    // e_k = p_j - p_i: +block on agent j, -block on agent i
    r.block(d * k, d * e.j, d, d) = block;
    r.block(d * k, d * e.i, d, d) = -block;
  }
  return r;
}

RigidityReport BearingRigidity(const Graph& graph, const Positions& p, int d) {
  const Eigen::MatrixXd r = BearingRigidityMatrix(graph, p, d);
  const Eigen::MatrixXd gram = r.transpose() * r;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double top = lambda.size() > 0 ? lambda.maxCoeff() : 0.0;
  RigidityReport report;
  report.required = d * graph.agents() - d - 1;
  for (int k = 0; k < lambda.size(); ++k) {
    if (lambda[k] > 1e-9 * top) ++report.rank;
  }
  return report;
}

void RequireBearingRigid(const Graph& graph, const Positions& p, int d,
                         const char* what) {
  const RigidityReport r = BearingRigidity(graph, p, d);
  if (r.rigid()) return;
  throw Error(std::string(what) + ": the graph (" + graph.Describe() +
              ") is not infinitesimally bearing rigid in " + std::to_string(d) +
              "D: its bearing rigidity matrix has rank " +
              std::to_string(r.rank) +
              ", Theorem 1 needs d n - d - 1 = " + std::to_string(r.required) +
              "; the target bearings admit other shapes than translations "
              "and scalings (Fig. 3.1): add edges");
}

double BearingError(const Graph& graph, const Positions& p,
                    const std::vector<Eigen::Vector3d>& target_bearings) {
  double sum = 0;
  for (int k = 0; k < graph.edge_count(); ++k) {
    const Edge& e = graph.edges()[k];
    sum += (Bearing(p[e.i], p[e.j]) - target_bearings[k]).squaredNorm();
  }
  return 0.5 * sum;
}

Eigen::Vector3d Centroid(const Positions& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : p) c += x;
  return c / static_cast<double>(p.size());
}

double Scale(const Positions& p) {
  const Eigen::Vector3d c = Centroid(p);
  double sum = 0;
  for (const auto& x : p) sum += (x - c).squaredNorm();
  return std::sqrt(sum / static_cast<double>(p.size()));
}

}  // namespace pg::formation
