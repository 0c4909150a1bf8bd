#pragma once
/**
 * @file
 * Runs two independent tasks at once: one on a helper thread, one on the caller.
 */

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>

namespace uavnav::policy {

/**
 * Runs task(0) and task(1), either both on the calling thread (serial, the default) or task(0)
 * on a persistent helper thread while the caller runs task(1). Used by SAC's two-thread update,
 * whose halves of a batch are independent until their gradients are summed.
 *
 * A hand-over costs about a microsecond when both threads are on their own cores: the waiting
 * side spins for up to kSpinMicroseconds (a SAC update hands over a few times per millisecond)
 * before it sleeps on a condition variable, so an idle helper (between training chunks,
 * during validation) takes no CPU time. Run() does not allocate. Not copyable.
 */
class PairRunner {
 public:
  /** How long a waiting thread spins before it sleeps, microseconds. */
  static constexpr int kSpinMicroseconds = 200;

  PairRunner() = default;
  ~PairRunner() { SetParallel(false); }
  PairRunner(const PairRunner&) = delete;
  PairRunner& operator=(const PairRunner&) = delete;

  /** Starts (true) or stops (false) the helper thread. */
  void SetParallel(bool parallel) {
    if (parallel == helper_.joinable()) return;
    if (parallel) {
      stop_.store(false);
      helper_ = std::thread([this] { Loop(); });
      return;
    }
    stop_.store(true);
    Notify(&helper_sleeping_, &wake_);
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
    context_ = &task;
    call_ = [](void* context, int i) { (*static_cast<Task*>(context))(i); };
    error_ = nullptr;
    const uint64_t ticket = posted_.load(std::memory_order_relaxed) + 1;
    posted_.store(ticket);  // publishes context_, call_ and error_ to the helper
    Notify(&helper_sleeping_, &wake_);
    std::exception_ptr mine;
    try {
      task(1);
    } catch (...) {
      mine = std::current_exception();
    }
    Wait([&] { return finished_.load(std::memory_order_acquire) == ticket; }, &caller_sleeping_,
         &done_);
    if (error_) std::rethrow_exception(error_);
    if (mine) std::rethrow_exception(mine);
  }

 private:
  void Loop() {
    uint64_t seen = 0;
    for (;;) {
      Wait([&] { return posted_.load(std::memory_order_acquire) != seen || stop_.load(); },
           &helper_sleeping_, &wake_);
      if (stop_.load()) return;
      seen = posted_.load(std::memory_order_acquire);
      try {
        call_(context_, 0);
      } catch (...) {
        error_ = std::current_exception();
      }
      finished_.store(seen);  // publishes error_ to the caller
      Notify(&caller_sleeping_, &done_);
    }
  }

  // Spins until ready() or kSpinMicroseconds have passed, then sleeps on `cv` until ready().
  // `sleeping` is set (seq_cst) before the predicate is checked under the lock; Notify() reads
  // it (seq_cst) after the state change, so one of the two always sees the other.
  template <typename Ready>
  void Wait(Ready ready, std::atomic<bool>* sleeping, std::condition_variable* cv) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinMicroseconds);
    for (int i = 1;; ++i) {
      if (ready()) return;
      Pause();
      if (i % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    sleeping->store(true);
    cv->wait(lock, ready);
    sleeping->store(false);
  }
  // Wakes the other side if it sleeps (after the caller changed the state it waits on).
  void Notify(std::atomic<bool>* sleeping, std::condition_variable* cv) {
    if (!sleeping->load()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    cv->notify_one();
  }
  static void Pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  std::thread helper_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<uint64_t> posted_{0}, finished_{0};
  std::atomic<bool> stop_{false}, helper_sleeping_{false}, caller_sleeping_{false};
  void* context_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  std::exception_ptr error_;
};

}  // namespace uavnav::policy
