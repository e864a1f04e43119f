#include "controllers/crazyflie/radio_link.h"

#include <algorithm>

namespace pg::cf {
namespace {

// sim time accumulates rounding: slots and arrivals get 1 ns of slack
constexpr double kEps = 1e-9;

}  // namespace

RadioLink::RadioLink(const RadioConfig& cfg) : cfg_(cfg), rng_(cfg.seed) {}

void RadioLink::Reset() {
  rng_ = Rng(cfg_.seed);
  next_slot_ = 0;
  have_pending_ = streaming_ = false;
  in_flight_.clear();
  sent_ = lost_ = delivered_ = 0;
}

void RadioLink::Queue(const Packet& p) {
  if (cfg_.fifo) {
    queue_.push_back(p);
    streaming_ = false;
    return;
  }
  pending_ = p;
  have_pending_ = true;
  streaming_ = cfg_.stream && p.kind == Packet::Kind::kLow;
}

void RadioLink::Transmit(double t) {
  while (next_slot_ <= t + kEps) {
    if (!queue_.empty()) {
      pending_ = queue_.front();
      queue_.pop_front();
      have_pending_ = true;
    }
    if (have_pending_ || streaming_) {
      ++sent_;
      const bool lost = cfg_.loss > 0.0 && rng_.Uniform() < cfg_.loss;
      const double jitter =
          cfg_.jitter_s > 0.0 ? cfg_.jitter_s * rng_.Uniform() : 0.0;
      if (lost) {
        ++lost_;
      } else {
        Packet p = pending_;
        p.arrival = next_slot_ + cfg_.latency_s + jitter;
        // keep the queue ordered by arrival (equal arrivals in send order)
        auto at = std::upper_bound(
            in_flight_.begin(), in_flight_.end(), p.arrival,
            [](double a, const Packet& q) { return a < q.arrival; });
        in_flight_.insert(at, p);
      }
      have_pending_ = false;
    }
    next_slot_ += cfg_.period_s;
  }
}

bool RadioLink::Receive(double t, Packet& out) {
  if (in_flight_.empty() || in_flight_.front().arrival > t + kEps) return false;
  out = in_flight_.front();
  in_flight_.pop_front();
  ++delivered_;
  return true;
}

}  // namespace pg::cf
