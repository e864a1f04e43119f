#include "controllers/arm/lpv_synthesis.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg::arm {
namespace {

using Eigen::MatrixXd;

constexpr int kS = 9, kR = 12, kA = 6;  // offsets of x_S, r, x_a

// the LMIs of one vertex: bounded real lemma and the pole disc
void AddVertex(lmi::LmiProblem* pb, const AugmentedPlant& p,
               const lmi::MatrixVar& x, const std::vector<lmi::MatrixVar>& y,
               const Eigen::VectorXd& phi, int gamma, double radius) {
  const int n = kAugStates;
  const MatrixXd i_n = MatrixXd::Identity(n, n);
  // B2 Y(phi) and D12 Y(phi) as sums over Y0, Y1.. with weights 1, phi_j
  auto add_y = [&](lmi::LmiBlock& blk, int r, int c, const MatrixXd& l) {
    for (size_t j = 0; j < y.size(); ++j) {
      const double w = j == 0 ? 1.0 : phi[j - 1];
      if (w != 0.0) blk.AddSym(r, c, w * l, y[j], i_n);
    }
  };
  lmi::LmiBlock& brl = pb->AddBlock(n + kAugW + kAugZ, lmi::Sign::kNegative);
  brl.AddSym(0, 0, p.a, x, i_n);
  add_y(brl, 0, 0, p.b2);
  brl.AddConstant(n, 0, p.b1.transpose());
  brl.AddScalar(n, n, gamma, -MatrixXd::Identity(kAugW, kAugW));
  brl.AddSym(n + kAugW, 0, p.c1, x, i_n);
  add_y(brl, n + kAugW, 0, p.d12);
  brl.AddScalar(n + kAugW, n + kAugW, gamma, -MatrixXd::Identity(kAugZ, kAugZ));

  lmi::LmiBlock& disc = pb->AddBlock(2 * n, lmi::Sign::kNegative);
  disc.AddSym(0, 0, -0.5 * radius * i_n, x, i_n);
  disc.AddSym(n, n, -0.5 * radius * i_n, x, i_n);
  disc.AddSym(0, n, p.a, x, i_n);
  add_y(disc, 0, n, p.b2);
}

// the plant in scaled time tau = omega0 t and scaled states x = S xs,
// inputs u = su us: the same H-infinity norm, better conditioned data
AugmentedPlant Scaled(const AugmentedPlant& p, const LpvDesignOptions& o,
                      const Eigen::VectorXd& s) {
  const double w0 = o.time_scale;
  AugmentedPlant q;
  const auto si = s.cwiseInverse().asDiagonal();
  q.a = si * p.a * s.asDiagonal() / w0;
  q.b1 = si * p.b1 / w0;
  q.b2 = si * p.b2 * o.torque_unit / w0;
  q.c1 = p.c1 * s.asDiagonal();
  q.d12 = p.d12 * o.torque_unit;
  return q;
}

Eigen::VectorXd StateScale(const LpvDesignOptions& o) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(kAugStates);
  s.segment<3>(kA).setConstant(o.torque_unit);
  s.segment<3>(kS).setConstant(o.integral_unit);
  return s;
}

// the vertex LMIs evaluated numerically at a solution (scaled units):
// largest eigenvalue of the bounded-real and the disc block
double VertexMargin(const AugmentedPlant& p, const MatrixXd& x,
                    const MatrixXd& y, double gamma, double radius) {
  const int n = kAugStates;
  const MatrixXd ax = p.a * x + p.b2 * y;
  MatrixXd brl = MatrixXd::Zero(n + kAugW + kAugZ, n + kAugW + kAugZ);
  brl.topLeftCorner(n, n) = ax + ax.transpose();
  brl.block(n, 0, kAugW, n) = p.b1.transpose();
  brl.block(0, n, n, kAugW) = p.b1;
  brl.block(n, n, kAugW, kAugW) = -gamma * MatrixXd::Identity(kAugW, kAugW);
  const MatrixXd cz = p.c1 * x + p.d12 * y;
  brl.block(n + kAugW, 0, kAugZ, n) = cz;
  brl.block(0, n + kAugW, n, kAugZ) = cz.transpose();
  brl.bottomRightCorner(kAugZ, kAugZ) =
      -gamma * MatrixXd::Identity(kAugZ, kAugZ);
  MatrixXd disc(2 * n, 2 * n);
  disc << -radius * x, ax, ax.transpose(), -radius * x;
  return std::max(
      Eigen::SelfAdjointEigenSolver<MatrixXd>(brl).eigenvalues().maxCoeff(),
      Eigen::SelfAdjointEigenSolver<MatrixXd>(disc).eigenvalues().maxCoeff());
}

// phi of every data column
MatrixXd DataPhi(const PcaMapping& pca, const MatrixXd& data) {
  MatrixXd phi(pca.components(), data.cols());
  for (int c = 0; c < data.cols(); ++c) phi.col(c) = pca.Phi(data.col(c));
  return phi;
}

