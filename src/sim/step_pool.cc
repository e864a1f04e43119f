#include "src/sim/step_pool.h"

#include <chrono>

#include "src/sim/error.h"

namespace pg {
namespace {

// how long an idle worker spins before it sleeps on the generation counter
constexpr auto kSpin = std::chrono::microseconds(300);
// a ticket no generation's tag matches (tags skip 2^32 - 1)
constexpr std::uint64_t kClosed = 0xffffffffull << 32;

inline void Relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

StepPool::StepPool(int threads) {
  if (threads < 1)
    throw Error("StepPool: need at least one thread, got " +
                std::to_string(threads));
  for (int i = 1; i < threads; ++i)
    workers_.emplace_back([this] { WorkerLoop(); });
}

StepPool::~StepPool() {
  stop_.store(true);
  generation_.fetch_add(1);
  Wake();
  for (auto& t : workers_) t.join();
}

void StepPool::Drain(std::uint64_t generation) {
  const std::uint64_t tag = (generation & 0xffffffffu) << 32;
  for (;;) {
    std::uint64_t t = ticket_.load(std::memory_order_acquire);
    int i = 0;
    do {
      if ((t & ~0xffffffffull) != tag) return;
      i = static_cast<int>(t & 0xffffffffu);
      if (i >= n_.load(std::memory_order_acquire)) return;
    } while (
        !ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel));
    try {
      (*task_.load(std::memory_order_acquire))(i);
    } catch (...) {
      errors_[i] = std::current_exception();
    }
    done_.fetch_add(1, std::memory_order_acq_rel);
  }
}

void StepPool::Wake() {
  if (sleepers_.load() == 0) return;
  std::lock_guard lock(mutex_);
  wake_.notify_all();
}

void StepPool::WorkerLoop() {
  // the generation at construction: a worker that starts late still sees
  // every burst after it (and the stop) as a change
  std::uint64_t seen = 0;
  for (;;) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    std::uint64_t g = generation_.load(std::memory_order_acquire);
    for (int k = 0; g == seen && !stop_.load(std::memory_order_acquire); ++k) {
      Relax();
      if ((k & 63) == 63 && std::chrono::steady_clock::now() > until) {
        std::unique_lock lock(mutex_);
        sleepers_.fetch_add(1);  // seq_cst, against Wake()'s load
        wake_.wait(lock,
                   [&] { return generation_.load() != seen || stop_.load(); });
        sleepers_.fetch_sub(1);
      }
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_acquire)) return;
    Drain(g);
  }
}

void StepPool::Run(int n, const std::function<void(int)>& f) {
  if (n <= 0) return;
  // the last burst closed its ticket (no generation's tag), so no worker
  // takes anything while the task, count and error slots are replaced
  errors_.assign(n, nullptr);
  task_.store(&f, std::memory_order_release);
  done_.store(0, std::memory_order_release);
  n_.store(n, std::memory_order_release);
  std::uint64_t g = generation_.load(std::memory_order_relaxed) + 1;
  if ((g & 0xffffffffu) == 0xffffffffu) ++g;
  ticket_.store((g & 0xffffffffu) << 32, std::memory_order_release);
  generation_.store(g);  // seq_cst, against the sleepers' count
  Wake();
  Drain(g);
  while (done_.load(std::memory_order_acquire) < n) Relax();
  ticket_.store(kClosed, std::memory_order_release);
  for (int i = 0; i < n; ++i) {
    if (errors_[i]) std::rethrow_exception(errors_[i]);
  }
}

}  // namespace pg
