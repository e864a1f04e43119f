// Running a sweep's points. A point runs as the experiment's own process
// (child_process.h: no shell, own process group, time limit, stopped by
// Ctrl-C) into its run folder; then the engine writes sweep_point.json
// there (status, exit code, wall time). A point is finished only when that
// file exists with a final status: a run killed with the sweep (Ctrl-C, a
// killed worker, a lost node) has none and is run again, into a cleared
// folder, when the sweep is resumed. A crashing, diverging or timed-out run
// is recorded with its status and the sweep goes on.
#ifndef PG_SWEEP_ENGINE_H_
#define PG_SWEEP_ENGINE_H_

#include <functional>
#include <string>
#include <vector>

#include "src/sweep/plan.h"

namespace pg::sweep {

struct RunRecord {
  std::string status;  // completed, failed, diverged, crashed, timed_out
  int exit_code = -1;
  double wall_s = 0.0;
};

// The record of a finished point in `run_dir`, or false.
bool ReadFinished(const std::string& run_dir, RunRecord* record);

// How many of the plan's points `indices` are finished in `sweep_dir`.
int CountFinished(const Plan& plan, const std::vector<int>& indices,
                  const std::string& sweep_dir);

// Runs one point into `sweep_dir`/run.folder (cleared first if a run was
// left unfinished). Returns false if the sweep was interrupted meanwhile
// (nothing recorded).
bool RunPoint(const Plan& plan, const PlannedRun& run,
              const std::string& sweep_dir, RunRecord* record);

// Called after each point (from one thread at a time).
using OnPointDone = std::function<void(const PlannedRun&, const RunRecord&)>;

// Runs the given plan indices (distinct run folders: DistinctRuns) on
// `workers` local processes at a time (dynamic: each worker takes the next
// unfinished point). Finished points are skipped. Returns false if
// interrupted.
bool RunLocal(const Plan& plan, const std::vector<int>& indices,
              const std::string& sweep_dir, int workers,
              const OnPointDone& done);

// Runs the given plan indices (distinct folders) somewhere: local processes
// or MPI ranks. Returns false if interrupted. The seam between what a sweep
// runs (a plan's points, an optimiser's candidates) and where.
using RunBatch = std::function<bool(const Plan&, const std::vector<int>&,
                                    const OnPointDone&)>;
// RunLocal on `workers` processes as a RunBatch.
RunBatch LocalBatch(const std::string& sweep_dir, int workers);

// Terminal progress of a sweep: done / total, failures, ETA (a line per
// point when stderr is not a terminal, one rewritten line when it is).
class SweepProgress {
 public:
  SweepProgress(int total, int already_done, bool quiet);
  void Done(const PlannedRun& run, const RunRecord& record);
  void Finish();

 private:
  int total_;
  int done_;
  int started_with_;
  int failed_ = 0;
  bool quiet_;
  bool tty_;
  double start_s_;
};

}  // namespace pg::sweep

#endif  // PG_SWEEP_ENGINE_H_
