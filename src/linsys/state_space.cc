#include "src/linsys/state_space.h"

#include <cmath>
#include <numbers>
#include <string>

#include "src/linsys/discretize.h"
#include "src/linsys/polynomial.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

std::string Dims(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

// characteristic polynomial det(sI - M), monic, highest power first
Eigen::VectorXd CharPoly(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return Eigen::VectorXd::Ones(1);
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  if (es.info() != Eigen::Success) {
    throw pg::Error("CharPoly: eigenvalue iteration did not converge");
  }
  const Eigen::VectorXcd ev = es.eigenvalues();
  return PolyFromRoots(
      std::vector<std::complex<double>>(ev.data(), ev.data() + ev.size()));
}

}  // namespace

void StateSpace::Validate() const {
  const Eigen::Index n = a.rows();
  if (a.cols() != n) throw pg::Error("StateSpace: A is " + Dims(a));
  if (b.rows() != n)
    throw pg::Error("StateSpace: B is " + Dims(b) + " but A is " + Dims(a));
  if (c.cols() != n)
    throw pg::Error("StateSpace: C is " + Dims(c) + " but A is " + Dims(a));
  if (d.rows() != c.rows() || d.cols() != b.cols()) {
    throw pg::Error("StateSpace: D is " + Dims(d) + ", expected " +
                    std::to_string(c.rows()) + "x" + std::to_string(b.cols()));
  }
  if (ts < 0.0) throw pg::Error("StateSpace: negative sample time");
}

StateSpace ControllableCanonical(const TransferFunction& g) {
  if (!g.IsProper()) throw pg::Error("ControllableCanonical: improper G");
  const TransferFunction gn = g.Normalized();
  const int n = gn.order();
  // pad the numerator to n + 1 coefficients
  Eigen::VectorXd num = Eigen::VectorXd::Zero(n + 1);
  num.tail(gn.num().size()) = gn.num();
  const Eigen::VectorXd& den = gn.den();
  StateSpace sys;
  sys.a = Eigen::MatrixXd::Zero(n, n);
  sys.b = Eigen::MatrixXd::Zero(n, 1);
  sys.c = Eigen::MatrixXd::Zero(1, n);
  sys.d = Eigen::MatrixXd::Constant(1, 1, num[0]);
  if (n > 0) {
    sys.a.row(0) = -den.tail(n).transpose();
    if (n > 1) sys.a.bottomLeftCorner(n - 1, n - 1).setIdentity();
    sys.b(0, 0) = 1.0;
    sys.c.row(0) = (num.tail(n) - num[0] * den.tail(n)).transpose();
  }
  return sys;
}

TransferFunction ToTransferFunction(const StateSpace& sys, int out, int in) {
  sys.Validate();
  if (out < 0 || out >= sys.outputs() || in < 0 || in >= sys.inputs()) {
    throw pg::Error("ToTransferFunction: channel out of range");
  }
  const Eigen::MatrixXd b = sys.b.col(in);
  const Eigen::MatrixXd c = sys.c.row(out);
  const double d = sys.d(out, in);
  // det(sI - A + BC) = det(sI - A) (1 + C (sI - A)^-1 B)
  const Eigen::VectorXd den = CharPoly(sys.a);
  const Eigen::VectorXd num = PolyAdd(CharPoly(sys.a - b * c) - den, d * den);
  return TransferFunction(PolyTrim(num, 1e-13), den);
}

StateSpace Series(const StateSpace& sys1, const StateSpace& sys2) {
  sys1.Validate();
  sys2.Validate();
  if (sys2.inputs() != sys1.outputs()) {
    throw pg::Error("Series: sys1 has " + std::to_string(sys1.outputs()) +
                    " outputs but sys2 has " + std::to_string(sys2.inputs()) +
                    " inputs");
  }
  const int n1 = sys1.states(), n2 = sys2.states();
  StateSpace out;
  out.a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  out.a.topLeftCorner(n1, n1) = sys1.a;
  out.a.bottomLeftCorner(n2, n1) = sys2.b * sys1.c;
  out.a.bottomRightCorner(n2, n2) = sys2.a;
  out.b.resize(n1 + n2, sys1.inputs());
  out.b << sys1.b, sys2.b * sys1.d;
  out.c.resize(sys2.outputs(), n1 + n2);
  out.c << sys2.d * sys1.c, sys2.c;
  out.d = sys2.d * sys1.d;
  out.ts = sys1.ts;
  return out;
}

StateSpace Feedback(const StateSpace& sys, const StateSpace& fb, int sign) {
  sys.Validate();
  fb.Validate();
  if (sign != 1 && sign != -1) throw pg::Error("Feedback: sign must be +-1");
  if (fb.inputs() != sys.outputs() || fb.outputs() != sys.inputs()) {
    throw pg::Error("Feedback: feedback dimensions do not match the plant");
  }
  const double sg = sign;
  const int n1 = sys.states(), n2 = fb.states();
  const int m = sys.inputs(), p = sys.outputs();
  // u = v + sg y2, y2 = C2 x2 + D2 y, y = C1 x1 + D1 u
  const Eigen::MatrixXd e = Eigen::MatrixXd::Identity(m, m) - sg * fb.d * sys.d;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(e);
  if (!lu.isInvertible()) throw pg::Error("Feedback: algebraic loop singular");
  const Eigen::MatrixXd ei = lu.inverse();
  // u = ei (v + sg (C2 x2 + D2 C1 x1))
  const Eigen::MatrixXd ux1 = ei * (sg * fb.d * sys.c);
  const Eigen::MatrixXd ux2 = ei * (sg * fb.c);
  const Eigen::MatrixXd uv = ei;
  const Eigen::MatrixXd yx1 = sys.c + sys.d * ux1;
  const Eigen::MatrixXd yx2 = sys.d * ux2;
  const Eigen::MatrixXd yv = sys.d * uv;
  StateSpace out;
  out.a.resize(n1 + n2, n1 + n2);
  out.a << sys.a + sys.b * ux1, sys.b * ux2, fb.b * yx1, fb.a + fb.b * yx2;
  out.b.resize(n1 + n2, m);
  out.b << sys.b * uv, fb.b * yv;
  out.c.resize(p, n1 + n2);
  out.c << yx1, yx2;
  out.d = yv;
  out.ts = sys.ts;
  return out;
}

