#include "src/linsys/transfer_function.h"

#include <cmath>
#include <numbers>

#include "src/linsys/polynomial.h"
#include "src/sim/error.h"

namespace pg::linsys {

TransferFunction::TransferFunction(Eigen::VectorXd num, Eigen::VectorXd den) {
  if (num.size() == 0 || den.size() == 0) {
    throw pg::Error("TransferFunction: empty numerator or denominator");
  }
  if (PolyDegree(den) < 0) {
    throw pg::Error("TransferFunction: denominator is the zero polynomial");
  }
  num_ = PolyTrim(num);
  den_ = PolyTrim(den);
}

TransferFunction TransferFunction::Gain(double k) {
  return TransferFunction(Eigen::VectorXd::Constant(1, k),
                          Eigen::VectorXd::Ones(1));
}

TransferFunction TransferFunction::Integrator() {
  return TransferFunction(Eigen::VectorXd::Ones(1), Eigen::Vector2d(1.0, 0.0));
}

TransferFunction TransferFunction::Pid(double kp, double ki, double kd) {
  return TransferFunction(Eigen::Vector3d(kd, kp, ki),
                          Eigen::Vector2d(1.0, 0.0));
}

int TransferFunction::order() const { return PolyDegree(den_); }

bool TransferFunction::IsProper() const {
  return PolyDegree(num_) <= PolyDegree(den_);
}

bool TransferFunction::IsStrictlyProper() const {
  return PolyDegree(num_) < PolyDegree(den_);
}

std::complex<double> TransferFunction::Eval(std::complex<double> s) const {
  return PolyEval(num_, s) / PolyEval(den_, s);
}

std::complex<double> TransferFunction::FreqResponse(double w) const {
  return Eval(std::complex<double>(0.0, w));
}

std::vector<std::complex<double>> TransferFunction::FreqResponse(
    const std::vector<double>& w) const {
  std::vector<std::complex<double>> out;
  out.reserve(w.size());
  for (double wi : w) out.push_back(FreqResponse(wi));
  return out;
}

double TransferFunction::DcGain() const {
  const double d0 = den_[den_.size() - 1];
  if (d0 == 0.0) throw pg::Error("TransferFunction::DcGain: pole at s = 0");
  return num_[num_.size() - 1] / d0;
}

std::vector<std::complex<double>> TransferFunction::Poles() const {
  return PolyRoots(den_);
}

std::vector<std::complex<double>> TransferFunction::Zeros() const {
  return PolyRoots(num_);
}

TransferFunction TransferFunction::Normalized() const {
  const double lead = den_[0];
  return TransferFunction(num_ / lead, den_ / lead);
}

TransferFunction Series(const TransferFunction& g1,
                        const TransferFunction& g2) {
  return TransferFunction(PolyMul(g1.num(), g2.num()),
                          PolyMul(g1.den(), g2.den()));
}

TransferFunction Parallel(const TransferFunction& g1,
                          const TransferFunction& g2) {
  const Eigen::VectorXd num =
      PolyAdd(PolyMul(g1.num(), g2.den()), PolyMul(g2.num(), g1.den()));
  return TransferFunction(num, PolyMul(g1.den(), g2.den()));
}

TransferFunction Feedback(const TransferFunction& g, const TransferFunction& h,
                          int sign) {
  if (sign != 1 && sign != -1) {
    throw pg::Error("Feedback: sign must be +1 or -1, got " +
                    std::to_string(sign));
  }
  // g/(1 - sign g h) = ng dh / (dg dh - sign ng nh)
  const Eigen::VectorXd num = PolyMul(g.num(), h.den());
  const Eigen::VectorXd den =
      PolyAdd(PolyMul(g.den(), h.den()),
              -static_cast<double>(sign) * PolyMul(g.num(), h.num()));
  if (PolyDegree(den) < 0) {
    throw pg::Error("Feedback: closed loop is ill-posed (1 - sign g h = 0)");
  }
  return TransferFunction(num, den);
}

TransferFunction Differentiate(const TransferFunction& g) {
  return TransferFunction(PolyMul(g.num(), Eigen::Vector2d(1.0, 0.0)), g.den());
}

BodeData Bode(const TransferFunction& g, const std::vector<double>& w) {
  BodeData out;
  out.w = w;
  double prev = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    const std::complex<double> h = g.FreqResponse(w[i]);
    out.mag_db.push_back(20.0 * std::log10(std::abs(h)));
    double ph = std::arg(h) * 180.0 / std::numbers::pi;
    // unwrap: keep consecutive samples within 180 deg of each other
    if (i > 0) {
      while (ph - prev > 180.0) ph -= 360.0;
      while (ph - prev < -180.0) ph += 360.0;
    }
    out.phase_deg.push_back(ph);
    prev = ph;
  }
  return out;
}

std::vector<double> LogSpace(double w_min, double w_max, int n) {
  if (!(w_min > 0.0) || !(w_max > w_min) || n < 2) {
    throw pg::Error("LogSpace: need 0 < w_min < w_max and n >= 2");
  }
  std::vector<double> w(n);
  const double l0 = std::log10(w_min), l1 = std::log10(w_max);
  for (int i = 0; i < n; ++i) {
    w[i] = std::pow(10.0, l0 + (l1 - l0) * i / (n - 1));
  }
  return w;
}

}  // namespace pg::linsys
