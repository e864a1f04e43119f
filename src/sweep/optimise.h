// An optimising sweep (an [optimise] table in the spec, spec.h): PSO or GA
// (src/opt) over the axes' intervals, each iteration's candidates run as
// ordinary points of the sweep (a candidate times the replicate seeds) on
// whichever backend runs the sweep: local processes, MPI ranks. A
// candidate's cost is the metric averaged over the seeds (+infinity where a
// run did not complete), negated to maximise. The same spec gives the same
// candidates, folders and result on every backend and worker count; a
// resumed search reads the finished candidates' folders instead of running
// them again.
//
// Beside the sweep's own summary (a row per candidate run) it writes
// optimise.csv (iteration, candidate, values, cost), optimise.json (the best
// values and metric, best and mean cost per iteration) and
// plots/optimise.png (the search's progress).
#ifndef PG_SWEEP_OPTIMISE_H_
#define PG_SWEEP_OPTIMISE_H_

#include <string>

#include "src/sweep/engine.h"
#include "src/sweep/plan.h"

namespace pg::sweep {

struct DriveOptions {
  std::string dir;  // the sweep folder
  bool quiet = false;
  bool plots = true;
};

// Runs the search of `plan` (an optimising spec's checked plan, no runs).
// Returns the exit code: 0 done, 130 interrupted (run again to resume).
// Throws pg::Error naming the spec's optimise.metric if a completed run has
// no such scalar metric.
int DriveOptimisation(const Plan& plan, const DriveOptions& options,
                      const RunBatch& run);

}  // namespace pg::sweep

#endif  // PG_SWEEP_OPTIMISE_H_