StateSpace StaticGain(const Eigen::MatrixXd& k) {
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(0, 0);
  s.b = Eigen::MatrixXd::Zero(0, k.cols());
  s.c = Eigen::MatrixXd::Zero(k.rows(), 0);
  s.d = k;
  return s;
}

StateSpace Similarity(const StateSpace& sys, const Eigen::MatrixXd& t) {
  sys.Validate();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(t);
  if (t.rows() != sys.states() || !lu.isInvertible()) {
    throw pg::Error("Similarity: T must be an invertible n x n matrix");
  }
  StateSpace out = sys;
  out.a = lu.solve(sys.a * t);
  out.b = lu.solve(sys.b);
  out.c = sys.c * t;
  return out;
}

Eigen::MatrixXd DcGain(const StateSpace& sys) {
  sys.Validate();
  const int n = sys.states();
  const Eigen::MatrixXd m =
      sys.is_discrete()
          ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n) - sys.a)
          : Eigen::MatrixXd(-sys.a);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (n > 0 && !lu.isInvertible()) {
    throw pg::Error("DcGain: system has a pole at s = 0 (z = 1)");
  }
  if (n == 0) return sys.d;
  return sys.d + sys.c * lu.solve(sys.b);
}

Eigen::VectorXcd Poles(const StateSpace& sys) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(sys.a, false);
  return es.eigenvalues();
}

bool IsStable(const StateSpace& sys) {
  const Eigen::VectorXcd p = Poles(sys);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (sys.is_discrete() ? std::abs(p[i]) >= 1.0 : p[i].real() >= 0.0) {
      return false;
    }
  }
  return true;
}

std::vector<Eigen::MatrixXcd> FreqResponse(const StateSpace& sys,
                                           const std::vector<double>& w) {
  sys.Validate();
  const int n = sys.states();
  const Eigen::MatrixXcd a = sys.a.cast<std::complex<double>>();
  const Eigen::MatrixXcd b = sys.b.cast<std::complex<double>>();
  std::vector<Eigen::MatrixXcd> out;
  for (double wi : w) {
    // evaluation point jw or e^{jw ts}
    const std::complex<double> s =
        sys.is_discrete() ? std::exp(std::complex<double>(0.0, wi * sys.ts))
                          : std::complex<double>(0.0, wi);
    const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - a;
    out.push_back(sys.c * m.partialPivLu().solve(b) + sys.d);
  }
  return out;
}

BodeData Bode(const StateSpace& sys, const std::vector<double>& w, int out,
              int in) {
  const std::vector<Eigen::MatrixXcd> h = FreqResponse(sys, w);
  BodeData bd;
  bd.w = w;
  double prev = 0.0;
  for (size_t i = 0; i < h.size(); ++i) {
    const std::complex<double> hi = h[i](out, in);
    bd.mag_db.push_back(20.0 * std::log10(std::abs(hi)));
    double ph = std::arg(hi) * 180.0 / std::numbers::pi;
    if (i > 0) {
      while (ph - prev > 180.0) ph -= 360.0;
      while (ph - prev < -180.0) ph += 360.0;
    }
    bd.phase_deg.push_back(ph);
    prev = ph;
  }
  return bd;
}

StepData StepResponse(const StateSpace& sys, double t_final, double dt,
                      int in) {
  sys.Validate();
  if (in < 0 || in >= sys.inputs()) throw pg::Error("StepResponse: bad input");
  const StateSpace sd = sys.is_discrete() ? sys : DiscretizeZoh(sys, dt);
  const int steps = static_cast<int>(std::lround(t_final / sd.ts));
  if (steps < 1) throw pg::Error("StepResponse: t_final shorter than dt");
  StepData out;
  out.y.resize(steps + 1, sys.outputs());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states());
  // y[k] = C x[k] + D, x[k+1] = Ad x[k] + Bd
  for (int k = 0; k <= steps; ++k) {
    out.t.push_back(k * sd.ts);
    out.y.row(k) = (sd.c * x + sd.d.col(in)).transpose();
    x = sd.a * x + sd.b.col(in);
  }
  return out;
}

Eigen::VectorXd StepValueAt(const StateSpace& sys, double t, int in) {
  if (sys.is_discrete()) throw pg::Error("StepValueAt: continuous only");
  if (t < 0.0) throw pg::Error("StepValueAt: negative time");
  if (t == 0.0) return sys.d.col(in);
  const StateSpace sd = DiscretizeZoh(sys, t);
  return sd.c * sd.b.col(in) + sd.d.col(in);
}

}  // namespace pg::linsys
