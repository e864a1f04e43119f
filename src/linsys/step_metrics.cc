#include "src/linsys/step_metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "src/sim/error.h"

namespace pg::linsys {
namespace {

constexpr double kRiseLow = 0.1, kRiseHigh = 0.9, kSettle = 0.02;

// first index i with f(y[i]) true, or -1
int FirstIndex(const std::vector<double>& y,
               const std::function<bool(double)>& f, int from = 0) {
  for (int i = from; i < static_cast<int>(y.size()); ++i) {
    if (f(y[i])) return i;
  }
  return -1;
}

// linear interpolation of the time at which y crosses level between i-1, i
double Cross(const std::vector<double>& t, const std::vector<double>& y, int i,
             double level) {
  if (i == 0) return t[0];
  const double dy = y[i] - y[i - 1];
  if (dy == 0.0) return t[i];
  return t[i - 1] + (level - y[i - 1]) / dy * (t[i] - t[i - 1]);
}

// bisection for g(t) = 0 with g(lo), g(hi) of opposite sign
double Bisect(const std::function<double(double)>& g, double lo, double hi) {
  double glo = g(lo);
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double gm = g(mid);
    if ((gm > 0.0) == (glo > 0.0)) {
      lo = mid;
      glo = gm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

StepMetrics StepMetricsFromSamples(const std::vector<double>& t,
                                   const std::vector<double>& y,
                                   double y_final) {
  if (t.size() != y.size() || t.size() < 2) {
    throw pg::Error("StepMetricsFromSamples: need >= 2 matching samples");
  }
  const double y0 = y.front();
  const double span = y_final - y0;
  if (span == 0.0) throw pg::Error("StepMetricsFromSamples: y_final == y0");
  // normalised response e(t) = (y - y0) / span rises from 0 to 1
  std::vector<double> e(y.size());
  for (size_t i = 0; i < y.size(); ++i) e[i] = (y[i] - y0) / span;
  StepMetrics m;
  m.steady_state = y_final;
  const int i_lo = FirstIndex(e, [](double v) { return v >= kRiseLow; });
  const int i_hi = FirstIndex(e, [](double v) { return v >= kRiseHigh; });
  if (i_lo < 0 || i_hi < 0) {
    throw pg::Error("StepMetricsFromSamples: response never reaches 90%");
  }
  m.rise_time = Cross(t, e, i_hi, kRiseHigh) - Cross(t, e, i_lo, kRiseLow);
  // peak of the normalised response
  const auto it_max = std::max_element(e.begin(), e.end());
  const int i_pk = static_cast<int>(it_max - e.begin());
  m.peak = std::abs(y[i_pk]);
  m.peak_time = t[i_pk];
  m.overshoot_pct = std::max(0.0, 100.0 * (*it_max - 1.0));
  // last sample outside the 2% band
  int last_out = -1;
  for (int i = static_cast<int>(e.size()) - 1; i >= 0; --i) {
    if (std::abs(e[i] - 1.0) > kSettle) {
      last_out = i;
      break;
    }
  }
  if (last_out < 0) {
    m.settling_time = t[0];
  } else if (last_out + 1 < static_cast<int>(e.size())) {
    const double level = e[last_out] > 1.0 ? 1.0 + kSettle : 1.0 - kSettle;
    m.settling_time = Cross(t, e, last_out + 1, level);
  } else {
    m.settling_time = t.back();  // not settled within the data
  }
  return m;
}

StepMetrics StepInfo(const StateSpace& sys, int out, int in, double t_final,
                     int samples) {
  sys.Validate();
  if (sys.is_discrete() || !IsStable(sys)) {
    throw pg::Error("StepInfo: needs a stable continuous system");
  }
  if (samples < 100) throw pg::Error("StepInfo: need >= 100 samples");
  if (t_final <= 0.0) {
    const Eigen::VectorXcd p = Poles(sys);
    double slowest = 1e300;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      slowest = std::min(slowest, std::abs(p[i].real()));
    }
    t_final = p.size() > 0 ? 10.0 / slowest : 1.0;
  }
  const double y_final = DcGain(sys)(out, in);
  const StepData sd = StepResponse(sys, t_final, t_final / (samples - 1), in);
  std::vector<double> y(sd.t.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = sd.y(i, out);
  StepMetrics m = StepMetricsFromSamples(sd.t, y, y_final);
  // refine on the exact response; samples are exact, so they bracket
  const double y0 = y.front(), span = y_final - y0;
  const int n = static_cast<int>(y.size());
  std::vector<double> en(n);
  for (int i = 0; i < n; ++i) en[i] = (y[i] - y0) / span;
  auto e = [&](double tt) {
    return (StepValueAt(sys, tt, in)[out] - y0) / span;
  };
  auto crossing = [&](int i, double level) {
    if (i <= 0) return sd.t[0];
    return Bisect([&](double tt) { return e(tt) - level; }, sd.t[i - 1],
                  sd.t[i]);
  };
  const int i_lo = FirstIndex(en, [](double v) { return v >= kRiseLow; });
  const int i_hi = FirstIndex(en, [](double v) { return v >= kRiseHigh; });
  m.rise_time = crossing(i_hi, kRiseHigh) - crossing(i_lo, kRiseLow);
  // golden-section search for the peak around the best sample
  const int i_pk =
      static_cast<int>(std::max_element(en.begin(), en.end()) - en.begin());
  if (i_pk > 0 && i_pk + 1 < n) {
    double a = sd.t[i_pk - 1], b = sd.t[i_pk + 1];
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 80 && b - a > 1e-12; ++it) {
      const double c = b - gr * (b - a), d = a + gr * (b - a);
      if (e(c) > e(d))
        b = d;
      else
        a = c;
    }
    m.peak_time = 0.5 * (a + b);
    const double e_pk = e(m.peak_time);
    m.peak = std::abs(y0 + span * e_pk);
    m.overshoot_pct = std::max(0.0, 100.0 * (e_pk - 1.0));
  }
  // last exit from the 2% band
  int last_out = -1;
  for (int i = n - 1; i >= 0; --i) {
    if (std::abs(en[i] - 1.0) > kSettle) {
      last_out = i;
      break;
    }
  }
  if (last_out >= 0 && last_out + 1 < n) {
    const double level = en[last_out] > 1.0 ? 1.0 + kSettle : 1.0 - kSettle;
    m.settling_time = crossing(last_out + 1, level);
  }
  return m;
}

}  // namespace pg::linsys
