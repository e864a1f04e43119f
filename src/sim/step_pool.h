// A small pool of threads for work that comes in short, regular bursts
// (every physics step of a partitioned swarm, ~10-500 us each): Run(n, f)
// calls f(0) .. f(n-1) once each, the calling thread taking part, and
// returns when all are done. Idle workers spin for a short while before
// they sleep, so back-to-back steps cost no system call.
//
// Which thread runs which index is unspecified: f(i) must write only what
// belongs to i, so that results do not depend on the thread count.
#ifndef PG_SIM_STEP_POOL_H_
#define PG_SIM_STEP_POOL_H_

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pg {

class StepPool {
 public:
  // threads >= 1: the calling thread plus threads - 1 workers
  explicit StepPool(int threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs f(0) .. f(n-1); rethrows the exception of the lowest index that
  // threw (so that an error, too, does not depend on the thread count).
  void Run(int n, const std::function<void(int)>& f);

 private:
  void WorkerLoop();
  void Drain(std::uint64_t generation);
  void Wake();

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  // (generation << 32) | next index: a thread of an older burst sees the
  // generation change and takes nothing
  std::atomic<std::uint64_t> ticket_{0xffffffffull << 32};
  std::atomic<int> done_{0};
  std::atomic<bool> stop_{false};
  // sleeping workers (after their spin) wait here for a new generation
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<int> sleepers_{0};
  std::atomic<const std::function<void(int)>*> task_{nullptr};
  std::atomic<int> n_{0};
  std::vector<std::exception_ptr> errors_;
};

}  // namespace pg

#endif  // PG_SIM_STEP_POOL_H_
