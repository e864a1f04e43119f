// swarm.engine, swarm.partitions, swarm.threads: which engine steps a
// Crazyflie swarm (swarm_builder.h, partitioned_swarm.h), declared once for
// every experiment that builds a cf::Swarm.
#ifndef CONTROLLERS_CRAZYFLIE_ENGINE_PARAMS_H_
#define CONTROLLERS_CRAZYFLIE_ENGINE_PARAMS_H_

#include "controllers/crazyflie/swarm_builder.h"
#include "src/io/param_binding.h"

namespace pg::cf {

struct EngineParams {
  SwarmEngine engine = SwarmEngine::kSingle;
  int partitions = 0;  // PartitionSettings
  int threads = 0;
};
ParamBinding<EngineParams> EngineParamBlock();

// sets spec.engine and spec.partitioning
void ApplyEngine(const EngineParams& p, SwarmSpec& spec);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_ENGINE_PARAMS_H_