// the data points extreme in +-each axis and in `n` seeded random
// directions, without repeats, in a fixed order
std::vector<Eigen::VectorXd> SupportPoints(const MatrixXd& phi, int n) {
  const int k = static_cast<int>(phi.rows());
  std::vector<Eigen::VectorXd> dirs;
  for (int j = 0; j < k; ++j) {
    dirs.push_back(Eigen::VectorXd::Unit(k, j));
    dirs.push_back(-Eigen::VectorXd::Unit(k, j));
  }
  Rng rng(4004);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd d(k);
    for (int j = 0; j < k; ++j) d[j] = rng.Uniform(-1, 1);
    dirs.push_back(d);
  }
  std::vector<int> picked;
  for (const auto& d : dirs) {
    Eigen::Index best;
    (d.transpose() * phi).maxCoeff(&best);
    if (std::find(picked.begin(), picked.end(), best) == picked.end())
      picked.push_back(static_cast<int>(best));
  }
  std::vector<Eigen::VectorXd> out;
  for (int c : picked) out.push_back(phi.col(c));
  return out;
}

}  // namespace

AugmentedPlant Augment(const Theta& theta, const LpvDesignOptions& o) {
  const LpvWeights& w = o.weights;
  AugmentedPlant p;
  p.a.setZero();
  p.b1.setZero();
  p.b2.setZero();
  p.c1.setZero();
  p.d12.setZero();
  p.a.topLeftCorner<6, 6>() = StateMatrix(theta);
  p.a.block<6, 3>(0, kA) = InputMatrix(theta);
  const double tau = o.actuator_tau;
  for (int i = 0; i < 3; ++i) {
    p.a(kA + i, kA + i) = -1 / tau;
    p.b2(kA + i, i) = 1 / tau;
    // W_S on e = r - y
    p.a(kS + i, kS + i) = -w.omega_s[i];
    // (state x_S in rad s, z_S = (omega_S / M_S) x_S: better scaled)
    p.a(kS + i, kR + i) = 1;
    p.a(kS + i, i) = -1;
    p.c1(i, kS + i) = w.omega_s[i] / w.m_s[i];
    // W_R on the reference
    p.a(kR + i, kR + i) = -w.omega_r[i];
    p.b1(kR + i, i) = w.m_r[i];
    // W_KS on the torque x_a: (x_a + x_a'/omega_KS)/M_KS
    const double f = 1 / (tau * w.omega_ks[i]);
    p.c1(3 + i, kA + i) = (1 - f) / w.m_ks[i];
    p.d12(3 + i, i) = f / w.m_ks[i];
  }
  return p;
}

Eigen::VectorXd LpvDesign::ClampedPhi(const Theta& theta) const {
  return pca.Phi(theta).cwiseMax(pca.phi_min).cwiseMin(pca.phi_max);
}

Eigen::Matrix<double, 3, kAugStates> LpvDesign::Gain(
    const Eigen::VectorXd& phi) const {
  Eigen::Matrix<double, 3, kAugStates> g = k[0];
  for (int j = 0; j < phi.size(); ++j) g += phi[j] * k[j + 1];
  return g;
}

AugMatrix LpvDesign::ClosedLoop(const Theta& theta) const {
  const AugmentedPlant p = Augment(theta, options);
  return p.a + p.b2 * Gain(ClampedPhi(theta));
}

LpvDesign SynthesizePolytopic(const LpvArmConstants& b,
                              const LpvDesignOptions& o) {
  return SynthesizeOnBox(
      b, o,
      BuildPca(ThetaData(b, SchedulingBounds::Seed(), o.grid_per_axis),
               o.components));
}

