#pragma once
/** @file A fixed set of threads that run one job at a time (the VectorEnv's two cores). */

#include <condition_variable>
#include <exception>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace uavnav::python {

/**
 * Runs a job on `threads` workers: the calling thread is worker 0, threads − 1 others wait on a
 * condition variable between jobs (no spinning: the machine may be shared). The job must share
 * its work out dynamically (e.g. an atomic index), because a worker that wakes only after the
 * calling thread has finished its own call skips the job: on a busy machine, Run() then never
 * waits for a thread the scheduler has not run yet. When calls throw, Run() still waits for
 * every started call, then rethrows the first exception to its caller (a worker thread never
 * lets one escape: no std::terminate). Run() is not reentrant; one caller at a time.
 */
class WorkerPool {
 public:
  /** @param threads ≥ 1. */
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /**
   * Calls job(0) on this thread and job(w) on each worker w that wakes up before job(0)
   * returned; returns when every call that started has returned.
   * @throws the first exception any call threw.
   */
  void Run(const std::function<void(int worker)>& job);

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void Loop(int worker);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  const std::function<void(int)>* job_ = nullptr;
  uint64_t generation_ = 0;
  bool open_ = false;  // workers may still join the current job
  int running_ = 0;    // workers inside the current job
  bool stop_ = false;
  std::exception_ptr error_;  // the current job's first exception
  std::vector<std::thread> workers_;
};

}  // namespace uavnav::python
