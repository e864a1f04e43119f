#include "src/linsys/step_stream.h"

#include <algorithm>
#include <utility>

#include "src/sim/error.h"

namespace pg::linsys {
namespace {

constexpr double kRiseLow = 0.1, kRiseHigh = 0.9, kSettle = 0.02;

}  // namespace

StepMetricsStream::StepMetricsStream(double y_final, std::vector<double> levels)
    : y_final_(y_final),
      levels_(std::move(levels)),
      crossings_(levels_.size(), NAN) {}

double StepMetricsStream::Interp(const Point& a, const Point& b, double level) {
  const double dy = b.e - a.e;
  if (dy == 0.0) return b.t;
  return a.t + (level - a.e) / dy * (b.t - a.t);
}

void StepMetricsStream::Add(double t, double y) {
  if (n_ == 0) {
    t0_ = t;
    y0_ = y;
    span_ = y_final_ - y0_;
  }
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const double level = levels_[i];
    if (n_ > 0 && std::isnan(crossings_[i]) && y >= level && y_prev_ < level) {
      crossings_[i] =
          t_prev_ + (level - y_prev_) / (y - y_prev_) * (t - t_prev_);
    }
  }
  const Point p{t, span_ != 0.0 ? (y - y0_) / span_ : 0.0};
  if (!lo_found_ && p.e >= kRiseLow) {
    lo_found_ = true;
    lo_first_ = n_ == 0;
    lo_a_ = prev_;
    lo_b_ = p;
  }
  if (!hi_found_ && p.e >= kRiseHigh) {
    hi_found_ = true;
    hi_first_ = n_ == 0;
    hi_a_ = prev_;
    hi_b_ = p;
  }
  if (p.e > e_max_) {  // the first maximum, as std::max_element
    e_max_ = p.e;
    y_at_max_ = y;
    t_at_max_ = t;
  }
  if (out_is_last_) after_out_ = p;
  out_is_last_ = false;
  if (std::abs(p.e - 1.0) > kSettle) {
    out_seen_ = out_is_last_ = true;
    out_ = p;
  }
  prev_ = p;
  t_prev_ = t;
  y_prev_ = y;
  ++n_;
}

StepMetrics StepMetricsStream::Metrics() const {
  if (n_ < 2) {
    throw pg::Error("StepMetricsFromSamples: need >= 2 matching samples");
  }
  if (span_ == 0.0) throw pg::Error("StepMetricsFromSamples: y_final == y0");
  if (!lo_found_ || !hi_found_) {
    throw pg::Error("StepMetricsFromSamples: response never reaches 90%");
  }
  StepMetrics m;
  m.steady_state = y_final_;
  const double t_hi = hi_first_ ? t0_ : Interp(hi_a_, hi_b_, kRiseHigh);
  const double t_lo = lo_first_ ? t0_ : Interp(lo_a_, lo_b_, kRiseLow);
  m.rise_time = t_hi - t_lo;
  m.peak = std::abs(y_at_max_);
  m.peak_time = t_at_max_;
  m.overshoot_pct = std::max(0.0, 100.0 * (e_max_ - 1.0));
  if (!out_seen_) {
    m.settling_time = t0_;
  } else if (!out_is_last_) {
    const double level = out_.e > 1.0 ? 1.0 + kSettle : 1.0 - kSettle;
    m.settling_time = Interp(out_, after_out_, level);
  } else {
    m.settling_time = t_prev_;  // not settled within the data
  }
  return m;
}

}  // namespace pg::linsys
