// Noise-free and noisy observations of a ball flight from the independent
// RK4 integrator, for the estimator tests.
#ifndef PG_TESTS_VISION_FLIGHT_TRUTH_H_
#define PG_TESTS_VISION_FLIGHT_TRUTH_H_

#include <cmath>
#include <vector>

#include "controllers/ball/ball_flight.h"
#include "controllers/ball/ball_observation.h"
#include "src/sim/random.h"

namespace pg::test {

// The flight of `model` from `start` sampled at t = k / fps, k = 0..;
// each sample integrated on a 0.25 ms grid, exactly to its time.
inline std::vector<BallState> SampleFlight(const BallFlightModel& model,
                                           const BallState& start, double fps,
                                           double duration) {
  std::vector<BallState> out;
  BallState s = start;
  const int frames = static_cast<int>(std::floor(duration * fps + 1e-9));
  for (int k = 0; k <= frames; ++k) {
    const double t = start.t + k / fps;
    const int n = static_cast<int>(std::ceil((t - s.t) / 0.00025 - 1e-9));
    const double h = n > 0 ? (t - s.t) / n : 0.0;
    for (int i = 0; i < n; ++i) s = BallFlightStep(model, s, h);
    s.t = t;
    out.push_back(s);
  }
  return out;
}

// The first crossing of x = plane by a flight (bisection on the step).
inline BallState CrossingOfX(const BallFlightModel& model,
                             const BallState& start, double plane) {
  BallState s = start;
  while (true) {
    const BallState n = BallFlightStep(model, s, 0.001);
    if (n.pos[0] >= plane) {
      double lo = 0, hi = 0.001;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (BallFlightStep(model, s, mid).pos[0] < plane ? lo : hi) = mid;
      }
      return BallFlightStep(model, s, 0.5 * (lo + hi));
    }
    s = n;
  }
}

// Observations of the samples up to t_max, with Gaussian noise per axis.
inline std::vector<BallObservation> Observe(
    const std::vector<BallState>& flight, double t_max,
    std::array<double, 3> sigma, Rng* rng) {
  std::vector<BallObservation> obs;
  for (const BallState& s : flight) {
    if (s.t > t_max + 1e-9) break;
    BallObservation b;
    b.t = s.t;
    b.sigma = sigma;
    for (int i = 0; i < 3; ++i) {
      b.pos[i] = s.pos[i] + (rng ? sigma[i] * rng->Gaussian() : 0.0);
    }
    obs.push_back(b);
  }
  return obs;
}

}  // namespace pg::test

#endif  // PG_TESTS_VISION_FLIGHT_TRUTH_H_
