#pragma once
/**
 * @file
 * The data folder (configs/, models/, viewer/) and how the program's own default files find it.
 *
 * A *default file* is one the program picks when the user gives none: the scenario of `eval`,
 * the config of `bench`, a shipped model named by `eval --model`, the viewer bundle, the
 * defaults of the Python module. It is named relative to the project's root, as in the source
 * tree ("configs/scenarios/paper_test.yaml"), and FindDataFile looks for it
 *   1. in the working folder (a source checkout, run from its root, uses its own files), then
 *   2. in the data folder, the first of
 *      a. the folder given by SetDataDir (`uavnav --data-dir DIR`),
 *      b. $UAVNAV_DATA_DIR,
 *      c. the installed folder given by SetInstalledDataDir (the program's own: the CLI's is
 *         `<bin>/../share/uavnav` beside its executable, the Python module's
 *         `<prefix>/share/uavnav` beside its package; in a build tree `<build>/share/uavnav`,
 *         links to the source tree's folders and the built viewer).
 * Paths the user types are never looked up this way: they are read as given.
 *
 * Set the folders once at start-up, before other threads run; the functions are thread-safe.
 */

#include <string>

namespace uavnav::core {

/** The data folder FindDataFile searches after the working folder, and where it came from. */
struct DataFolder {
  /** The folder (as given, not made absolute), empty when there is none. */
  std::string path;
  /** Where it came from: "--data-dir", "UAVNAV_DATA_DIR", "the installation" or "none". */
  std::string origin;
};

/** The environment variable that overrides the installed data folder. */
inline constexpr const char* kDataDirVariable = "UAVNAV_DATA_DIR";

/**
 * Overrides the data folder (over $UAVNAV_DATA_DIR and the installed one); `origin` names the
 * override in messages (the CLI's flag). An empty folder removes the override.
 * @throws ConfigError(origin, "", "not a folder: '<folder>'") when it is not an existing folder.
 */
void SetDataDir(const std::string& folder, const std::string& origin = "--data-dir");

/** Sets the program's installed data folder (not checked: it may be absent, then unused). */
void SetInstalledDataDir(const std::string& folder);

/** The data folder now in effect (SetDataDir, else $UAVNAV_DATA_DIR, else the installed one). */
DataFolder CurrentDataFolder();

/**
 * Finds a default file, `relative` to the project's root (see the file comment): `relative`
 * itself when it exists from the working folder, else `<data folder>/relative`.
 * @throws ConfigError(relative, "", "not in the working folder <cwd> nor in the data folder
 *   <folder> (<origin>); ...") when it is in neither, naming both places and how to choose
 *   another data folder.
 */
std::string FindDataFile(const std::string& relative);

}  // namespace uavnav::core
