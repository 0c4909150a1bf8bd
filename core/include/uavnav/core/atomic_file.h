#pragma once
/**
 * @file
 * Atomic file writes: a reader never sees a half-written file, a crash leaves none behind.
 */

#include <string>
#include <string_view>

namespace uavnav::core {

/** The temporary a write to `path` goes through first: `path`.tmp, in the same folder. */
std::string TemporaryPathFor(const std::string& path);

/**
 * Writes `contents` to `path` atomically: to TemporaryPathFor(path), every write checked, then
 * fsync, then rename over `path` (and an fsync of the folder, so that the rename is durable).
 * On any failure the temporary is removed and `path` is left as it was.
 * @throws ConfigError "<path>: cannot open <tmp> for writing: <reason>", "<path>: writing <tmp>
 *   failed: <reason>" or "<path>: cannot rename <tmp> over it: <reason>".
 */
void WriteFileAtomically(const std::string& path, std::string_view contents);

/**
 * Completes an atomic write whose temporary was written by other code (e.g. a library that
 * only writes to a path): fsync `temporary`, rename it over `path`, fsync the folder. On
 * failure the temporary is removed. @throws ConfigError as WriteFileAtomically.
 */
void CommitTemporaryFile(const std::string& temporary, const std::string& path);

/**
 * Refuses, before any work is done, a file to be written whose folder does not exist.
 * @throws ConfigError(source, key, "no folder '<folder>' to write into") with the folder as an
 *   absolute path.
 */
void RequireFolderFor(const std::string& path, const std::string& source, const std::string& key);

}  // namespace uavnav::core
