#include "src/opt/thread_pool.h"

#include "src/sim/error.h"

namespace pg::opt {

ThreadPool::ThreadPool(int workers) : workers_(workers) {
  if (workers < 1) {
    throw pg::Error("ThreadPool: workers must be >= 1, got " +
                    std::to_string(workers));
  }
  for (int i = 1; i < workers; ++i)
    threads_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

// Takes indices one at a time (dynamic scheduling: rollouts of unequal
// length balance themselves) until none is left.
void ThreadPool::RunTasks() {
  for (;;) {
    std::size_t i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= n_) return;
      i = next_++;
    }
    std::exception_ptr error;
    try {
      (*task_)(i);
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (error) errors_[i] = error;
    if (++finished_ == n_) done_cv_.notify_all();
  }
}

void ThreadPool::WorkerLoop() {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    RunTasks();
  }
}

void ThreadPool::ParallelFor(std::size_t n,
                             const std::function<void(std::size_t)>& f) {
  if (n == 0) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &f;
    n_ = n;
    next_ = 0;
    finished_ = 0;
    errors_.assign(n, nullptr);
    ++generation_;
  }
  start_cv_.notify_all();
  RunTasks();
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return finished_ == n_; });
  task_ = nullptr;
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace pg::opt
