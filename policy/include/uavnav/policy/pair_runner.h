#pragma once
/**
 * @file
 * Runs two independent tasks at once: one on a helper thread, one on the caller.
 */

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace uavnav::policy {

/**
 * Runs task(0) and task(1), either both on the calling thread (serial, the default) or task(0)
 * on a persistent helper thread while the caller runs task(1). Used for SAC's two critics, whose
 * work per update is independent; the results are bit-identical either way, because each task
 * does the same operations in the same order. Run() does not allocate. Not copyable.
 */
class PairRunner {
 public:
  PairRunner() = default;
  ~PairRunner() { SetParallel(false); }
  PairRunner(const PairRunner&) = delete;
  PairRunner& operator=(const PairRunner&) = delete;

  /** Starts (true) or stops (false) the helper thread. */
  void SetParallel(bool parallel) {
    if (parallel == helper_.joinable()) return;
    if (parallel) {
      stop_ = false;
      helper_ = std::thread([this] { Loop(); });
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    helper_.join();
  }
  /** Whether a helper thread runs task(0). */
  bool parallel() const { return helper_.joinable(); }

  /** Runs task(0) and task(1) and returns when both are done; rethrows the first exception. */
  template <typename Task>
  void Run(Task& task) {
    if (!parallel()) {
      task(0);
      task(1);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      context_ = &task;
      call_ = [](void* context, int i) { (*static_cast<Task*>(context))(i); };
      error_ = nullptr;
      pending_ = true;
    }
    wake_.notify_one();
    std::exception_ptr mine;
    try {
      task(1);
    } catch (...) {
      mine = std::current_exception();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return !pending_; });
    if (error_) std::rethrow_exception(error_);
    if (mine) std::rethrow_exception(mine);
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return pending_ || stop_; });
      if (stop_) return;
      lock.unlock();
      std::exception_ptr error;
      try {
        call_(context_, 0);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      error_ = error;
      pending_ = false;
      done_.notify_one();
    }
  }

  std::thread helper_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  bool pending_ = false, stop_ = false;
  void* context_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  std::exception_ptr error_;
};

}  // namespace uavnav::policy
