#include "controllers/arm/lpv_synthesis.h"

#include <Eigen/Dense>
#include <string>

#include "src/sim/error.h"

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

LpvDesign SynthesizeOnBox(const LpvArmConstants& b, const LpvDesignOptions& o,
                          const PcaMapping& pca) {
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
  d.vertices = 1 << nk;
  for (int v = 0; v < d.vertices; ++v) {
    Eigen::VectorXd phi(nk);
    for (int j = 0; j < nk; ++j)
      phi[j] = (v >> j) & 1 ? d.pca.phi_max[j] : d.pca.phi_min[j];
    AddVertex(&pb, Scaled(Augment(d.pca.ThetaHat(phi), o), o, StateScale(o)), x,
              y, phi, gamma, o.pole_radius / o.time_scale);
  }
  d.solve = pb.Solve(o.solver);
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
  return d;
}

}  // namespace pg::arm
