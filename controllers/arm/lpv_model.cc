#include "controllers/arm/lpv_model.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "controllers/arm/dynamics.h"
#include "src/sim/random.h"

namespace pg::arm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double Sinc(double x) {
  return std::abs(x) < 1e-8 ? 1.0 - x * x / 6 : std::sin(x) / x;
}

// least squares with the largest absolute residual
Eigen::VectorXd Fit(const Eigen::MatrixXd& a, const Eigen::VectorXd& y,
                    double* residual) {
  const Eigen::VectorXd beta = a.colPivHouseholderQr().solve(y);
  *residual = std::max(*residual, (a * beta - y).cwiseAbs().maxCoeff());
  return beta;
}

}  // namespace

LpvArmConstants IdentifyLpvConstants(const mjModel* m,
                                     const Eigen::Vector3d& wrist,
                                     int samples) {
  ArmDynamics dyn(m);
  const ArmModel& arm = dyn.arm();
  Rng rng(20260415);
  Eigen::MatrixXd a11(samples, 4), a23(samples, 2), a2(samples, 1),
      a3(samples, 1);
  Eigen::VectorXd y11(samples), y22(samples), y33(samples), y23(samples),
      yg2(samples), yg3(samples);
  double off = 0;  // M12, M13 (zero in the model)
  for (int k = 0; k < samples; ++k) {
    ArmVector q = ArmVector::Zero();
    for (int i = 0; i < 3; ++i) q[i] = rng.Uniform(arm.q_min[i], arm.q_max[i]);
    q.tail<3>() = wrist;
    ArmMatrix mass;
    ArmVector bias;
    dyn.Evaluate(q, ArmVector::Zero(), &mass, &bias);
    // p = T q: q3 = q3~ - q2, so M_p = T^T M T with T = dq/dp
    Eigen::Matrix3d t;
    t << 1, 0, 0, 0, 1, 0, 0, -1, 1;
    const Eigen::Matrix3d mp = t.transpose() * mass.topLeftCorner<3, 3>() * t;
    const Eigen::Vector3d gp = t.transpose() * bias.head<3>();
    const double q2 = q[1], q3t = q[1] + q[2];
    a11.row(k) << 1, std::pow(std::cos(q2), 2), std::pow(std::cos(q3t), 2),
        std::sin(q2) * std::sin(q3t);
    a23.row(k) << 1, std::cos(q2 - q3t);
    a2(k, 0) = -std::sin(q2);
    a3(k, 0) = -std::sin(q3t);
    y11[k] = mp(0, 0);
    y22[k] = mp(1, 1);
    y33[k] = mp(2, 2);
    y23[k] = mp(1, 2);
    yg2[k] = gp[1];
    yg3[k] = gp[2];
    off = std::max(
        {off, std::abs(mp(0, 1)), std::abs(mp(0, 2)), std::abs(gp[0])});
  }
  LpvArmConstants b;
  double rm = off, rg = 0;
  const Eigen::VectorXd c11 = Fit(a11, y11, &rm);
  b.b5 = c11[0];
  b.b6 = c11[1];
  b.b7 = c11[2];
  b.b3 = c11[3];
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(samples);
  b.m22 = Fit(ones, y22, &rm)[0];
  b.m33 = Fit(ones, y33, &rm)[0];
  const Eigen::VectorXd c23 = Fit(a23, y23, &rm);
  b.m23 = c23[0];
  b.a23 = c23[1];
  b.g2 = Fit(a2, yg2, &rg)[0];
  b.g3 = Fit(a3, yg3, &rg)[0];
  b.d1 = arm.damping[0];
  b.d2 = arm.damping[1];
  b.d3 = arm.damping[2];
  b.mass_residual = rm;
  b.gravity_residual = rg;
  return b;
}

SchedulingBounds SchedulingBounds::Seed() {
  SchedulingBounds s;
  s.lo << -90 * kDeg, -190 * kDeg, -180 * kDeg, -180 * kDeg, -360 * kDeg;
  s.hi << 90 * kDeg, 135 * kDeg, 180 * kDeg, 180 * kDeg, 360 * kDeg;
  return s;
}

