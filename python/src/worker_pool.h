#pragma once
/** @file A fixed set of threads that run one job at a time (the VectorEnv's two cores). */

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace uavnav::python {

/**
 * Runs a job on `threads` workers: the calling thread is worker 0, threads − 1 others wait
 * between jobs. A waiting worker first spins for up to `spin` on an atomic job counter (a
 * VectorEnv steps again within microseconds, far sooner than a sleeping thread is woken), then
 * sleeps on a condition variable, so an idle pool costs no CPU; a job for spinning workers
 * makes no system call. The job must share its work out dynamically (e.g. an atomic index),
 * because a worker that joins only after the calling thread has finished its own call skips
 * the job: on a busy machine, Run() then never waits for a thread the scheduler has not run
 * yet. When calls throw, Run() still waits for every started call, then rethrows the first
 * exception to its caller (job(0)'s, else the first a worker threw; a worker thread never
 * lets one escape: no std::terminate). Run() is not reentrant; one caller at a time.
 */
class WorkerPool {
 public:
  /** How long an idle worker spins before it sleeps, by default. */
  static constexpr std::chrono::microseconds kDefaultSpin{200};

  /** @param threads ≥ 1. @param spin how long an idle worker polls before it sleeps. */
  explicit WorkerPool(int threads, std::chrono::microseconds spin = kDefaultSpin);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /**
   * Calls job(0) on this thread and job(w) on each worker w that joins before job(0)
   * returned; returns when every call that started has returned.
   * @throws the first exception any call threw.
   */
  void Run(const std::function<void(int worker)>& job);

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  // state_ = 2 · job number + 1 while workers may join that job (+ 0 once it is closed).
  static uint64_t Job(uint64_t state) { return state >> 1; }
  static bool Open(uint64_t state) { return (state & 1) != 0; }

  void Loop(int worker);
  // Waits (spin, then sleep) for a job newer than `seen`; returns its state, or 0 on stop.
  uint64_t AwaitJob(uint64_t seen);
  void Leave();

  const std::chrono::microseconds spin_;
  std::atomic<uint64_t> state_{0};
  std::atomic<const std::function<void(int)>*> job_{nullptr};
  std::atomic<int> running_{0};              // workers that joined the current job
  std::atomic<int> sleepers_{0};             // workers asleep on wake_
  std::atomic<bool> caller_waiting_{false};  // Run() asleep on finished_
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // for the condition variables and error_
  std::condition_variable wake_;
  std::condition_variable finished_;
  std::exception_ptr error_;  // the current job's first worker exception
  std::vector<std::thread> workers_;
};

}  // namespace uavnav::python
