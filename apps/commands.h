#pragma once
/** @file The subcommands of the uavnav CLI; each registers itself on the root app. */

#include <CLI/CLI.hpp>

#include "uavnav/experiments/benchmark.h"

namespace uavnav::apps {

/** `uavnav scene`: validate and summarise a scenario. */
void AddSceneCommand(CLI::App& app);
/** `uavnav clearance`: per-obstacle clearance and nearest point at a time and point. */
void AddClearanceCommand(CLI::App& app);
/** `uavnav eval`: metrics of a controller over seeded episodes. */
void AddEvalCommand(CLI::App& app);
/** `uavnav train`: train an agent, with a CSV log and resumable checkpoints. */
void AddTrainCommand(CLI::App& app);
/** `uavnav bench`: the comparison of every method on the same test episodes. */
void AddBenchCommand(CLI::App& app);
/** `uavnav view`: the replay viewer for a recording, as one HTML file or served locally. */
void AddViewCommand(CLI::App& app);
/** `uavnav merge`: shards of eval or bench → the unsharded output. */
void AddMergeCommand(CLI::App& app);
/** `uavnav sweep`: training configs × seeds and their evaluation, planned, on Slurm or local. */
void AddSweepCommand(CLI::App& app);
/** `uavnav export`: a checkpoint's policy as a policy-only file, an ONNX model or a C header. */
void AddExportCommand(CLI::App& app);
/** Prints what `uavnav bench` prints for a finished bench (also used by merge). */
void PrintBenchResult(const experiments::BenchResult& result);
/** `uavnav plan`: an OMPL reference path. */
void AddPlanCommand(CLI::App& app);

}  // namespace uavnav::apps
