#include "src/opt/problem.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "src/opt/thread_pool.h"
#include "src/sim/error.h"

namespace pg::opt {

void CheckBounds(const Bounds& b, const std::string& who) {
  if (b.lower.size() == 0 || b.lower.size() != b.upper.size()) {
    throw pg::Error(who + ": bounds need equal, non-zero lengths (lower " +
                    std::to_string(b.lower.size()) + ", upper " +
                    std::to_string(b.upper.size()) + ")");
  }
  for (int i = 0; i < b.dim(); ++i) {
    if (!(b.lower[i] < b.upper[i]) || !std::isfinite(b.lower[i]) ||
        !std::isfinite(b.upper[i])) {
      throw pg::Error(who + ": bounds of dimension " + std::to_string(i) +
                      " must be finite with lower < upper, got [" +
                      std::to_string(b.lower[i]) + ", " +
                      std::to_string(b.upper[i]) + "]");
    }
  }
}

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t CandidateStream(std::uint64_t seed, std::uint64_t iteration,
                              std::uint64_t index) {
  return Mix64(Mix64(Mix64(seed) ^ iteration) ^ index);
}

SearchRng::SearchRng(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (std::uint64_t& s : s_) s = x = Mix64(x);
}

std::uint64_t SearchRng::NextU64() {
  auto rotl = [](std::uint64_t v, int k) { return (v << k) | (v >> (64 - k)); };
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double SearchRng::Uniform() {
  return static_cast<double>(NextU64() >> 11) * 0x1.0p-53;
}

double SearchRng::Gaussian() {
  const double u1 = 1.0 - Uniform();  // (0, 1]
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

int SearchRng::Below(int n) { return static_cast<int>(Uniform() * n); }

double MeanFinite(const std::vector<double>& f) {
  double sum = 0.0;
  int n = 0;
  for (double v : f) {
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::infinity();
}

std::vector<double> Finite(std::vector<double> f, std::size_t expected) {
  if (f.size() != expected) {
    throw pg::Error("optimiser: the batch evaluator returned " +
                    std::to_string(f.size()) + " costs for " +
                    std::to_string(expected) + " candidates");
  }
  for (double& v : f) {
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
  }
  return f;
}

std::vector<double> EvaluateAll(ThreadPool& pool, const Objective& cost,
                                const std::vector<Eigen::VectorXd>& xs,
                                std::uint64_t seed, std::uint64_t iteration) {
  std::vector<double> f(xs.size());
  pool.ParallelFor(xs.size(), [&](std::size_t i) {
    const double v = cost(xs[i], CandidateStream(seed, iteration, i));
    f[i] = std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  });
  return f;
}

}  // namespace pg::opt
