#include "uavnav/experiments/episode_csv.h"

#include <cstdio>

namespace uavnav::experiments {
namespace {

// hybrid's line without its newline.
std::string WithoutNewline(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

}  // namespace

std::string EpisodeCsvHeader() {
  return WithoutNewline(hybrid::EpisodeCsvHeader()) +
         ",obstacles_per_100m,reference_over_straight,blocked_fraction,speed_over_uav\n";
}

std::string EpisodeCsvRow(const std::string& method, const hybrid::EpisodeInfo& info,
                          const geometry::EpisodeDifficulty& d) {
  char columns[160];
  std::snprintf(columns, sizeof(columns), ",%.6g,%.6g,%.6g,%.6g\n", d.obstacles_per_100m,
                d.reference_over_straight, d.blocked_fraction, d.speed_over_uav);
  return WithoutNewline(hybrid::EpisodeCsvRow(method, info)) + columns;
}

}  // namespace uavnav::experiments
