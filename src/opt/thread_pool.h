// A fixed pool of worker threads for evaluating independent candidates.
// ParallelFor(n, f) calls f(i) once for every i in [0, n) and returns when
// all calls are done. Which thread runs which i is unspecified, so f must
// write only to slot i of its output: then the result does not depend on the
// number of workers. With one worker everything runs on the calling thread.
#ifndef PG_OPT_THREAD_POOL_H_
#define PG_OPT_THREAD_POOL_H_

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pg::opt {

class ThreadPool {
 public:
  // workers >= 1: the calling thread plus workers - 1 pool threads.
  explicit ThreadPool(int workers);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int workers() const { return workers_; }
  // Runs f(0) .. f(n-1); rethrows the first exception any call threw (the
  // one with the lowest index, so that the error too is deterministic).
  void ParallelFor(std::size_t n, const std::function<void(std::size_t)>& f);

 private:
  void WorkerLoop();
  void RunTasks();

  int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t n_ = 0, next_ = 0, finished_ = 0;
  std::size_t generation_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace pg::opt

#endif  // PG_OPT_THREAD_POOL_H_
