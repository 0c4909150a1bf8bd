// PairRunner: both tasks run, and a throwing task's exception reaches the caller.
#include "uavnav/policy/pair_runner.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace uavnav::policy {
namespace {

TEST_CASE("PairRunner runs both tasks, serial or on the helper thread", "[threads]") {
  for (bool parallel : {false, true}) {
    PairRunner runner;
    runner.SetParallel(parallel);
    CHECK(runner.parallel() == parallel);
    int done[2] = {0, 0};
    auto task = [&](int i) { ++done[i]; };
    for (int round = 0; round < 100; ++round) runner.Run(task);
    CHECK(done[0] == 100);
    CHECK(done[1] == 100);
  }
}

TEST_CASE("PairRunner wakes a helper that went to sleep, and hands over memory", "[threads]") {
  PairRunner runner;
  runner.SetParallel(true);
  std::vector<int> data(1000, 0);
  for (int round = 0; round < 20; ++round) {
    // Each task writes its half; the caller then reads both halves.
    auto task = [&](int i) {
      for (int k = i * 500; k < (i + 1) * 500; ++k) data[static_cast<size_t>(k)] += k;
    };
    runner.Run(task);
    // Longer than the spin: the helper (and then the caller) sleep on the condition variable.
    if (round % 5 == 0)
      std::this_thread::sleep_for(std::chrono::microseconds(3 * PairRunner::kSpinMicroseconds));
  }
  for (int k = 0; k < 1000; ++k) CHECK(data[static_cast<size_t>(k)] == 20 * k);
}

TEST_CASE("PairRunner hands either task's exception to the caller (no std::terminate)", "[threads]") {
  for (bool parallel : {false, true}) {
    INFO((parallel ? "helper thread" : "serial"));
    PairRunner runner;
    runner.SetParallel(parallel);
    for (int bad : {0, 1}) {
      // task(0) runs on the helper thread when parallel, task(1) on the caller.
      auto task = [bad](int i) {
        if (i == bad) throw std::runtime_error("critic " + std::to_string(i) + " failed");
      };
      CHECK_THROWS_WITH(runner.Run(task), "critic " + std::to_string(bad) + " failed");
    }
    // Both throw: the helper's (task 0) is reported first; the runner still works afterwards.
    auto both = [](int i) { throw std::runtime_error("task " + std::to_string(i)); };
    CHECK_THROWS_WITH(runner.Run(both), "task 0");
    int done = 0;
    auto fine = [&done](int) { ++done; };
    runner.Run(fine);
    CHECK(done == 2);
  }
}

}  // namespace
}  // namespace uavnav::policy
