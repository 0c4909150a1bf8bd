#pragma once
/** @file Small parsing and printing helpers shared by the subcommands. */

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace uavnav::apps {

using Json = nlohmann::ordered_json;

/**
 * Parses "x,y,z" into a vector.
 * @throws geometry::ConfigError naming the flag and the text when it is not three finite numbers.
 */
Eigen::Vector3d ParsePoint(const std::string& flag, const std::string& text);

/** [x, y, z] as a JSON array. */
Json ToJson(const Eigen::Vector3d& v);

/** Prints JSON (pretty, 2 spaces) to stdout. */
void PrintJson(const Json& json);

/** How the root help explains default files (core/data_files.h); `data_dir` is the one in effect. */
std::string DataFolderHelp(const std::string& data_dir);

/**
 * The data folder of this executable: UAVNAV_DATA_FROM_BINDIR (set by CMake: "../share/uavnav")
 * from the folder of /proc/self/exe, or empty when the executable cannot be found.
 */
std::string InstalledDataDir();

/**
 * Adds `flag` for a file whose default `*path` is a default file (core::FindDataFile, looked up
 * in the working folder, then in the data folder); `help` gets the default and that note.
 * Call UseDefaultFile(option, path) in the callback.
 */
CLI::Option* AddDefaultFileOption(CLI::App* cmd, const std::string& flag, std::string* path,
                                  const std::string& help);

/**
 * When `option` was not given: `*path` (its default, relative to the project's root) becomes
 * core::FindDataFile(*path). A path the user typed is left as it is.
 * @throws core::ConfigError naming the file and both folders when it is in neither.
 */
void UseDefaultFile(const CLI::Option* option, std::string* path);

/**
 * A shipped model named as `eval --model` takes it: models/NAME.ckpt (models/NAME when NAME ends
 * in .ckpt or .policy), found as a default file.
 * @throws core::ConfigError("command line", "--model", ...) for an empty name or one with '..',
 *   and FindDataFile's error when it is in neither folder.
 */
std::string FindShippedModel(const std::string& name);

}  // namespace uavnav::apps
