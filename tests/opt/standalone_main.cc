// A program linked with pg_opt alone (no MuJoCo, renderer, OpenCV or
// FFmpeg): PSO on 2-D sphere with two workers reaches its minimum 0 at the
// origin (20 particles, 150 updates: ~1e-14, see pso_test.cc).
#include <cstdio>

#include "src/opt/pso.h"

int main() {
  pg::opt::PsoOptions o;
  o.iterations = 150;
  o.workers = 2;
  const pg::opt::Bounds box{Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5)};
  const pg::opt::OptResult r = pg::opt::MinimisePso(
      [](const Eigen::VectorXd& x, std::uint64_t) { return x.squaredNorm(); },
      box, o);
  std::printf("best %.3g at (%.3g, %.3g)\n", r.best_f, r.best_x[0],
              r.best_x[1]);
  return r.best_f < 1e-10 ? 0 : 1;
}
