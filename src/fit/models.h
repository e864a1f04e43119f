// Step and frequency responses of the low-order models used to identify
// closed loops and actuators. Templated on the scalar so that Ceres jets
// (automatic derivatives) pass through; angles in radians, time in seconds,
// frequencies in rad/s.
//
//   first order   G1(s) = K / (tau s + 1)
//   second order  G2(s) = K wn^2 / (s^2 + 2 zeta wn s + wn^2)
//   either with a pure delay e^(-d s).
#ifndef PG_FIT_MODELS_H_
#define PG_FIT_MODELS_H_

#include <cmath>
#include <numbers>

namespace pg::fit {

// Unit step response of 1 / (tau s + 1) at time t after the step (0 for
// t <= 0).
template <typename T>
T FirstOrderUnitStep(const T& t, const T& tau) {
  using std::exp;
  if (!(t > T(0.0))) return T(0.0);
  return T(1.0) - exp(-t / tau);
}

// Unit step response of wn^2 / (s^2 + 2 zeta wn s + wn^2) at time t after
// the step, for any zeta >= 0 (under-, critically and over-damped, smooth
// across zeta = 1).
template <typename T>
T SecondOrderUnitStep(const T& t, const T& wn, const T& zeta) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  if (!(t > T(0.0))) return T(0.0);
  const T sigma = zeta * wn;
  // q = wd^2 (negative when over-damped)
  const T q = wn * wn * (T(1.0) - zeta * zeta);
  if (q > T(1e-12)) {
    const T wd = sqrt(q);
    return T(1.0) - exp(-sigma * t) * (cos(wd * t) + sigma * sin(wd * t) / wd);
  }
  if (q < T(-1e-12)) {
    // over-damped: two real poles; written with decaying exponentials only
    // (cosh and sinh overflow for large wn t)
    const T wh = sqrt(-q);
    const T slow = exp((wh - sigma) * t), fast = exp(-(wh + sigma) * t);
    return T(1.0) -
           (T(0.5) * (slow + fast) + sigma * (slow - fast) / (T(2.0) * wh));
  }
  // critically damped: the limits of both forms, first order in q
  const T c = T(1.0) - q * t * t / T(2.0);
  const T s = t * (T(1.0) - q * t * t / T(6.0));
  return T(1.0) - exp(-sigma * t) * (c + sigma * s);
}

// Frequency response of K e^(-j w d) / (tau j w + 1): real and imaginary part.
template <typename T>
void FirstOrderFrequency(double w, const T& k, const T& tau, const T& delay,
                         T* re, T* im) {
  using std::cos;
  using std::sin;
  // K / (1 + j w tau) = K (1 - j w tau) / (1 + w^2 tau^2)
  const T den = T(1.0) + T(w * w) * tau * tau;
  const T gr = k / den;
  const T gi = -k * T(w) * tau / den;
  const T cr = cos(T(w) * delay), ci = -sin(T(w) * delay);
  *re = gr * cr - gi * ci;
  *im = gr * ci + gi * cr;
}

// Frequency response of K wn^2 e^(-j w d) / (wn^2 - w^2 + 2 j zeta wn w).
template <typename T>
void SecondOrderFrequency(double w, const T& k, const T& wn, const T& zeta,
                          const T& delay, T* re, T* im) {
  using std::cos;
  using std::sin;
  const T a = wn * wn - T(w * w);
  const T b = T(2.0) * zeta * wn * T(w);
  const T den = a * a + b * b;
  const T num = k * wn * wn;
  const T gr = num * a / den;
  const T gi = -num * b / den;
  const T cr = cos(T(w) * delay), ci = -sin(T(w) * delay);
  *re = gr * cr - gi * ci;
  *im = gr * ci + gi * cr;
}

// Classic step-response figures of the second-order model (no delay).
// Percent overshoot for zeta < 1 (0 otherwise).
inline double SecondOrderOvershootPct(double zeta) {
  if (zeta >= 1.0) return 0.0;
  return 100.0 *
         std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
}

}  // namespace pg::fit

#endif  // PG_FIT_MODELS_H_
