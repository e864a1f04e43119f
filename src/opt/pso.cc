#include "src/opt/pso.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "src/opt/thread_pool.h"
#include "src/sim/error.h"

namespace pg::opt {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw pg::Error("PSO options: " + what);
}

struct Swarm {
  std::vector<Eigen::VectorXd> x, v, pbest;
  std::vector<double> pbest_f;
  Eigen::VectorXd gbest;
  double gbest_f = std::numeric_limits<double>::infinity();

  // pbest/gbest update in index order with strict '<': deterministic ties.
  void Absorb(const std::vector<double>& f) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (f[i] < pbest_f[i]) {
        pbest_f[i] = f[i];
        pbest[i] = x[i];
      }
      if (f[i] < gbest_f) {
        gbest_f = f[i];
        gbest = x[i];
      }
    }
  }
};

}  // namespace

void CheckPsoOptions(const PsoOptions& o) {
  Require(o.particles >= 2,
          "particles must be >= 2, got " + std::to_string(o.particles));
  Require(o.iterations >= 1,
          "iterations must be >= 1, got " + std::to_string(o.iterations));
  Require(o.w_start >= 0 && o.w_end >= 0, "w_start and w_end must be >= 0");
  Require(o.c1 >= 0 && o.c2 >= 0, "c1 and c2 must be >= 0");
  Require(o.v_max_fraction > 0, "v_max_fraction must be > 0, got " +
                                    std::to_string(o.v_max_fraction));
  Require(o.workers >= 1,
          "workers must be >= 1, got " + std::to_string(o.workers));
}

namespace {

// Step 1: positions uniform in the box, velocities uniform in
// [-v_max, v_max].
Swarm InitialSwarm(const Bounds& b, const Eigen::VectorXd& v_max, int n,
                   SearchRng& rng) {
  Swarm s;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd x(b.dim()), v(b.dim());
    for (int j = 0; j < b.dim(); ++j) {
      x[j] = rng.Uniform(b.lower[j], b.upper[j]);
      v[j] = rng.Uniform(-v_max[j], v_max[j]);
    }
    s.x.push_back(x);
    s.v.push_back(v);
  }
  s.pbest = s.x;
  s.pbest_f.assign(n, std::numeric_limits<double>::infinity());
  s.gbest = s.x[0];
  return s;
}

// Step 4: eqs. (5) and (6) with inertia weight w, clamped.
void Move(Swarm& s, const Bounds& b, const Eigen::VectorXd& v_max, double w,
          const PsoOptions& o, SearchRng& rng) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    for (int j = 0; j < b.dim(); ++j) {
      const double r1 = rng.Uniform(), r2 = rng.Uniform();
      double v = w * s.v[i][j] + o.c1 * r1 * (s.pbest[i][j] - s.x[i][j]) +
                 o.c2 * r2 * (s.gbest[j] - s.x[i][j]);
      v = std::clamp(v, -v_max[j], v_max[j]);
      s.v[i][j] = v;
      s.x[i][j] = std::clamp(s.x[i][j] + v, b.lower[j], b.upper[j]);
    }
  }
}

}  // namespace

OptResult MinimisePso(const Objective& cost, const Bounds& bounds,
                      const PsoOptions& o) {
  CheckPsoOptions(o);
  ThreadPool pool(o.workers);
  return MinimisePso(
      [&](const std::vector<Eigen::VectorXd>& xs, std::uint64_t n) {
        return EvaluateAll(pool, cost, xs, o.seed, n);
      },
      bounds, o);
}

OptResult MinimisePso(const BatchObjective& batch, const Bounds& bounds,
                      const PsoOptions& o) {
  CheckBounds(bounds, "PSO");
  CheckPsoOptions(o);
  const Eigen::VectorXd v_max =
      o.v_max_fraction * (bounds.upper - bounds.lower);
  SearchRng rng(o.seed);
  Swarm s = InitialSwarm(bounds, v_max, o.particles, rng);
  OptResult r;
  // iteration 0 evaluates the initial swarm, n = 1..T_max the updates
  for (int n = 0; n <= o.iterations; ++n) {
    if (n > 0) {
      if (s.gbest_f < o.tolerance) break;  // Step 5
      Move(s, bounds, v_max,
           o.w_start - (o.w_start - o.w_end) * n / o.iterations, o, rng);
    }
    const std::vector<double> f =
        Finite(batch(s.x, static_cast<std::uint64_t>(n)), s.x.size());
    s.Absorb(f);  // Steps 2, 3
    r.evaluations += o.particles;
    r.best_per_iteration.push_back(s.gbest_f);
    r.mean_per_iteration.push_back(MeanFinite(f));
    r.iterations = n;
  }
  r.best_x = s.gbest;
  r.best_f = s.gbest_f;
  return r;
}

}  // namespace pg::opt
