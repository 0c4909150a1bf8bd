#pragma once
/** @file What `uavnav eval` prints and writes, shared with `uavnav merge` (same bytes). */

#include <string>

#include "uavnav/experiments/shard.h"

namespace uavnav::apps {

/**
 * Prints an evaluation's result, a readable table or (json) the JSON of DESIGN §7: the method,
 * scenario, seed, reference length, metrics and, with the supervisor, its counts.
 */
void PrintEvaluation(const experiments::EvalShard& run, const experiments::EvaluationResult& result,
                     bool json);

/**
 * Refuses an output file whose folder does not exist, before any work is done.
 * @throws geometry::ConfigError("command line", flag, ...) naming the folder.
 */
void RequireOutputFolder(const std::string& flag, const std::string& path);

}  // namespace uavnav::apps
