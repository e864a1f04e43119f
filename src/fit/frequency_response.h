// Empirical frequency response of a sampled input/output record (e.g. a
// chirp experiment), for fitting models in the frequency domain.
#ifndef PG_FIT_FREQUENCY_RESPONSE_H_
#define PG_FIT_FREQUENCY_RESPONSE_H_

#include <vector>

namespace pg::fit {

struct FrequencyPoint {
  double w = 0.0;   // rad/s
  double re = 0.0;  // G(jw) = re + j im [output unit / input unit]
  double im = 0.0;
  double sigma = 0.0;  // standard deviation of re and of im
  double Magnitude() const;
  double PhaseRad() const;  // in (-pi, pi]
};

// G(jw) = Y(w) / U(w) with Y(w) = sum_i y_i e^(-j w t_i) dt (the same for
// U), at each w in `w_rad_s`. Exact for a linear system when the record
// starts at rest and lasts until the response has died out (input and
// output zero at both ends). `t` must be uniformly spaced. `sigma_y` is the
// standard deviation of white noise on y; each point's sigma is that noise
// carried through the transform: sigma_y sqrt(N / 2) dt / |U(w)|.
std::vector<FrequencyPoint> EmpiricalFrequencyResponse(
    const std::vector<double>& t, const std::vector<double>& u,
    const std::vector<double>& y, const std::vector<double>& w_rad_s,
    double sigma_y);

// n frequencies spaced logarithmically from w_lo to w_hi [rad/s].
std::vector<double> LogSpace(double w_lo, double w_hi, int n);

}  // namespace pg::fit

#endif  // PG_FIT_FREQUENCY_RESPONSE_H_
