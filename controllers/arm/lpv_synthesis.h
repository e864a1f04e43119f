// Polytopic LPV synthesis of seed 004's mixed S/KS design on the
// PCA-reduced parameters (docs/LPV.md).
//
// Generalised plant (continuous, states 15): the LPV arm x_p (6); a torque
// filter x_a' = (u - x_a)/tau_a whose output is the joint torque (it makes
// the plant's input matrix parameter-free, so that vertex LMIs suffice);
// W_S = (omega_S/M_S)/(s + omega_S) on e = r - y (3); the reference
// r = W_R w, W_R = M_R/(s + omega_R) (3). Performance z = [W_S e; W_KS tau]
// with W_KS = (1/M_KS)(1 + s/omega_KS) (the seed's weight without its pole
// at c_KS omega_KS = 1e5 rad/s). The controller sees every state (joint
// positions and velocities are measured; the filters are its own) and the
// reference: u = K(phi) [x_p; x_a; x_S; r], a two-degree-of-freedom law.
//
// LMIs (bounded real lemma, common X, Y(phi) = Y0 + sum phi_j Y_j, affine):
// at every vertex of phi's box
//   [He(A X + B2 Y)  B1   (C1 X + D12 Y)^T]
//   [B1^T           -g I  0              ] < 0,  X > 0,
//   [C1 X + D12 Y    0    -g I           ]
// and the disc |lambda| < R: [-R X, A X + B2 Y; *, -R X] < 0. The LMI is
// affine in phi, so the vertices cover the box; K(phi) = Y(phi) X^-1.
#ifndef PG_CONTROLLERS_ARM_LPV_SYNTHESIS_H_
#define PG_CONTROLLERS_ARM_LPV_SYNTHESIS_H_

#include <Eigen/Core>
#include <vector>

#include "controllers/arm/lpv_pca.h"
#include "src/lmi/lmi.h"

namespace pg::arm {

// seed 004's table "Shaping filter parameters", channels q1, q2, q3~
struct LpvWeights {
  Eigen::Vector3d omega_s{0.09, 0.09, 0.1}, m_s{1e-4, 1e-4, 1e-4};
  Eigen::Vector3d omega_ks{100, 100, 100}, m_ks{1000, 500, 500};
  Eigen::Vector3d c_ks{1000, 1000, 1000};
  Eigen::Vector3d omega_r{20, 20, 20}, m_r{20, 20, 20};
};

struct LpvDesignOptions {
  LpvWeights weights;
  double actuator_tau = 1.0 / 300;  // s, torque filter
  double pole_radius = 400;         // rad/s, closed-loop poles within
  int components = 3;               // PCA components kept (the seed's 3)
  // where the vertex LMIs are imposed: the corners of phi's box, or the
  // support points of the data's phi in `hull_directions` directions (a
  // polytope inside the data's convex hull); with kDataHull the LMIs are
  // then checked at every data point, which covers the data's hull
  enum class Polytope { kBox, kDataHull } polytope = Polytope::kDataHull;
  int hull_directions = 96;
  int max_rounds = 4;     // kDataHull: solves with added violated points
  int grid_per_axis = 5;  // scheduling grid of the PCA data
  // bounds X < x_bound I and [Y0; Y1; ..]^T [Y0; ..] < y_bound I: without
  // them the feasible set has directions of zero cost (the weights' modes
  // the input cannot reach), the dual no interior point, and SDPA stalls
  double x_bound = 1e3, y_bound = 0;  // 0: no bound (scaled units)
  // numerical scaling of the LMI data (the design does not depend on it)
  double time_scale = 100;          // 1/s
  double torque_unit = 100;         // N m
  double integral_unit = 1.0 / 30;  // rad s
  lmi::SolveOptions solver;
};

inline constexpr int kAugStates = 15, kAugW = 3, kAugZ = 6;
using AugMatrix = Eigen::Matrix<double, kAugStates, kAugStates>;

struct AugmentedPlant {
  AugMatrix a;
  Eigen::Matrix<double, kAugStates, kAugW> b1;
  Eigen::Matrix<double, kAugStates, 3> b2;
  Eigen::Matrix<double, kAugZ, kAugStates> c1;
  Eigen::Matrix<double, kAugZ, 3> d12;
};
AugmentedPlant Augment(const Theta& theta, const LpvDesignOptions& o);

struct LpvDesign {
  LpvDesignOptions options;
  LpvArmConstants constants;
  PcaMapping pca;
  std::vector<Eigen::Matrix<double, 3, kAugStates>> k;  // K0, K1..Kk
  AugMatrix x;  // Lyapunov matrix X (P = X^-1)
  double gamma = 0;
  lmi::SolveResult solve;  // solver status, time, checked eigenvalues
  int vertices = 0;
  // kDataHull: largest eigenvalue of the LMIs over all data points (scaled
  // units; < 0: they hold on the data's convex hull)
  double data_worst_eigenvalue = 0;
  int data_points = 0;
  int refinement_rounds = 0;

  // phi clamped into the design box
  Eigen::VectorXd ClampedPhi(const Theta& theta) const;
  Eigen::Matrix<double, 3, kAugStates> Gain(const Eigen::VectorXd& phi) const;
  // closed loop A + B2 K(phi(theta)) of the plant at theta
  AugMatrix ClosedLoop(const Theta& theta) const;
};

// throws pg::Error when the solver finds no verified solution
LpvDesign SynthesizePolytopic(const LpvArmConstants& b,
                              const LpvDesignOptions& o = {});
// the same on a given mapping and its box (o.components unused)
LpvDesign SynthesizeOnBox(const LpvArmConstants& b, const LpvDesignOptions& o,
                          const PcaMapping& pca);

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_SYNTHESIS_H_
