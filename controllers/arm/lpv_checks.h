// Checks of an LPV design on the full (not PCA-reduced) model: frozen
// closed-loop eigenvalues, the common Lyapunov function along parameter
// values, and the frozen L2 (H-infinity) gain from w to z against gamma.
#ifndef PG_CONTROLLERS_ARM_LPV_CHECKS_H_
#define PG_CONTROLLERS_ARM_LPV_CHECKS_H_

#include <vector>

#include "controllers/arm/lpv_synthesis.h"

namespace pg::arm {

// largest real part and modulus of the closed loop's eigenvalues (1/s)
struct FrozenPoles {
  double max_real = 0, max_abs = 0;
};
FrozenPoles ClosedLoopPoles(const LpvDesign& d, const Theta& theta);

// largest eigenvalue of P A + A^T P (P = X^-1 of the design, A the closed
// loop at theta), divided by the largest eigenvalue of P: negative means the
// design's Lyapunov function decreases at this parameter value (1/s)
double LyapunovRate(const LpvDesign& d, const Theta& theta);

// largest singular value of T_wz(j omega), z = [W_S e; W_KS tau], at each
// frequency (rad/s)
std::vector<double> SigmaMax(const LpvDesign& d, const Theta& theta,
                             const std::vector<double>& omega);
// log-spaced frequencies from lo to hi (rad/s)
std::vector<double> LogFrequencies(double lo, double hi, int n);

// scheduling points of a grid with `per_axis` values per axis
std::vector<Vector5> SchedulingGrid(const SchedulingBounds& b, int per_axis);

}  // namespace pg::arm

#endif  // PG_CONTROLLERS_ARM_LPV_CHECKS_H_
