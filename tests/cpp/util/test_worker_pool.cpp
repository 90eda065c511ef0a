#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ndacatch/util/worker_pool.hpp"

using ndacatch::WorkerPool;

TEST(WorkerPool, RunsEveryIndexOnceOverManyRuns) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  for (int run = 0; run < 200; ++run) {
    const int n = run % 17;
    std::vector<std::atomic<int>> hits(n);
    pool.run(n, [&](int i) { hits[i].fetch_add(1); });
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "run " << run << " index " << i;
  }
}

TEST(WorkerPool, RunsAfterItsThreadsWentToSleep) {
  WorkerPool pool(2);
  for (int run = 0; run < 5; ++run) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));  // past the spin: the helper sleeps
    std::vector<std::atomic<int>> hits(8);
    pool.run(8, [&](int i) { hits[i].fetch_add(1); });
    for (int i = 0; i < 8; ++i) ASSERT_EQ(hits[i].load(), 1) << "run " << run << " index " << i;
  }
}

TEST(WorkerPool, UsesItsHelperThreads) {
  WorkerPool pool(2);
  std::atomic<int> waiting{0};
  std::vector<std::thread::id> ids(2);
  // Each of the two tasks waits for the other: one thread alone would never finish both.
  pool.run(2, [&](int i) {
    ids[i] = std::this_thread::get_id();
    waiting.fetch_add(1);
    while (waiting.load() < 2) std::this_thread::yield();
  });
  EXPECT_NE(ids[0], ids[1]);
}

TEST(WorkerPool, RethrowsATasksErrorAfterTheRun) {
  WorkerPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.run(10,
                        [&](int i) {
                          ran.fetch_add(1);
                          if (i == 3) throw std::runtime_error("task 3");
                        }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 10);
  pool.run(4, [&](int) { ran.fetch_add(1); });  // still usable
  EXPECT_EQ(ran.load(), 14);
}

TEST(WorkerPool, BadSizesAreClearErrors) {
  EXPECT_THROW(WorkerPool(0), std::invalid_argument);
  WorkerPool pool(1);
  EXPECT_THROW(pool.run(-1, [](int) {}), std::invalid_argument);
}
