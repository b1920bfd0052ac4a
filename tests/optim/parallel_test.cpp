// optim::parallelFor / parallelForWorkers: every index runs once on any
// thread count, workers are numbered 0 .. threads−1, uneven tasks are
// shared out as they finish, and the failure reported is the lowest failing
// index however the threads are timed.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "optim/optim.h"

namespace golfdrive::optim {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(5), std::size_t(97)}) {
      std::vector<std::atomic<int>> runs(count);
      std::mutex m;
      std::set<int> workers;
      parallelForWorkers(count, threads, [&](std::size_t i, int worker) {
        ++runs[i];
        std::lock_guard<std::mutex> lock(m);
        workers.insert(worker);
      });
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << i << " on " << threads;
      for (int w : workers) {
        EXPECT_GE(w, 0);
        EXPECT_LT(w, threads);
      }
    }
  }
}

// One slow task at index 0: with contiguous blocks its worker would also
// own indices 1 .. n/2 − 1; taking the next free index, the other worker
// runs all of them while the slow one is busy.
TEST(ParallelFor, SharesUnevenTasksAsTheyFinish) {
  constexpr std::size_t kCount = 8;
  std::vector<int> worker_of(kCount, -1);
  parallelForWorkers(kCount, 2, [&](std::size_t i, int worker) {
    if (i == 0) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    worker_of[i] = worker;
  });
  for (std::size_t i = 1; i < kCount; ++i)
    EXPECT_NE(worker_of[i], worker_of[0]) << "index " << i << " waited behind the slow task";
}

// Index 6 fails at once, index 1 only after a pause: the error of index 1
// is the one reported, and every index below it has run.
TEST(ParallelFor, ReportsTheLowestFailingIndex) {
  std::vector<std::atomic<int>> runs(10);
  try {
    parallelFor(10, 2, [&](std::size_t i) {
      ++runs[i];
      if (i == 6) throw std::runtime_error("index 6");
      if (i == 1) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        throw std::runtime_error("index 1");
      }
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "index 1");
  }
  EXPECT_EQ(runs[0].load(), 1);
  EXPECT_EQ(runs[1].load(), 1);
}

}  // namespace
}  // namespace golfdrive::optim
