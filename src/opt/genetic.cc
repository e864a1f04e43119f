#include "src/opt/genetic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "src/opt/thread_pool.h"
#include "src/sim/error.h"

namespace pg::opt {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw pg::Error("GA options: " + what);
}

// Indices sorted by cost, ties by index (stable): deterministic.
std::vector<int> Ranking(const std::vector<double>& f) {
  std::vector<int> idx(f.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return f[a] < f[b]; });
  return idx;
}

int Tournament(const std::vector<double>& f, int k, SearchRng& rng) {
  int best = rng.Below(static_cast<int>(f.size()));
  for (int i = 1; i < k; ++i) {
    const int c = rng.Below(static_cast<int>(f.size()));
    if (f[c] < f[best] || (f[c] == f[best] && c < best)) best = c;
  }
  return best;
}

void Mutate(Eigen::VectorXd& x, const Bounds& b, const GaOptions& o,
            double sigma, SearchRng& rng) {
  for (int j = 0; j < x.size(); ++j) {
    if (rng.Uniform() < o.mutation_rate) {
      x[j] += sigma * (b.upper[j] - b.lower[j]) * rng.Gaussian();
    }
    x[j] = std::clamp(x[j], b.lower[j], b.upper[j]);
  }
}

// Two children of parents p and q.
void Breed(const Eigen::VectorXd& p, const Eigen::VectorXd& q,
           const GaOptions& o, SearchRng& rng, Eigen::VectorXd& c1,
           Eigen::VectorXd& c2) {
  c1 = p;
  c2 = q;
  if (rng.Uniform() >= o.crossover_rate) return;
  for (int j = 0; j < p.size(); ++j) {
    const double lo = std::min(p[j], q[j]), hi = std::max(p[j], q[j]);
    const double pad = o.blend_alpha * (hi - lo);
    c1[j] = rng.Uniform(lo - pad, hi + pad);
    c2[j] = rng.Uniform(lo - pad, hi + pad);
  }
}

// `count` children of tournament-selected pairs, bred and mutated.
std::vector<Eigen::VectorXd> Children(const std::vector<Eigen::VectorXd>& pop,
                                      const std::vector<double>& f, int count,
                                      const Bounds& b, const GaOptions& o,
                                      double sigma, SearchRng& rng) {
  std::vector<Eigen::VectorXd> children;
  while (static_cast<int>(children.size()) < count) {
    Eigen::VectorXd c1, c2;
    Breed(pop[Tournament(f, o.tournament, rng)],
          pop[Tournament(f, o.tournament, rng)], o, rng, c1, c2);
    Mutate(c1, b, o, sigma, rng);
    Mutate(c2, b, o, sigma, rng);
    children.push_back(c1);
    if (static_cast<int>(children.size()) < count) children.push_back(c2);
  }
  return children;
}

}  // namespace

void CheckGaOptions(const GaOptions& o) {
  Require(o.population >= 2,
          "population must be >= 2, got " + std::to_string(o.population));
  Require(o.generations >= 1,
          "generations must be >= 1, got " + std::to_string(o.generations));
  Require(o.crossover_rate >= 0 && o.crossover_rate <= 1,
          "crossover_rate must be in [0, 1], got " +
              std::to_string(o.crossover_rate));
  Require(o.mutation_rate >= 0 && o.mutation_rate <= 1,
          "mutation_rate must be in [0, 1], got " +
              std::to_string(o.mutation_rate));
  Require(o.mutation_scale >= 0, "mutation_scale must be >= 0");
  Require(o.mutation_shrink >= 0, "mutation_shrink must be >= 0");
  Require(o.blend_alpha >= 0, "blend_alpha must be >= 0");
  Require(o.tournament >= 1, "tournament must be >= 1");
  Require(o.elite >= 0 && o.elite < o.population,
          "elite must be in [0, population), got " + std::to_string(o.elite));
  Require(o.workers >= 1,
          "workers must be >= 1, got " + std::to_string(o.workers));
  Require(static_cast<int>(o.initial.size()) <= o.population,
          "initial holds more members than the population");
}

OptResult MinimiseGa(const Objective& cost, const Bounds& bounds,
                     const GaOptions& o) {
  CheckGaOptions(o);
  ThreadPool pool(o.workers);
  return MinimiseGa(
      [&](const std::vector<Eigen::VectorXd>& xs, std::uint64_t g) {
        return EvaluateAll(pool, cost, xs, o.seed, g);
      },
      bounds, o);
}

OptResult MinimiseGa(const BatchObjective& batch, const Bounds& bounds,
                     const GaOptions& o) {
  CheckBounds(bounds, "GA");
  CheckGaOptions(o);
  for (const Eigen::VectorXd& x : o.initial) {
    Require(x.size() == bounds.dim(), "an initial member has the wrong size");
  }
  SearchRng rng(o.seed);
  std::vector<Eigen::VectorXd> pop(o.population, Eigen::VectorXd(bounds.dim()));
  for (Eigen::VectorXd& x : pop) {
    for (int j = 0; j < x.size(); ++j) {
      x[j] = rng.Uniform(bounds.lower[j], bounds.upper[j]);
    }
  }
  for (std::size_t i = 0; i < o.initial.size(); ++i) {
    pop[i] = o.initial[i].cwiseMax(bounds.lower).cwiseMin(bounds.upper);
  }
  std::vector<double> f = Finite(batch(pop, 0), pop.size());
  OptResult r;
  r.evaluations = o.population;
  std::vector<int> rank = Ranking(f);
  r.best_x = pop[rank[0]];
  r.best_f = f[rank[0]];
  r.best_per_iteration.push_back(r.best_f);
  r.mean_per_iteration.push_back(MeanFinite(f));

  for (int g = 1; g <= o.generations && !(r.best_f < o.tolerance); ++g) {
    const double sigma =
        o.mutation_scale *
        std::pow(1.0 - static_cast<double>(g - 1) / o.generations,
                 o.mutation_shrink);
    std::vector<Eigen::VectorXd> next;
    for (int e = 0; e < o.elite; ++e) next.push_back(pop[rank[e]]);
    const std::vector<Eigen::VectorXd> children =
        Children(pop, f, o.population - o.elite, bounds, o, sigma, rng);
    const std::vector<double> fc =
        Finite(batch(children, static_cast<std::uint64_t>(g)), children.size());
    std::vector<double> fn;
    for (int e = 0; e < o.elite; ++e) fn.push_back(f[rank[e]]);
    fn.insert(fn.end(), fc.begin(), fc.end());
    next.insert(next.end(), children.begin(), children.end());
    pop = std::move(next);
    f = std::move(fn);
    rank = Ranking(f);
    r.evaluations += static_cast<long>(children.size());
    if (f[rank[0]] < r.best_f) {  // best ever, also when elite == 0
      r.best_f = f[rank[0]];
      r.best_x = pop[rank[0]];
    }
    r.best_per_iteration.push_back(r.best_f);
    r.mean_per_iteration.push_back(MeanFinite(f));
    r.iterations = g;
  }
  return r;
}

}  // namespace pg::opt
