// The thread pool: parallel_for and WorkerPool call every index exactly once, results do not
// depend on the number of threads, and the first exception comes back to the caller.
#include "rpb/learning/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace rpb {
namespace {

TEST(ParallelFor, CallsEveryIndexOnceAndRethrowsTheFirstFailure) {
  std::vector<std::atomic<int>> calls(100);
  parallel_for(100, 3, [&](int i) { calls[static_cast<std::size_t>(i)].fetch_add(1); });
  for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
  EXPECT_THROW(parallel_for(10, 2,
                            [](int i) {
                              if (i == 4) throw std::runtime_error("task 4");
                            }),
               std::runtime_error);
  EXPECT_THROW(parallel_for(1, 0, [](int) {}), std::invalid_argument);
}

TEST(WorkerPool, CallsEveryIndexOnceInEveryBatchForAnyBlockAndThreadCount) {
  for (const int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (const int block : {1, 7, 64, 1000}) {
      std::vector<int> calls(257, 0);
      for (int batch = 0; batch < 50; ++batch)
        pool.run(257, block, [&](int begin, int end) {
          EXPECT_LE(end - begin, block);
          for (int i = begin; i < end; ++i)
            ++calls[static_cast<std::size_t>(i)];  // each index owned by one block
        });
      for (const int c : calls) ASSERT_EQ(c, 50) << "threads " << threads << " block " << block;
    }
  }
}

TEST(WorkerPool, ResultsDoNotDependOnTheNumberOfThreads) {
  const auto compute = [](int threads) {
    WorkerPool pool(threads);
    std::vector<double> out(1000);
    pool.run(1000, 16, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) out[static_cast<std::size_t>(i)] = 1.0 / (1 + i);
    });
    return std::accumulate(out.begin(), out.end(), 0.0);
  };
  EXPECT_EQ(compute(1), compute(2));
  EXPECT_EQ(compute(1), compute(4));
}

TEST(WorkerPool, RethrowsTheFirstFailureAndStaysUsable) {
  {  // On one thread the blocks after the failing one never start.
    WorkerPool alone(1);
    int later = 0;
    EXPECT_THROW(alone.run(100, 1,
                           [&](int begin, int) {
                             if (begin == 3) throw std::runtime_error("block 3");
                             later += begin > 3;
                           }),
                 std::runtime_error);
    EXPECT_EQ(later, 0);
  }
  WorkerPool pool(2);
  EXPECT_THROW(pool.run(100, 1,
                        [&](int begin, int) {
                          if (begin == 3) throw std::runtime_error("block 3");
                        }),
               std::runtime_error);
  int sum = 0;
  pool.run(10, 10, [&](int begin, int end) { sum += end - begin; });
  EXPECT_EQ(sum, 10);
  pool.run(0, 1, [](int, int) { FAIL() << "an empty batch calls nothing"; });
  EXPECT_THROW(pool.run(5, 0, [](int, int) {}), std::invalid_argument);
  EXPECT_THROW(WorkerPool(0), std::invalid_argument);
}

}  // namespace
}  // namespace rpb
