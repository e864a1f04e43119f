// Continuous-time SISO transfer functions G(s) = num(s) / den(s).
// Conventions: coefficients highest power first (see polynomial.h); s is the
// Laplace variable in rad/s, so FreqResponse(w) takes w in rad/s. Units of
// the gain are whatever the output/input units are (e.g. deg/deg).
#ifndef PG_LINSYS_TRANSFER_FUNCTION_H_
#define PG_LINSYS_TRANSFER_FUNCTION_H_

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace pg::linsys {

class TransferFunction {
 public:
  // Leading zeros of both polynomials are trimmed. Throws pg::Error for an
  // empty or zero denominator.
  TransferFunction(Eigen::VectorXd num, Eigen::VectorXd den);

  static TransferFunction Gain(double k);
  // 1/s.
  static TransferFunction Integrator();
  // PID in parallel form kp + ki/s + kd s = (kd s^2 + kp s + ki) / s. The
  // derivative is ideal (no filter), as in the seed's analysis.
  static TransferFunction Pid(double kp, double ki, double kd);

  const Eigen::VectorXd& num() const { return num_; }
  const Eigen::VectorXd& den() const { return den_; }
  // Degree of the denominator.
  int order() const;
  bool IsProper() const;
  bool IsStrictlyProper() const;

  // G(s) at a complex point.
  std::complex<double> Eval(std::complex<double> s) const;
  // G(jw), w in rad/s.
  std::complex<double> FreqResponse(double w) const;
  std::vector<std::complex<double>> FreqResponse(
      const std::vector<double>& w) const;
  // G(0). Throws pg::Error if G has a pole at s = 0.
  double DcGain() const;

  std::vector<std::complex<double>> Poles() const;
  std::vector<std::complex<double>> Zeros() const;

  // Same G with a monic denominator (MATLAB's display form).
  TransferFunction Normalized() const;

 private:
  Eigen::VectorXd num_;
  Eigen::VectorXd den_;
};

// g2 * g1 (signal passes g1 first, then g2).
TransferFunction Series(const TransferFunction& g1, const TransferFunction& g2);
// g1 + g2.
TransferFunction Parallel(const TransferFunction& g1,
                          const TransferFunction& g2);
// Closed loop of forward path g and feedback path h with feedback sign
// `sign` (-1: negative feedback, +1: positive): g / (1 - sign * g * h).
// No pole-zero cancellation is attempted.
TransferFunction Feedback(const TransferFunction& g, const TransferFunction& h,
                          int sign = -1);

// s * G(s), e.g. a rate output from an angle transfer function.
TransferFunction Differentiate(const TransferFunction& g);

// Magnitude in dB and phase in degrees (unwrapped along w) of G(jw).
struct BodeData {
  std::vector<double> w;          // rad/s
  std::vector<double> mag_db;     // 20 log10 |G(jw)|
  std::vector<double> phase_deg;  // unwrapped, starting in (-180, 180]
};
BodeData Bode(const TransferFunction& g, const std::vector<double>& w);

// n points log-spaced from w_min to w_max (rad/s), inclusive.
std::vector<double> LogSpace(double w_min, double w_max, int n);

}  // namespace pg::linsys

#endif  // PG_LINSYS_TRANSFER_FUNCTION_H_
