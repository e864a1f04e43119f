#include "src/run/run_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "src/io/interrupt.h"
#include "src/sim/error.h"

namespace pg {
namespace {

class FunctionObserver : public Observer {
 public:
  explicit FunctionObserver(std::function<void(Simulation&)> f)
      : f_(std::move(f)) {}
  void Observe(Simulation& sim) override { f_(sim); }

 private:
  std::function<void(Simulation&)> f_;
};

class CsvObserver : public Observer {
 public:
  CsvObserver(const std::string& path, std::vector<std::string> columns,
              std::function<void(std::vector<double>&)> row)
      : log_(path, std::move(columns), 1), row_(std::move(row)) {}
  void Observe(Simulation&) override {
    values_.clear();
    row_(values_);
    log_.Log(values_);
  }
  void Finish(Simulation&) override { log_.Close(); }

 private:
  CsvLog log_;
  std::function<void(std::vector<double>&)> row_;
  std::vector<double> values_;
};

class VideoObserver : public Observer {
 public:
  VideoObserver(std::unique_ptr<Recorder> recorder,
                std::function<std::vector<std::string>()> overlay,
                std::function<bool()> ended)
      : recorder_(std::move(recorder)),
        overlay_(std::move(overlay)),
        ended_(std::move(ended)) {}
  void Observe(Simulation& sim) override {
    if (closed_) return;
    if (ended_ && ended_()) {
      Close();
      return;
    }
    recorder_->Observe(sim.model(), sim.data(),
                       overlay_ ? overlay_() : std::vector<std::string>{});
  }
  void Finish(Simulation&) override { Close(); }

 private:
  void Close() {
    if (closed_) return;
    closed_ = true;
    recorder_->Close();
  }
  std::unique_ptr<Recorder> recorder_;
  std::function<std::vector<std::string>()> overlay_;
  std::function<bool()> ended_;
  bool closed_ = false;
};

}  // namespace

RunLoop::RunLoop(Simulation& sim, RunLoopOptions options)
    : sim_(sim),
      options_(std::move(options)),
      t_end_(options_.duration_s - 0.5 * sim.timestep()) {}

RunLoop::~RunLoop() = default;

void RunLoop::Add(std::shared_ptr<Observer> observer, int every) {
  if (every < 1) {
    throw Error("RunLoop: observer rate must be at least 1 step, got " +
                std::to_string(every));
  }
  // due at the next tick that is a multiple of `every`
  const int countdown = every - static_cast<int>(sim_.tick() % every);
  observers_.push_back({std::move(observer), every, countdown});
}

void RunLoop::Add(std::function<void(Simulation&)> observe, int every) {
  Add(std::make_shared<FunctionObserver>(std::move(observe)), every);
}

int RunLoop::StepsPer(double period_s) const {
  return std::max(1, static_cast<int>(std::lround(period_s / sim_.timestep())));
}

void RunLoop::Log(const std::string& path, std::vector<std::string> columns,
                  int every, std::function<void(std::vector<double>&)> row) {
  Add(std::make_shared<CsvObserver>(path, std::move(columns), std::move(row)),
      every);
}

void RunLoop::Record(std::unique_ptr<Recorder> recorder,
                     std::function<std::vector<std::string>()> overlay,
                     std::function<bool()> ended) {
  Add(std::make_shared<VideoObserver>(std::move(recorder), std::move(overlay),
                                      std::move(ended)));
}

bool RunLoop::Done() const { return sim_.time() >= t_end_ || Interrupted(); }

bool RunLoop::Step() {
  if (Done()) return false;
  sim_.Step();
  ++steps_;
  // a countdown per observer: no division in the per-step path
  for (Entry& e : observers_) {
    if (--e.countdown == 0) {
      e.countdown = e.every;
      e.observer->Observe(sim_);
    }
  }
  if (progress_) progress_->Update(sim_.time());
  return true;
}

void RunLoop::Finish() {
  if (finished_) return;
  finished_ = true;
  if (progress_) progress_->Finish();
  for (const Entry& e : observers_) e.observer->Finish(sim_);
}

RunResult RunLoop::Run() {
  if (options_.progress) {
    progress_ =
        std::make_unique<Progress>(options_.label, options_.duration_s, true);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    while (Step()) {
    }
  } catch (...) {
    // divergence (or any failure): keep what was logged, then report
    Finish();
    throw;
  }
  Finish();
  RunResult r;
  r.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  r.steps = steps_;
  r.simulated_s = sim_.time();
  r.interrupted = Interrupted();
  return r;
}

}  // namespace pg
