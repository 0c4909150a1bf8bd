#include "worker_pool.h"

#include <stdexcept>
#include <string>

namespace uavnav::python {
namespace {

void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Polls done() until it returns true (then true) or `budget` has passed (then false).
template <typename Done>
bool SpinUntil(Done&& done, std::chrono::microseconds budget) {
  const auto deadline = std::chrono::steady_clock::now() + budget;
  for (int k = 1;; ++k) {
    if (done()) return true;
    if (k % 64 == 0 && std::chrono::steady_clock::now() >= deadline) return false;
    CpuRelax();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads, std::chrono::microseconds spin) : spin_(spin) {
  if (threads < 1) throw std::invalid_argument("threads: must be >= 1, got " + std::to_string(threads));
  for (int w = 1; w < threads; ++w) workers_.emplace_back(&WorkerPool::Loop, this, w);
}

WorkerPool::~WorkerPool() {
  stop_ = true;
  { std::lock_guard<std::mutex> lock(mutex_); }  // a worker between its check and its wait
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

// The atomics below are sequentially consistent on purpose: "publish a value, then read the
// other side's flag" pairs (state_/sleepers_, running_/state_, running_/caller_waiting_) need
// the single total order, or a worker could miss a job or Run() a finished worker.
void WorkerPool::Run(const std::function<void(int)>& job) {
  if (workers_.empty()) {
    job(0);
    return;
  }
  job_ = &job;
  const uint64_t number = Job(state_) + 1;
  state_ = 2 * number + 1;
  if (sleepers_ > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    wake_.notify_all();
  }
  std::exception_ptr mine;
  try {
    job(0);
  } catch (...) {
    mine = std::current_exception();
  }
  state_ = 2 * number;  // late joiners skip this job: its work is all taken
  // Even when job(0) threw: the workers still use `job`, which dies when Run returns.
  if (!SpinUntil([this] { return running_ == 0; }, spin_)) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_waiting_ = true;
    finished_.wait(lock, [this] { return running_ == 0; });
    caller_waiting_ = false;
  }
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error = mine ? mine : error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

uint64_t WorkerPool::AwaitJob(uint64_t seen) {
  uint64_t state = 0;
  auto ready = [&] {
    state = state_;
    if (Job(state) != seen && !Open(state)) seen = Job(state);  // over before we saw it
    return stop_ || Job(state) != seen;
  };
  if (!SpinUntil(ready, spin_)) {
    std::unique_lock<std::mutex> lock(mutex_);
    ++sleepers_;
    wake_.wait(lock, ready);
    --sleepers_;
  }
  return stop_ ? 0 : state;
}

void WorkerPool::Loop(int worker) {
  uint64_t seen = 0;  // the last job this worker joined or skipped
  for (;;) {
    const uint64_t state = AwaitJob(seen);
    if (state == 0) return;
    seen = Job(state);
    ++running_;
    // Still open after we joined: Run() waits for us (it closes, then reads running_).
    if (state_ == state) {
      try {
        (*job_.load())(worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
    Leave();
  }
}

void WorkerPool::Leave() {
  if (--running_ == 0 && caller_waiting_) {
    { std::lock_guard<std::mutex> lock(mutex_); }  // Run() between its check and its wait
    finished_.notify_one();
  }
}

}  // namespace uavnav::python
