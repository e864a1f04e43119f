#include "controllers/fl_lqr/fuzzy.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "controllers/fl_lqr/fl_lqr.h"
#include "src/sim/error.h"

namespace pg::fl_lqr {
namespace {
enum { NB, NM, NS, ZE, PS, PM, PB };
}  // namespace

const RuleTable& SeedRuleTable() {
  static const RuleTable table = {{
      {PB, PB, PB, PB, PM, PS, ZE},  // de NB
      {PB, PB, PB, PM, PS, ZE, NS},  // de NM
      {PB, PB, PM, PS, ZE, NS, NM},  // de NS
      {PB, PM, PS, ZE, NS, NM, NB},  // de ZE
      {PM, PS, ZE, NS, NM, NB, NB},  // de PS
      {PS, ZE, NS, NM, NB, NB, NB},  // de PM
      {ZE, NS, NM, NB, NB, NB, NB},  // de PB
  }};
  return table;
}

double Membership(int k, double x) {
  const double centre = -1.0 + k / 3.0;
  return std::max(0.0, 1.0 - 3.0 * std::abs(x - centre));
}

double MamdaniInfer(const RuleTable& rules, double e, double de,
                    int resolution) {
  e = std::clamp(e, -1.0, 1.0);
  de = std::clamp(de, -1.0, 1.0);
  // firing strength of each output term: max over rules of min(mu_e, mu_de)
  std::array<double, 7> strength{};
  for (int i = 0; i < 7; ++i) {
    const double mde = Membership(i, de);
    if (mde == 0.0) continue;
    for (int j = 0; j < 7; ++j) {
      const double w = std::min(mde, Membership(j, e));
      strength[rules[i][j]] = std::max(strength[rules[i][j]], w);
    }
  }
  double num = 0.0, den = 0.0;
  for (int n = 0; n < resolution; ++n) {
    const double y = -1.0 + 2.0 * n / (resolution - 1);
    double mu = 0.0;
    for (int k = 0; k < 7; ++k) {
      mu = std::max(mu, std::min(strength[k], Membership(k, y)));
    }
    num += mu * y;
    den += mu;
  }
  return den > 0 ? num / den : 0.0;
}

FuzzyController::FuzzyController(const SeedQuadParams& model,
                                 const FuzzyGains& gains, double period)
    : m_(model), g_(gains), period_(period) {
  if (!(period > 0)) {
    throw pg::Error("fuzzy controller: period must be > 0, got " +
                    std::to_string(period));
  }
}

Input FuzzyController::Compute(double /*t*/, const State& x) {
  const Output e = Outputs(x);
  const Output de =
      has_last_ ? Output((e - last_e_) / period_) : Output::Zero();
  last_e_ = e;
  has_last_ = true;
  Output nu;
  for (int i = 0; i < 4; ++i) {
    nu[i] = g_.output_gain * MamdaniInfer(SeedRuleTable(), g_.error_gain * e[i],
                                          g_.rate_gain * de[i]);
  }
  return InvertDecoupling(m_, x, nu, 1e-9, nullptr);
}

}  // namespace pg::fl_lqr
