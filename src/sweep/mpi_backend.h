// The MPI backend (OpenMPI from Debian): `mpirun -n K sweep spec.toml`.
// Rank 0 checks the spec and plans the sweep (the plan goes to every rank
// as plan.json's text), then drives it: each batch of points (a sweep's
// points, or an optimiser's candidates, one iteration at a time) is handed
// out a point at a time to whichever rank asks (dynamic distribution: slow
// runs do not hold up the others). Ranks 1..K-1 run points as local
// processes into the shared sweep folder, so the folders and the summary
// are those of the local backend. With one rank the batches run on local
// processes.
#ifndef PG_SWEEP_MPI_BACKEND_H_
#define PG_SWEEP_MPI_BACKEND_H_

#include <functional>
#include <string>

#include "src/sweep/engine.h"
#include "src/sweep/plan.h"

namespace pg::sweep {

// True when this process was started by mpirun (OpenMPI's environment).
bool StartedByMpirun();

struct MpiSweep {
  std::function<Plan()> plan;  // rank 0: check and plan
  std::function<Plan(const nlohmann::json&)> plan_from_json;  // other ranks
  std::string dir;        // the sweep folder (shared)
  int local_workers = 1;  // when there is only one rank
  // rank 0: the sweep itself (folder, progress, report), its points run
  // through `run`; returns the exit code (may throw pg::Error: exit 2)
  std::function<int(const Plan&, const RunBatch& run)> drive;
};

// Returns the process exit code (0 all points run, 2 bad spec, 130
// interrupted); every rank returns the same.
int RunMpiSweep(int* argc, char*** argv, const MpiSweep& sweep);

}  // namespace pg::sweep

#endif  // PG_SWEEP_MPI_BACKEND_H_
