#include "src/linsys/step_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "src/linsys/step_metrics.h"
#include "src/sim/error.h"

namespace pg::linsys {
namespace {

// a sampled, noisy second-order step from y0 towards 1 (wn rad/s, zeta)
struct Record {
  std::vector<double> t, y;
};
Record Response(std::uint64_t seed, double y0, double wn, double zeta,
                double t_end, double dt, double noise) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Record r;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  for (int k = 0; k * dt <= t_end; ++k) {
    const double t = k * dt;
    const double s = std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    r.t.push_back(t + 0.5);  // a step that starts off zero
    r.y.push_back(k == 0 ? y0 : 1.0 - (1.0 - y0) * s + n(rng));
  }
  return r;
}

// the first upward crossing of `level`, as the experiments compute it
double FirstCrossing(const Record& r, double level) {
  for (size_t k = 1; k < r.t.size(); ++k) {
    if (r.y[k] >= level && r.y[k - 1] < level) {
      return r.t[k - 1] + (level - r.y[k - 1]) / (r.y[k] - r.y[k - 1]) *
                              (r.t[k] - r.t[k - 1]);
    }
  }
  return NAN;
}

void ExpectSameBits(double a, double b, const char* what) {
  EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
      << what << ": " << a << " vs " << b;
}

// The stream gives StepMetricsFromSamples' numbers bit for bit: settled,
// not settled, overshooting and overdamped-like records, several seeds.
TEST(StepMetricsStreamTest, SameBitsAsTheWholeRecord) {
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const double zeta : {0.2, 0.6, 0.95}) {
      for (const double t_end : {0.4, 3.0}) {  // 0.4 s: not settled yet
        const Record r =
            Response(seed, 0.01 * seed, 12.0, zeta, t_end, 1e-3, 0.004);
        StepMetricsStream s(1.0, {0.1, 0.9});
        for (size_t k = 0; k < r.t.size(); ++k) s.Add(r.t[k], r.y[k]);
        const StepMetrics want = StepMetricsFromSamples(r.t, r.y, 1.0);
        const StepMetrics got = s.Metrics();
        ExpectSameBits(got.rise_time, want.rise_time, "rise");
        ExpectSameBits(got.overshoot_pct, want.overshoot_pct, "overshoot");
        ExpectSameBits(got.settling_time, want.settling_time, "settling");
        ExpectSameBits(got.peak, want.peak, "peak");
        ExpectSameBits(got.peak_time, want.peak_time, "peak time");
        ExpectSameBits(s.Crossing(0), FirstCrossing(r, 0.1), "t10");
        ExpectSameBits(s.Crossing(1), FirstCrossing(r, 0.9), "t90");
        EXPECT_EQ(s.last_y(), r.y.back());
        EXPECT_EQ(s.samples(), static_cast<std::int64_t>(r.t.size()));
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 36);
}

// A record that never reaches 90 % throws as the whole-record form does.
TEST(StepMetricsStreamTest, RefusesWhatTheWholeRecordRefuses) {
  StepMetricsStream s(1.0, {0.9});
  Record r;
  for (int k = 0; k < 100; ++k) {
    r.t.push_back(k * 0.01);
    r.y.push_back(0.5 * (1.0 - std::exp(-k * 0.1)));  // settles at 0.5
    s.Add(r.t.back(), r.y.back());
  }
  EXPECT_THROW(StepMetricsFromSamples(r.t, r.y, 1.0), pg::Error);
  EXPECT_THROW(s.Metrics(), pg::Error);
  EXPECT_TRUE(std::isnan(s.Crossing(0)));
  StepMetricsStream one(1.0);
  one.Add(0.0, 0.0);
  EXPECT_THROW(one.Metrics(), pg::Error);
}

}  // namespace
}  // namespace pg::linsys
