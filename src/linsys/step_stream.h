// Step-response characteristics of a response that arrives one sample at a
// time, in constant memory: the same numbers, bit for bit, as
// StepMetricsFromSamples (step_metrics.h) on the whole record, and the
// first upward crossing of a level as a linear interpolation (the t10 and
// t90 of a flight). For runs whose length the user chooses.
#ifndef PG_LINSYS_STEP_STREAM_H_
#define PG_LINSYS_STEP_STREAM_H_

#include <cmath>
#include <cstdint>
#include <vector>

#include "src/linsys/step_metrics.h"

namespace pg::linsys {

class StepMetricsStream {
 public:
  // `y_final` as for StepMetricsFromSamples; `levels`: the raw y levels
  // whose first upward crossing Crossing() reports.
  explicit StepMetricsStream(double y_final, std::vector<double> levels = {});

  // One sample (t increasing).
  void Add(double t, double y);

  std::int64_t samples() const { return n_; }
  // StepMetricsFromSamples of every sample added; throws pg::Error where
  // it would (fewer than 2 samples, y_final == y0, 90 % never reached).
  StepMetrics Metrics() const;
  // time of the first sample pair with y[k-1] < levels[i] <= y[k],
  // interpolated; NaN if none
  double Crossing(std::size_t i) const { return crossings_.at(i); }
  double last_y() const { return y_prev_; }

 private:
  struct Point {
    double t = 0, e = 0;
  };
  // t where e crosses `level` between a and b (as Cross in step_metrics.cc)
  static double Interp(const Point& a, const Point& b, double level);

  double y_final_;
  std::vector<double> levels_, crossings_;
  std::int64_t n_ = 0;
  double t0_ = 0, y0_ = 0, span_ = 0;
  double t_prev_ = 0, y_prev_ = NAN;
  Point prev_;  // normalised previous sample
  // first sample at or above 10 % / 90 %, with the one before (or itself)
  bool lo_found_ = false, hi_found_ = false;
  Point lo_a_, lo_b_, hi_a_, hi_b_;
  bool lo_first_ = false, hi_first_ = false;  // found at index 0
  double e_max_ = -INFINITY, y_at_max_ = 0, t_at_max_ = 0;
  // last sample outside the 2 % band, and the one after it
  bool out_seen_ = false, out_is_last_ = false;
  Point out_, after_out_;
};

}  // namespace pg::linsys

#endif  // PG_LINSYS_STEP_STREAM_H_
