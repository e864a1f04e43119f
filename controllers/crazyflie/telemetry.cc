#include "controllers/crazyflie/telemetry.h"

#include <algorithm>

#include "src/sim/error.h"

namespace pg::cf {

Telemetry::Telemetry(const TelemetryConfig& cfg) : cfg_(cfg), rng_(cfg.seed) {
  if (!(cfg.period_s > 0) || cfg.latency_s < 0 || cfg.jitter_s < 0 ||
      !(cfg.loss >= 0 && cfg.loss <= 1)) {
    throw Error(
        "telemetry: period must be > 0 s, latency and jitter >= 0 s, "
        "loss in [0, 1]");
  }
}

void Telemetry::Log(double t, const std::array<double, 3>& position,
                    const std::array<double, 3>& velocity) {
  // 1 ns of slack: simulated time accumulates rounding
  if (t < next_ - 1e-9) return;
  next_ += cfg_.period_s *
           (1 + static_cast<long>((t - next_ + 1e-9) / cfg_.period_s));
  ++sent_;
  // both draws every report, so the loss pattern does not shift the jitter
  const double lost_draw = rng_.Uniform();
  const double jitter = cfg_.jitter_s * rng_.Uniform();
  if (lost_draw < cfg_.loss) {
    ++lost_;
    return;
  }
  InFlight f{t + cfg_.latency_s + jitter, {t, position, velocity}};
  // keep arrival order (jitter can reorder reports)
  auto at = std::upper_bound(
      in_flight_.begin(), in_flight_.end(), f.arrival,
      [](double a, const InFlight& x) { return a < x.arrival; });
  in_flight_.insert(at, f);
}

const Report& Telemetry::Latest(double t) {
  while (!in_flight_.empty() && in_flight_.front().arrival <= t + 1e-9) {
    // an older report overtaken by a newer one is dropped, as cflib's
    // callback would overwrite the newer value with it
    if (in_flight_.front().report.stamp_s > latest_.stamp_s)
      latest_ = in_flight_.front().report;
    in_flight_.pop_front();
  }
  return latest_;
}

}  // namespace pg::cf
