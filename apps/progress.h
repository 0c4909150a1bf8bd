#pragma once
/** @file Progress of long work (bench, eval, train) on stderr, one format for every command. */

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace uavnav::apps {

/** "42 s", "12 min 05 s", "3 h 07 min": a duration as a person reads it (seconds >= 0). */
std::string FormatDuration(double seconds);

/**
 * Reports "<command>: <label> <done>/<total>  <elapsed>, <left> left  <extra>" on stderr. On a
 * terminal the line rewrites itself (about 100 updates per label); in a log file (stderr not a
 * terminal) it prints `log_lines` plain lines per label, so logs stay short and readable. The
 * time left extrapolates the rate since the label's first report. Quiet prints nothing.
 * Not thread-safe: call from one thread at a time (the runners' progress callbacks are).
 */
class ProgressPrinter {
 public:
  ProgressPrinter(std::string command, bool quiet, int log_lines);

  /** One report: `done` of `total` units of `label` (a new label restarts the clock). */
  void Report(const std::string& label, int64_t done, int64_t total, const std::string& extra = "");

 private:
  std::string command_;
  bool quiet_;
  bool terminal_;
  int log_lines_;
  std::string label_;
  int64_t first_done_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace uavnav::apps
