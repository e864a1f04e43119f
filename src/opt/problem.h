// What the optimisers share: the search box, the objective, the result, and
// the deterministic random source. Both optimisers minimise.
#ifndef PG_OPT_PROBLEM_H_
#define PG_OPT_PROBLEM_H_

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pg::opt {

// Box lower <= x <= upper (same length, lower < upper in every dimension).
struct Bounds {
  Eigen::VectorXd lower, upper;
  int dim() const { return static_cast<int>(lower.size()); }
};
// Throws pg::Error naming `who` and the offending dimension.
void CheckBounds(const Bounds& b, const std::string& who);

// Cost of one candidate, evaluated as an independent rollout. Called from
// several threads at once, so it must not share mutable state; `stream` is a
// seed unique to (optimiser seed, iteration, candidate) for a rollout that
// draws random numbers (noise, disturbances). NaN counts as +infinity.
using Objective =
    std::function<double(const Eigen::VectorXd& x, std::uint64_t stream)>;

struct OptResult {
  Eigen::VectorXd best_x;
  double best_f = 0.0;
  // best cost found up to and including each iteration (generation)
  std::vector<double> best_per_iteration;
  // mean finite cost of the population at each iteration
  std::vector<double> mean_per_iteration;
  int iterations = 0;  // iterations actually run (tolerance may stop early)
  long evaluations = 0;
};

// splitmix64 finaliser: a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t x);
// Seed of the stream of candidate `index` at `iteration` under `seed`.
std::uint64_t CandidateStream(std::uint64_t seed, std::uint64_t iteration,
                              std::uint64_t index);

// Sequential generator (xoshiro256**) seeded through Mix64; the optimisers
// draw all their own random numbers from one of these on the calling thread,
// in a fixed order, so the worker count cannot change them.
class SearchRng {
 public:
  explicit SearchRng(std::uint64_t seed);
  std::uint64_t NextU64();
  double Uniform();  // [0, 1), 53 bits
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  double Gaussian();  // standard normal, Box-Muller
  int Below(int n);   // uniform integer in [0, n)

 private:
  std::uint64_t s_[4];
};

// `f` with NaN replaced by +infinity; throws pg::Error unless it holds
// `expected` costs (a batch evaluator's answer).
std::vector<double> Finite(std::vector<double> f, std::size_t expected);

// Mean of the finite entries (+infinity if none is finite).
double MeanFinite(const std::vector<double>& f);

// Evaluates cost(xs[i], CandidateStream(seed, iteration, i)) for every i on
// the pool; costs land in slot i (NaN becomes +infinity).
class ThreadPool;
std::vector<double> EvaluateAll(ThreadPool& pool, const Objective& cost,
                                const std::vector<Eigen::VectorXd>& xs,
                                std::uint64_t seed, std::uint64_t iteration);

// The seam through which an optimiser evaluates one iteration's candidates
// at once: costs in slot order (NaN counts as +infinity). The Objective
// overloads of the optimisers evaluate on their own thread pool; the sweep
// engine passes a batch to local processes or MPI ranks.
using BatchObjective = std::function<std::vector<double>(
    const std::vector<Eigen::VectorXd>& xs, std::uint64_t iteration)>;

}  // namespace pg::opt

#endif  // PG_OPT_PROBLEM_H_
