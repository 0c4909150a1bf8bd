#include "worker_pool.h"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace uavnav::python {
namespace {

// Spin 0: every worker sleeps between jobs and is woken; the default: it is still polling.
const std::chrono::microseconds kSpins[] = {std::chrono::microseconds(0), WorkerPool::kDefaultSpin};

// A job sharing `items` out dynamically, as the VectorEnv's jobs do; item `bad` throws.
void RunItems(WorkerPool& pool, int items, int bad, std::atomic<int>* done) {
  std::atomic<int> next{0};
  pool.Run([&](int) {
    for (int i = next++; i < items; i = next++) {
      if (i == bad) throw std::runtime_error("item " + std::to_string(i) + " failed");
      ++*done;
    }
  });
}

TEST_CASE("WorkerPool hands a job's exception to the caller, from any thread", "[python][threads]") {
  for (int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    for (int bad : {0, 5, 99}) {
      std::atomic<int> done{0};
      CHECK_THROWS_WITH(RunItems(pool, 100, bad, &done), "item " + std::to_string(bad) + " failed");
    }
    // The pool still works after a failed job.
    std::atomic<int> done{0};
    RunItems(pool, 100, -1, &done);
    CHECK(done == 100);
  }
}

TEST_CASE("WorkerPool rethrows a worker's exception when the caller's own share succeeds",
          "[python][threads]") {
  for (const std::chrono::microseconds spin : kSpins) {
    WorkerPool pool(2, spin);
    for (int round = 0; round < 50; ++round) {
      std::atomic<bool> started{false};
      // The caller's share waits until worker 1 is inside the job (it joins while job(0)
      // runs), so worker 1 runs and throws every round.
      CHECK_THROWS_WITH(pool.Run([&](int worker) {
        if (worker == 1) {
          started = true;
          throw std::logic_error("worker 1");
        }
        while (!started) std::this_thread::yield();
      }),
                        "worker 1");
    }
  }
  CHECK_THROWS_WITH(WorkerPool(0), "threads: must be >= 1, got 0");
}

TEST_CASE("WorkerPool runs every job once per joined worker, spinning or asleep between jobs",
          "[python][threads]") {
  for (const std::chrono::microseconds spin : kSpins) {
    for (int threads : {2, 3}) {
      WorkerPool pool(threads, spin);
      for (int round = 0; round < 2000; ++round) {
        std::atomic<int> done{0};
        std::atomic<int> calls[3] = {0, 0, 0};
        RunItems(pool, 16, -1, &done);
        REQUIRE(done == 16);
        // A worker joins one job at most once, however late it wakes.
        pool.Run([&](int worker) { ++calls[worker]; });
        for (int w = 0; w < threads; ++w) REQUIRE(calls[w] <= 1);
        REQUIRE(calls[0] == 1);
        // Now and then the pool idles for longer than the spin: its workers fall asleep.
        if (round % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
  }
}

}  // namespace
}  // namespace uavnav::python
