#pragma once
/**
 * @file
 * The per-episode CSV (bench's episodes.csv, eval --episodes-csv): hybrid::EpisodeCsvHeader's
 * columns, then the episode's difficulty (geometry/episode_difficulty.h):
 * obstacles_per_100m, reference_over_straight, blocked_fraction, speed_over_uav (%.6g; an
 * unknown value is `nan`).
 */

#include <string>

#include "uavnav/geometry/episode_difficulty.h"
#include "uavnav/hybrid/episode_info.h"

namespace uavnav::experiments {

/** The CSV header, with newline. */
std::string EpisodeCsvHeader();

/** One CSV row of method `method`, with newline. */
std::string EpisodeCsvRow(const std::string& method, const hybrid::EpisodeInfo& info,
                          const geometry::EpisodeDifficulty& difficulty);

}  // namespace uavnav::experiments
