#include "controllers/payload/coupled_model.h"

#include <algorithm>
#include <cmath>

namespace pg::payload {

CoupledModel CoupledModel::From(const CoupledBody& b, int quads) {
  CoupledModel m;
  m.mass_kg = b.mass_kg;
  m.inertia_kg_m2 = b.inertia_kg_m2;
  m.rotor_inertia_kg_m2 = b.rotor_inertia_kg_m2 * quads;
  return m;
}

namespace {

// What Derivative and Jacobian share: the inertia ratios of eq. (1), the
// trigonometry of the attitude, the body rates and the thrust per mass.
struct Terms {
  std::array<double, 3> in;
  double a1, a2, a3, jr, cf, sf, ct, st, cp, sp, p, q, r, t;
};

Terms Evaluate(const CoupledModel& m, const Vec12& x, const Vec4& u) {
  const auto& in = m.inertia_kg_m2;
  return {in,
          (in[1] - in[2]) / in[0],
          (in[0] - in[1]) / in[2],
          (in[2] - in[0]) / in[1],
          m.rotor_inertia_kg_m2,
          std::cos(x[kPhi]),
          std::sin(x[kPhi]),
          std::cos(x[kTheta]),
          std::sin(x[kTheta]),
          std::cos(x[kPsi]),
          std::sin(x[kPsi]),
          x[kDPhi],
          x[kDTheta],
          x[kDPsi],
          u[0] / m.mass_kg};
}

}  // namespace

Vec12 CoupledModel::Derivative(const Vec12& x, const Vec4& u, double omega_res,
                               const Eigen::Matrix<double, 6, 1>& w) const {
  const Terms k = Evaluate(*this, x, u);
  const auto& in = k.in;
  const double a1 = k.a1, a2 = k.a2, a3 = k.a3, jr = k.jr, t = k.t;
  const double cf = k.cf, sf = k.sf, ct = k.ct, st = k.st, cp = k.cp, sp = k.sp;
  const double p = k.p, q = k.q, r = k.r;
  Vec12 d;
  d[kPhi] = p;
  d[kDPhi] = q * r * a1 + jr / in[0] * q * omega_res + u[1] / in[0] + w[3];
  d[kTheta] = q;
  d[kDTheta] = p * r * a3 - jr / in[1] * p * omega_res + u[2] / in[1] + w[4];
  d[kPsi] = r;
  d[kDPsi] = p * q * a2 + u[3] / in[2] + w[5];
  d[kX] = x[kDX];
  d[kDX] = (cf * st * cp + sf * sp) * t + w[0];
  d[kY] = x[kDY];
  d[kDY] = (cf * st * sp - sf * cp) * t + w[1];
  d[kZ] = x[kDZ];
  d[kDZ] = -gravity_m_s2 + cf * ct * t + w[2];
  return d;
}

Mat12 CoupledModel::Jacobian(const Vec12& x, const Vec4& u,
                             double omega_res) const {
  const Terms k = Evaluate(*this, x, u);
  const auto& in = k.in;
  const double a1 = k.a1, a2 = k.a2, a3 = k.a3, jr = k.jr, t = k.t;
  const double cf = k.cf, sf = k.sf, ct = k.ct, st = k.st, cp = k.cp, sp = k.sp;
  const double p = k.p, q = k.q, r = k.r;
  Mat12 f = Mat12::Zero();
  for (int i : {kPhi, kTheta, kPsi, kX, kY, kZ}) f(i, i + 1) = 1;
  f(kDPhi, kDTheta) = r * a1 + jr / in[0] * omega_res;
  f(kDPhi, kDPsi) = q * a1;
  f(kDTheta, kDPhi) = r * a3 - jr / in[1] * omega_res;
  f(kDTheta, kDPsi) = p * a3;
  f(kDPsi, kDPhi) = q * a2;
  f(kDPsi, kDTheta) = p * a2;
  f(kDX, kPhi) = (-sf * st * cp + cf * sp) * t;
  f(kDX, kTheta) = cf * ct * cp * t;
  f(kDX, kPsi) = (-cf * st * sp + sf * cp) * t;
  f(kDY, kPhi) = (-sf * st * sp - cf * cp) * t;
  f(kDY, kTheta) = cf * ct * sp * t;
  f(kDY, kPsi) = (cf * st * cp + sf * sp) * t;
  f(kDZ, kPhi) = -sf * ct * t;
  f(kDZ, kTheta) = -cf * st * t;
  return f;
}

Mat12 CoupledModel::JacobianTimes(const Vec12& x, const Vec4& u,
                                  double omega_res, const Mat12& p) const {
  const Mat12 f = Jacobian(x, u, omega_res);
  Mat12 out;
  for (int i : {kPhi, kTheta, kPsi, kX, kY, kZ}) out.row(i) = p.row(i + 1);
  const int rot[3] = {kDPhi, kDTheta, kDPsi};
  for (int i : rot) {
    out.row(i) = f(i, kDPhi) * p.row(kDPhi) + f(i, kDTheta) * p.row(kDTheta) +
                 f(i, kDPsi) * p.row(kDPsi);
  }
  for (int i : {kDX, kDY, kDZ}) {
    out.row(i) = f(i, kPhi) * p.row(kPhi) + f(i, kTheta) * p.row(kTheta) +
                 f(i, kPsi) * p.row(kPsi);
  }
  return out;
}

Vec4 WrenchFromRotorSpeeds(const QuadParams& q,
                           const std::array<double, 4>& w) {
  const double b = q.thrust_factor_n_s2, d = q.DragFactor(), l = q.arm_m;
  const double s1 = w[0] * w[0], s2 = w[1] * w[1], s3 = w[2] * w[2],
               s4 = w[3] * w[3];
  return {b * (s1 + s2 + s3 + s4), l * b * (s1 - s3), l * b * (s4 - s2),
          d * (-s1 + s2 - s3 + s4)};
}

std::array<double, 4> RotorSpeedsForWrench(const QuadParams& q, const Vec4& u) {
  const double b = q.thrust_factor_n_s2, d = q.DragFactor(), l = q.arm_m;
  const double lo = q.rotor_min_rad_s * q.rotor_min_rad_s;
  const double hi = q.rotor_max_rad_s * q.rotor_max_rad_s;
  // thrust, roll and pitch first (Omega^2 of each rotor)
  const double mean = 0.25 * u[0] / b;
  const double roll = 0.5 * u[1] / (l * b), pitch = 0.5 * u[2] / (l * b);
  std::array<double, 4> dev = {roll, -pitch, -roll, pitch};
  const double span = 2 * std::max(std::abs(roll), std::abs(pitch));
  const double scale = span > hi - lo ? (hi - lo) / span : 1.0;
  double lo_dev = 0, hi_dev = 0;
  for (double& v : dev) {
    v *= scale;
    lo_dev = std::min(lo_dev, v);
    hi_dev = std::max(hi_dev, v);
  }
  // the collective moves until roll and pitch fit
  const double base = std::clamp(mean, lo - lo_dev, hi - hi_dev);
  // then as much of the yaw moment as fits: rotors 2, 4 add, 1, 3 remove
  double yaw = 0.25 * u[3] / d;
  const double sign[4] = {-1, 1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    const double v = base + dev[i];
    const double room = sign[i] * yaw > 0 ? hi - v : v - lo;
    if (std::abs(yaw) > room) yaw = std::copysign(std::max(0.0, room), yaw);
  }
  std::array<double, 4> w{};
  for (int i = 0; i < 4; ++i) {
    w[i] = std::sqrt(std::clamp(base + dev[i] + sign[i] * yaw, lo, hi));
  }
  return w;
}

}  // namespace pg::payload
