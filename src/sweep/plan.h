// A checked sweep: before anything runs, the experiment itself checks the
// fixed parameters and every axis value (`<experiment> --print-config`,
// which validates every key and value and writes nothing; in parallel on
// the cores), and each point is named by a short hash of the experiment's
// resolved configuration of the fixed parameters plus the point's own
// values and seed, so the same spec gives the same folders on every
// backend and two identical points share one run.
#ifndef PG_SWEEP_PLAN_H_
#define PG_SWEEP_PLAN_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/sweep/points.h"
#include "src/sweep/spec.h"

namespace pg::sweep {

struct PlannedRun {
  Point point;
  std::string folder;             // "runs/<hash>", relative to the sweep
  std::vector<std::string> args;  // for the experiment, without --out
};

struct Plan {
  Spec spec;
  std::string binary;  // the experiment's executable
  std::vector<PlannedRun> runs;
  // what every run folder's name hashes besides its own values and seed:
  // the experiment and its resolved configuration of the fixed parameters
  std::string base;
};

// The experiment's binary in `bin_dir`; throws pg::Error naming the spec's
// `experiment` and listing `known` if it is not one of them or is missing.
std::string ExperimentBinary(const Spec& spec, const std::string& bin_dir,
                             const std::vector<std::string>& known);

// Checks and names every point (progress(done, total) after each check);
// an optimising spec's plan has no runs (its candidates come later).
// Throws pg::Error naming the spec, the value and the experiment's own
// message for the first value the experiment refuses.
Plan MakePlan(const Spec& spec, const std::string& binary,
              const std::function<void(int, int)>& progress = {});

// The run of point `p` under the plan's spec and base (an optimiser's
// candidate is such a point, made after the plan was checked).
PlannedRun MakeRun(const Plan& plan, const Point& p);

// The plan's distinct runs: the index of the first point of each run
// folder, in plan order (points that resolve alike share one folder).
std::vector<int> DistinctRuns(const Plan& plan);

// The whole of a small text file ("" if it cannot be read).
std::string ReadText(const std::string& path);

// 64-bit FNV-1a as 12 hex digits.
std::string ShortHash(const std::string& text);

// The plan as stored in the sweep folder (plan.json): resume checks that a
// folder holds the same plan.
nlohmann::json PlanToJson(const Plan& plan);
// The plan stored by PlanToJson (for `sweep collect` and the MPI workers).
Plan PlanFromJson(const Spec& spec, const std::string& binary,
                  const nlohmann::json& j);

}  // namespace pg::sweep

#endif  // PG_SWEEP_PLAN_H_
