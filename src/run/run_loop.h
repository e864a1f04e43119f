// The one run loop every experiment shares: it owns simulated time (steps to
// a duration), Ctrl-C (stops at a step boundary), divergence (every
// observer finishes, then the DivergenceError goes on to RunExperiment),
// progress on the terminal, CSV logs at a rate and the video recorder.
// Experiments add observers (a planner's bookkeeping, a metric, a log at a
// rate) instead of writing loops; controllers that act on the plant attach
// to the Simulation as before.
#ifndef PG_RUN_RUN_LOOP_H_
#define PG_RUN_RUN_LOOP_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/io/csv_log.h"
#include "src/io/progress.h"
#include "src/render/recorder.h"
#include "src/sim/simulation.h"

namespace pg {

// Something that watches a run. Observe() runs after every physics step
// whose tick (Simulation::tick(), 1 after the first step) is a multiple of
// the rate it was added with (as long as only the loop steps the
// simulation); observers run in the order added.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void Observe(Simulation& sim) = 0;
  // Once after the last step, whether the run completed, was interrupted or
  // diverged: close files here.
  virtual void Finish(Simulation& /*sim*/) {}
};

struct RunLoopOptions {
  double duration_s = 0.0;  // simulated time to reach (within half a step)
  std::string label = "run";
  bool progress = false;  // progress line on a terminal (io/progress.h)
};

struct RunResult {
  bool interrupted = false;  // stopped by Ctrl-C before the duration
  std::int64_t steps = 0;    // physics steps this loop took
  double simulated_s = 0.0;  // sim.time() at the end
  double wall_s = 0.0;       // wall-clock time of the loop
  double real_time_factor() const {
    return wall_s > 0.0 ? simulated_s / wall_s : 0.0;
  }
};

class RunLoop {
 public:
  RunLoop(Simulation& sim, RunLoopOptions options);
  ~RunLoop();
  RunLoop(const RunLoop&) = delete;
  RunLoop& operator=(const RunLoop&) = delete;

  // `observer` after every `every`-th step (every >= 1).
  void Add(std::shared_ptr<Observer> observer, int every = 1);
  void Add(std::function<void(Simulation&)> observe, int every = 1);
  // Physics steps in `period_s` (rounded, at least 1): a rate for Add().
  int StepsPer(double period_s) const;
  // A CSV log at `path`: `row` fills one row of columns.size() values
  // every `every`-th step; closed (renamed into place) when the loop ends.
  void Log(const std::string& path, std::vector<std::string> columns, int every,
           std::function<void(std::vector<double>&)> row);
  // Video: the recorder renders whenever a frame is due, with the text
  // lines of `overlay` (may be empty); closed when the loop ends, or as
  // soon as `ended` (may be empty) returns true: a video that stops once
  // nothing more happens, while the run goes on without frames.
  void Record(std::unique_ptr<Recorder> recorder,
              std::function<std::vector<std::string>()> overlay = {},
              std::function<bool()> ended = {});

  // Steps until the duration or Ctrl-C, then finishes every observer. A
  // DivergenceError (Simulation::Step) or any other exception finishes
  // them and is rethrown.
  RunResult Run();

  // One step with its observers (benchmarks, tests); false without
  // stepping once the duration is reached or Ctrl-C is pending.
  bool Step();
  bool Done() const;

 private:
  struct Entry {
    std::shared_ptr<Observer> observer;
    int every = 1;
    int countdown = 1;  // steps until the next call
  };
  void Finish();

  Simulation& sim_;
  RunLoopOptions options_;
  double t_end_;  // stop at or after this simulated time [s]
  std::vector<Entry> observers_;
  std::unique_ptr<Progress> progress_;
  std::int64_t steps_ = 0;
  bool finished_ = false;
};

}  // namespace pg

#endif  // PG_RUN_RUN_LOOP_H_