Vector9 LftParameters(const Vector5& rho) {
  Vector9 d;
  d << std::cos(rho[0]), std::cos(rho[1]), std::sin(rho[0]), std::sin(rho[1]),
      rho[2], rho[3], rho[4], Sinc(rho[0]), Sinc(rho[1]);
  return d;
}

Theta AffineParameters(const LpvArmConstants& b, const Vector5& rho) {
  const Vector9 d = LftParameters(rho);
  const double d1 = d[0], d2 = d[1], d3 = d[2], d4 = d[3];
  const double m11 = b.b5 + b.b6 * d1 * d1 + b.b7 * d2 * d2 + b.b3 * d3 * d4;
  // dM11/dq2 and dM11/dq3~
  const double m11_2 = -2 * b.b6 * d1 * d3 + b.b3 * d1 * d4;
  const double m11_3 = -2 * b.b7 * d2 * d4 + b.b3 * d3 * d2;
  const double c = d1 * d2 + d3 * d4;  // cos(q2 - q3~)
  const double s = d3 * d2 - d1 * d4;  // sin(q2 - q3~)
  const double m23 = b.m23 + b.a23 * c;
  Eigen::Matrix2d minv;
  minv << b.m33, -m23, -m23, b.m22;
  minv /= b.m22 * b.m33 - m23 * m23;
  // Coriolis and centrifugal terms factored onto [qd1, qd2, qd3~] (seed's
  // split), plus damping in p coordinates, plus gravity as sinc . q
  Eigen::Matrix<double, 2, 5> n;
  n << -b.g2 * d[7], 0, -0.5 * m11_2 * d[4], b.d2 + b.d3,
      b.a23 * s * d[6] - b.d3,  //
      0, -b.g3 * d[8], -0.5 * m11_3 * d[4], -b.a23 * s * d[5] - b.d3, b.d3;
  const Eigen::Matrix<double, 2, 5> rows = -minv * n;
  Eigen::Matrix2d tin;
  tin << 1, -1, 0, 1;  // torques on p2, p3 from tau2, tau3
  const Eigen::Matrix2d bb = minv * tin;
  Theta th;
  th[0] = -(b.d1 + m11_2 * d[5] + m11_3 * d[6]) / m11;
  for (int j = 0; j < 5; ++j) {
    th[1 + j] = rows(0, j);
    th[6 + j] = rows(1, j);
  }
  th[11] = 1 / m11;
  th[12] = bb(0, 0);
  th[13] = bb(0, 1);
  th[14] = bb(1, 0);
  th[15] = bb(1, 1);
  return th;
}

Matrix6 StateMatrix(const Theta& th) {
  Matrix6 a = Matrix6::Zero();
  a.topRightCorner<3, 3>().setIdentity();
  a(3, 3) = th[0];
  for (int j = 0; j < 5; ++j) {
    a(4, 1 + j) = th[1 + j];
    a(5, 1 + j) = th[6 + j];
  }
  return a;
}

Matrix63 InputMatrix(const Theta& th) {
  Matrix63 b = Matrix63::Zero();
  b(3, 0) = th[11];
  b(4, 1) = th[12];
  b(4, 2) = th[13];
  b(5, 1) = th[14];
  b(5, 2) = th[15];
  return b;
}

Vector6 LpvState(const JointState& s) {
  Vector6 x;
  x << s.q[0], s.q[1], s.q[1] + s.q[2], s.qd[0], s.qd[1], s.qd[1] + s.qd[2];
  return x;
}

Vector6 LpvDerivative(const LpvArmConstants& b, const Vector6& x,
                      const Eigen::Vector3d& u) {
  const Vector5 rho = x.tail<5>();
  const Theta th = AffineParameters(b, rho);
  return StateMatrix(th) * x + InputMatrix(th) * u;
}

}  // namespace pg::arm
