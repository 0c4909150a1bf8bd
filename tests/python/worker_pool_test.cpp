#include "worker_pool.h"

#include <catch2/catch.hpp>
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

namespace uavnav::python {
namespace {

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
  WorkerPool pool(2);
  for (int round = 0; round < 50; ++round) {
    std::atomic<bool> started{false};
    // The caller's share waits until worker 1 is inside the job (it joins while job(0) runs),
    // so worker 1 runs and throws every round.
    CHECK_THROWS_WITH(pool.Run([&](int worker) {
      if (worker == 1) {
        started = true;
        throw std::logic_error("worker 1");
      }
      while (!started) std::this_thread::yield();
    }),
                      "worker 1");
  }
  CHECK_THROWS_WITH(WorkerPool(0), "threads: must be >= 1, got 0");
}

}  // namespace
}  // namespace uavnav::python
