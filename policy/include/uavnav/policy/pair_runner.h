#pragma once
/**
 * @file
 * Runs two independent tasks at once: on a helper thread and on the caller.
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
 * Runs task(0) and task(1), either both on the calling thread (serial, the default) or on the
 * caller and a persistent helper thread, each taking the next task not yet taken: when the
 * helper is late (its core busy with another process), the caller runs both rather than wait.
 * Tasks must therefore not depend on which thread runs them. Used by SAC's two-thread update,
 * whose halves of a batch are independent until their gradients are summed.
 *
 * A hand-over costs about a microsecond when both threads have their own cores: a waiting
 * thread spins for up to kSpinMicroseconds (a SAC update hands over a few times per
 * millisecond) before it sleeps on a condition variable, so an idle helper (between training
 * chunks, during validation) takes no CPU time. Run() does not allocate. Not copyable.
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
  /** Whether a helper thread shares the tasks. */
  bool parallel() const { return helper_.joinable(); }

  /**
   * Runs task(0) and task(1) and returns when both are done. When a task throws, the
   * exception of the lower-numbered throwing task is rethrown (after both have finished).
   */
  template <typename Task>
  void Run(Task& task) {
    if (!parallel()) {
      task(0);
      task(1);
      return;
    }
    context_ = &task;
    call_ = [](void* context, int i) { (*static_cast<Task*>(context))(i); };
    errors_[0] = errors_[1] = nullptr;
    completed_.store(0);
    ++ticket_;
    claims_.store(ticket_ << 2);  // publishes the task; no part taken yet
    Notify(&helper_sleeping_, &wake_);
    Work(ticket_);
    Wait([this] { return completed_.load() == 2; }, &caller_sleeping_, &done_);
    for (const std::exception_ptr& error : errors_) {
      if (error) std::rethrow_exception(error);
    }
  }

 private:
  // Takes and runs the parts of `ticket` that nobody has taken yet. claims_ holds the ticket
  // (high bits) and the number of parts taken (low two bits).
  void Work(uint64_t ticket) {
    uint64_t claims = claims_.load();
    while ((claims >> 2) == ticket && (claims & 3) < 2) {
      if (!claims_.compare_exchange_weak(claims, claims + 1)) continue;
      const int part = static_cast<int>(claims & 3);
      try {
        call_(context_, part);
      } catch (...) {
        errors_[part] = std::current_exception();
      }
      if (completed_.fetch_add(1) + 1 == 2) Notify(&caller_sleeping_, &done_);
      claims = claims_.load();
    }
  }

  void Loop() {
    uint64_t seen = 0;
    for (;;) {
      Wait([&] { return (claims_.load() >> 2) != seen || stop_.load(); }, &helper_sleeping_,
           &wake_);
      if (stop_.load()) return;
      seen = claims_.load() >> 2;
      Work(seen);
    }
  }

  // Spins until ready() or kSpinMicroseconds have passed, then sleeps on `cv` until ready().
  // `sleeping` is set (seq_cst) before the predicate is checked under the lock; Notify() reads
  // it (seq_cst) after the state change, so one of the two always sees the other.
  template <typename Ready>
  void Wait(Ready ready, std::atomic<bool>* sleeping, std::condition_variable* cv) {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinMicroseconds);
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
  uint64_t ticket_ = 0;  // the caller's count of Run() calls
  std::atomic<uint64_t> claims_{0};
  std::atomic<int> completed_{0};
  std::atomic<bool> stop_{false}, helper_sleeping_{false}, caller_sleeping_{false};
  void* context_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  std::exception_ptr errors_[2];
};

}  // namespace uavnav::policy
