#include "controllers/crazyflie/engine_params.h"

namespace pg::cf {

ParamBinding<EngineParams> EngineParamBlock() {
  using E = EngineParams;
  ParamBinding<E> b;
  b.BindChoice(
      "swarm.engine", {"single", "partitioned"},
      "single: one MuJoCo world (the reference); partitioned: worlds stepped "
      "in parallel, downwash and contacts across them (lean plant)",
      [](const E& e) {
        return e.engine == SwarmEngine::kSingle ? "single" : "partitioned";
      },
      [](E& e, const std::string& v) {
        e.engine =
            v == "single" ? SwarmEngine::kSingle : SwarmEngine::kPartitioned;
      });
  b.Bind("swarm.partitions", &E::partitions, "", {0, 4096},
         "worlds of the partitioned engine (0: automatic)");
  b.Bind("swarm.threads", &E::threads, "", {0, 256},
         "threads of the partitioned engine (0: all cores)");
  return b;
}

void ApplyEngine(const EngineParams& p, SwarmSpec& spec) {
  spec.engine = p.engine;
  spec.partitioning = {p.partitions, p.threads};
}

}  // namespace pg::cf
