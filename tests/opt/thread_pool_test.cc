#include "src/opt/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/sim/error.h"

namespace pg::opt {
namespace {

TEST(ThreadPoolTest, EveryIndexRunsExactlyOnce) {
  for (int workers : {1, 2, 4, 7}) {
    ThreadPool pool(workers);
    for (std::size_t n : {1u, 3u, 100u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      pool.ParallelFor(n, [&](std::size_t i) { hits[i]++; });
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hits[i].load(), 1) << workers << " workers, n " << n;
      }
    }
  }
}

TEST(ThreadPoolTest, RethrowsTheLowestIndexError) {
  ThreadPool pool(3);
  try {
    pool.ParallelFor(50, [](std::size_t i) {
      if (i % 10 == 7) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 7");
  }
  // the pool stays usable after an error
  std::atomic<int> sum = 0;
  pool.ParallelFor(10, [&](std::size_t i) { sum += static_cast<int>(i); });
  EXPECT_EQ(sum.load(), 45);
}

TEST(ThreadPoolTest, RefusesZeroWorkers) {
  EXPECT_THROW(ThreadPool(0), pg::Error);
}

}  // namespace
}  // namespace pg::opt
