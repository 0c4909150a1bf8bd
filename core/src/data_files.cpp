#include "uavnav/core/data_files.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "uavnav/core/config_error.h"

namespace uavnav::core {
namespace {

namespace fs = std::filesystem;

struct Folders {
  std::mutex mutex;
  DataFolder override_folder;
  std::string installed;
};

Folders& State() {
  static Folders folders;
  return folders;
}

bool IsFolder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec) && !fs::is_directory(path, ec);
}

}  // namespace

void SetDataDir(const std::string& folder, const std::string& origin) {
  if (!folder.empty() && !IsFolder(folder)) {
    throw ConfigError(origin, "", "not a folder: '" + folder + "'");
  }
  Folders& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.override_folder = folder.empty() ? DataFolder{} : DataFolder{folder, origin};
}

void SetInstalledDataDir(const std::string& folder) {
  Folders& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.installed = folder;
}

DataFolder CurrentDataFolder() {
  Folders& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.override_folder.path.empty()) return s.override_folder;
  const char* variable = std::getenv(kDataDirVariable);
  if (variable != nullptr && *variable != '\0') return {variable, kDataDirVariable};
  if (!s.installed.empty()) return {s.installed, "the installation"};
  return {"", "none"};
}

std::string FindDataFile(const std::string& relative) {
  if (IsFile(relative)) return relative;
  const DataFolder data = CurrentDataFolder();
  const fs::path candidate = fs::path(data.path) / relative;
  if (!data.path.empty() && IsFile(candidate)) return candidate.lexically_normal().string();
  std::error_code ec;
  const std::string where =
      "not in the working folder " + fs::current_path(ec).string() +
      (data.path.empty() ? " and no data folder is known"
                         : " nor in the data folder " + data.path + " (" + data.origin + ")");
  throw ConfigError(
      relative, "",
      where + "; give the file, or the data folder with --data-dir DIR or " + kDataDirVariable);
}

}  // namespace uavnav::core
