// Mamdani fuzzy controller of seed 003's comparison (section V, Figs.
// 20-23, Table 2): seven triangular terms NB, NM, NS, ZE, PS, PM, PB on the
// normalised error e, its rate de/dt and the output, Table 2's 7x7 rule base
// (Macvicar-Whelan), min implication, max aggregation, centroid
// defuzzification.
//
// The seed gives neither the universes nor scaling gains (its figures are
// lost); ours: each universe is [-1, 1] with terms centred at -1, -2/3, ..,
// 1, each a triangle of half-width 1/3; inputs are scaled (e * error_gain,
// de * rate_gain) and saturated to [-1, 1]; the crisp output (in [-8/9,
// 8/9] since the end triangles are cut at +-1) is multiplied by
// output_gain.
//
// On the quadrotor the fuzzy law is the outer loop of the same feedback
// linearisation (nu_i = fuzzy(h_i, dh_i/dt), u = A^-1 (-u_b + nu)); de/dt is
// the backward difference of the sampled error, so it must run sampled.
#ifndef PG_CONTROLLERS_FL_LQR_FUZZY_H_
#define PG_CONTROLLERS_FL_LQR_FUZZY_H_

#include <array>

#include "controllers/fl_lqr/closed_loop.h"
#include "controllers/fl_lqr/seed_quad.h"

namespace pg::fl_lqr {

// term indices 0..6 = NB, NM, NS, ZE, PS, PM, PB
using RuleTable = std::array<std::array<int, 7>, 7>;  // [de][e] -> output
// Table 2 of the seed, as printed (rows de/dt NB..PB, columns e NB..PB).
const RuleTable& SeedRuleTable();

// Membership of normalised x in term k (0..6).
double Membership(int k, double x);

// Crisp normalised output for normalised inputs (saturated to [-1, 1]);
// `resolution` points on the output universe for the centroid.
double MamdaniInfer(const RuleTable& rules, double e, double de,
                    int resolution = 401);

struct FuzzyGains {
  double error_gain = 1.0;   // 1/unit of h
  double rate_gain = 0.25;   // s/unit of h
  double output_gain = 4.0;  // unit of h per s
};

class FuzzyController : public ControlLaw {
 public:
  // `period` (s) is the sampling period the law is called at.
  FuzzyController(const SeedQuadParams& model, const FuzzyGains& gains,
                  double period);
  Input Compute(double t, const State& x) override;
  void Reset() override { has_last_ = false; }

 private:
  SeedQuadParams m_;
  FuzzyGains g_;
  double period_;
  bool has_last_ = false;
  Output last_e_ = Output::Zero();
};

}  // namespace pg::fl_lqr

#endif  // PG_CONTROLLERS_FL_LQR_FUZZY_H_