namespace {

// one SDP on the given vertices; with data_phi, the LMIs checked at each
// data point afterwards (worst margin and the worst points' columns)
LpvDesign SolveOnCorners(const LpvArmConstants& b, const LpvDesignOptions& o,
                         const PcaMapping& pca,
                         const std::vector<Eigen::VectorXd>& corners,
                         const MatrixXd& data_phi,
                         std::vector<std::pair<double, int>>* violated) {
  LpvDesign d;
  d.options = o;
  d.constants = b;
  d.pca = pca;
  const int nk = d.pca.components();
  lmi::LmiProblem pb;
  const lmi::MatrixVar x = pb.AddSymmetric(kAugStates);
  std::vector<lmi::MatrixVar> y;
  for (int j = 0; j <= nk; ++j) y.push_back(pb.AddFull(3, kAugStates));
  const int gamma = pb.AddScalar();
  pb.SetObjective(gamma, 1.0);
  pb.AddBlock(kAugStates, lmi::Sign::kPositive)
      .AddSym(0, 0, 0.5 * MatrixXd::Identity(kAugStates, kAugStates), x,
              MatrixXd::Identity(kAugStates, kAugStates));
  const MatrixXd i_n = MatrixXd::Identity(kAugStates, kAugStates);
  if (o.x_bound > 0) {
    lmi::LmiBlock& xb = pb.AddBlock(kAugStates, lmi::Sign::kPositive);
    xb.AddConstant(0, 0, o.x_bound * i_n);
    xb.AddSym(0, 0, -0.5 * i_n, x, i_n);
  }
  const int ny = 3 * (nk + 1);
  if (o.y_bound > 0) {
    lmi::LmiBlock& yb = pb.AddBlock(kAugStates + ny, lmi::Sign::kPositive);
    yb.AddConstant(0, 0, o.y_bound * i_n);
    yb.AddConstant(kAugStates, kAugStates, MatrixXd::Identity(ny, ny));
    for (int j = 0; j <= nk; ++j)
      yb.AddSym(kAugStates + 3 * j, 0, MatrixXd::Identity(3, 3), y[j], i_n);
  }
  d.vertices = static_cast<int>(corners.size());
  for (const auto& phi : corners) {
    AddVertex(&pb, Scaled(Augment(d.pca.ThetaHat(phi), o), o, StateScale(o)), x,
              y, phi, gamma, o.pole_radius / o.time_scale);
  }
  d.solve = pb.Solve(o.solver);
  if (!d.solve.verified && !o.solver.stable) {
    lmi::SolveOptions again = o.solver;  // SDPA's slower, steadier steps
    again.stable = true;
    d.solve = pb.Solve(again);
  }
  if (!d.solve.verified) {
    throw Error("lpv synthesis: no verified solution (SDPA " + d.solve.status +
                ")");
  }
  d.gamma = d.solve.x[gamma];
  // back to physical units: X = S Xs S, K = su Ks S^-1
  const Eigen::VectorXd sc = StateScale(o);
  const Eigen::MatrixXd xs = lmi::ValueOf(x, d.solve.x);
  d.x = sc.asDiagonal() * xs * sc.asDiagonal();
  const Eigen::MatrixXd xinv = xs.inverse();
  for (const auto& yj : y) {
    d.k.push_back(o.torque_unit * lmi::ValueOf(yj, d.solve.x) * xinv *
                  sc.cwiseInverse().asDiagonal());
  }
  if (data_phi.size() > 0) {
    // the LMIs at every data point: their hull is then covered
    d.data_points = static_cast<int>(data_phi.cols());
    d.data_worst_eigenvalue = -1e300;
    for (int c = 0; c < data_phi.cols(); ++c) {
      const Eigen::VectorXd phi = data_phi.col(c);
      MatrixXd yv = lmi::ValueOf(y[0], d.solve.x);
      for (int j = 0; j < nk; ++j)
        yv += phi[j] * lmi::ValueOf(y[j + 1], d.solve.x);
      const double m = VertexMargin(
          Scaled(Augment(d.pca.ThetaHat(phi), o), o, StateScale(o)), xs, yv,
          d.gamma, o.pole_radius / o.time_scale);
      d.data_worst_eigenvalue = std::max(d.data_worst_eigenvalue, m);
      if (m > -0.5 * o.solver.margin) violated->push_back({-m, c});
    }
  }
  return d;
}

}  // namespace

LpvDesign SynthesizeOnBox(const LpvArmConstants& b, const LpvDesignOptions& o,
                          const PcaMapping& pca) {
  const int nk = pca.components();
  std::vector<Eigen::VectorXd> corners;
  MatrixXd data_phi;
  if (o.polytope == LpvDesignOptions::Polytope::kDataHull) {
    data_phi =
        DataPhi(pca, ThetaData(b, SchedulingBounds::Seed(), o.grid_per_axis));
    corners = SupportPoints(data_phi, o.hull_directions);
  } else {
    for (int v = 0; v < (1 << nk); ++v) {
      Eigen::VectorXd phi(nk);
      for (int j = 0; j < nk; ++j)
        phi[j] = (v >> j) & 1 ? pca.phi_max[j] : pca.phi_min[j];
      corners.push_back(phi);
    }
  }
  // kDataHull: data points where the LMIs fail join the vertices (the
  // worst 8 per round), until they hold at every data point
  for (int round = 0;; ++round) {
    std::vector<std::pair<double, int>> violated;
    LpvDesign d = SolveOnCorners(b, o, pca, corners, data_phi, &violated);
    d.refinement_rounds = round;
    if (violated.empty()) return d;
    if (round + 1 >= o.max_rounds) {
      throw Error("lpv synthesis: LMIs fail at " +
                  std::to_string(violated.size()) + " data points after " +
                  std::to_string(o.max_rounds) + " rounds");
    }
    std::sort(violated.begin(), violated.end());
    for (size_t i = 0; i < violated.size() && i < 8; ++i)
      corners.push_back(data_phi.col(violated[i].second));
  }
}

}  // namespace pg::arm
