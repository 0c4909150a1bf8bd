#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace uavnav::apps {

std::string FormatDuration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char text[48];
  if (s < 60) {
    std::snprintf(text, sizeof(text), "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof(text), "%lld min %02lld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

ProgressPrinter::ProgressPrinter(std::string command, bool quiet, int log_lines)
    : command_(std::move(command)),
      quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0),
      log_lines_(std::max(1, log_lines)) {}

void ProgressPrinter::Report(const std::string& label, int64_t done, int64_t total,
                             const std::string& extra) {
  if (quiet_ || total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (label != label_) {
    // The clock starts at the first report, which already counts `done` units (one episode, or
    // the episodes a resumed run had): the rate is measured from there.
    label_ = label;
    first_done_ = done;
    started_ = now;
  }
  const int64_t every = std::max<int64_t>(1, total / (terminal_ ? 100 : log_lines_));
  if (done % every != 0 && done != total) return;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const int64_t measured = done - first_done_;
  const std::string left =
      done == total ? "done" : measured > 0 ? FormatDuration(elapsed * (total - done) / measured) + " left"
                                            : "time left unknown yet";
  std::fprintf(stderr, "%s%s: %s %lld/%lld  %s, %s%s%s%s", terminal_ ? "\r" : "", command_.c_str(),
               label.c_str(), static_cast<long long>(done), static_cast<long long>(total),
               FormatDuration(elapsed).c_str(), left.c_str(), extra.empty() ? "" : "  ",
               extra.c_str(), terminal_ && done != total ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace uavnav::apps
