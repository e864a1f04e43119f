// Linear time-invariant state-space systems
//   continuous (ts == 0):  x' = A x + B u,        y = C x + D u
//   discrete   (ts  > 0):  x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]
// Time in seconds, frequency in rad/s. States, inputs and outputs carry the
// units of whatever model built them (the attitude chain uses degrees).
#ifndef PG_LINSYS_STATE_SPACE_H_
#define PG_LINSYS_STATE_SPACE_H_

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "src/linsys/transfer_function.h"

namespace pg::linsys {

struct StateSpace {
  Eigen::MatrixXd a;  // n x n
  Eigen::MatrixXd b;  // n x m
  Eigen::MatrixXd c;  // p x n
  Eigen::MatrixXd d;  // p x m
  double ts = 0.0;    // sample time in s; 0 means continuous time

  int states() const { return static_cast<int>(a.rows()); }
  int inputs() const { return static_cast<int>(b.cols()); }
  int outputs() const { return static_cast<int>(c.rows()); }
  bool is_discrete() const { return ts > 0.0; }
  // Throws pg::Error naming the first inconsistent dimension.
  void Validate() const;
};

// Controllable canonical (companion) form, as MATLAB's tf2ss: for a monic
// den s^n + a1 s^(n-1) + ... + an,
//   A = [-a1 -a2 ... -an; 1 0 ... 0; ...; 0 ... 1 0], B = e1,
//   C = (b1 - b0 a1, ..., bn - b0 an), D = b0,
// where num is padded to degree n. Throws for an improper G.
StateSpace ControllableCanonical(const TransferFunction& g);

// Transfer function of output `out` / input `in` of a continuous system:
// den = det(sI - A), num = det(sI - A + B C) - det(sI - A) + D det(sI - A).
TransferFunction ToTransferFunction(const StateSpace& sys, int out = 0,
                                    int in = 0);

// sys2 after sys1 (u -> sys1 -> sys2 -> y); state is (x1, x2).
StateSpace Series(const StateSpace& sys1, const StateSpace& sys2);
// Closed loop u = v + sign * y_fb with y_fb = fb(y): forward `sys`, feedback
// `fb` (sign -1: negative feedback). Throws if I - sign D Dfb is singular.
StateSpace Feedback(const StateSpace& sys, const StateSpace& fb, int sign = -1);
// Static gain as a 0-state system.
StateSpace StaticGain(const Eigen::MatrixXd& k);

// Change of coordinates x = T z: (T^-1 A T, T^-1 B, C T, D).
StateSpace Similarity(const StateSpace& sys, const Eigen::MatrixXd& t);

// Steady-state gain: D - C A^-1 B (continuous), D + C (I - A)^-1 B (discrete).
Eigen::MatrixXd DcGain(const StateSpace& sys);
// Eigenvalues of A.
Eigen::VectorXcd Poles(const StateSpace& sys);
bool IsStable(const StateSpace& sys);

// C (jw I - A)^-1 B + D (continuous) or C (e^{jw ts} I - A)^-1 B + D
// (discrete), w in rad/s; one p x m matrix per frequency.
std::vector<Eigen::MatrixXcd> FreqResponse(const StateSpace& sys,
                                           const std::vector<double>& w);
// Bode data of one channel (see transfer_function.h).
BodeData Bode(const StateSpace& sys, const std::vector<double>& w, int out = 0,
              int in = 0);

// Unit step on input `in` from x(0) = 0, sampled every dt s up to t_final
// (inclusive, rounded to whole steps). A continuous system is discretised
// exactly by ZOH (a step is piecewise constant, so the samples are exact);
// a discrete system uses its own ts and ignores dt.
struct StepData {
  std::vector<double> t;  // s
  Eigen::MatrixXd y;      // t.size() x outputs
};
StepData StepResponse(const StateSpace& sys, double t_final, double dt,
                      int in = 0);
// Exact unit-step output of a continuous system at one time t >= 0.
Eigen::VectorXd StepValueAt(const StateSpace& sys, double t, int in = 0);

}  // namespace pg::linsys

#endif  // PG_LINSYS_STATE_SPACE_H_
