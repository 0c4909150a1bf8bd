#pragma once
/**
 * @file
 * Which build this is: `uavnav --version`, and the `uavnav_version` field that bench
 * summaries, shard files, training checkpoints and recordings carry, so that a result or a bug
 * report names the build that made it.
 */

#include <string>

namespace uavnav::core {

/** The parts of the version string, fixed when the library is built. */
struct BuildInfo {
  /** The project version (CMake's project(VERSION)), e.g. "0.1.0". */
  std::string version;
  /** The git commit built (12 hex digits, "-dirty" with uncommitted changes), or "unknown". */
  std::string commit;
  /** CMake's build type, e.g. "Release". */
  std::string build_type;
  /** The compiler and its version, e.g. "GCC 12.2.0". */
  std::string compiler;
  /**
   * The instruction-set flags in effect: "-march=native" or "portable", then the vector
   * extensions the compiler targets, e.g. "-march=native: avx512f avx2 fma".
   */
  std::string simd;
};

/** This build's BuildInfo. */
const BuildInfo& GetBuildInfo();

/**
 * One line, e.g. "uavnav 0.1.0 (commit a728235c1d2e, Release, GCC 12.2.0, -march=native:
 * avx512f avx2 fma)": what `uavnav --version` prints and what the files' `uavnav_version` hold.
 */
const std::string& VersionString();

}  // namespace uavnav::core
