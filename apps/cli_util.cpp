#include "cli_util.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "uavnav/core/data_files.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {

Eigen::Vector3d ParsePoint(const std::string& flag, const std::string& text) {
  Eigen::Vector3d p;
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) break;
    size_t used = 0;
    try {
      p[n] = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(p[n])) break;
    ++n;
  }
  if (n != 3 || in.rdbuf()->in_avail() > 0 || (!text.empty() && text.back() == ',')) {
    throw geometry::ConfigError("command line", flag, "expected x,y,z (three finite numbers), got '" + text + "'");
  }
  return p;
}

Json ToJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

void PrintJson(const Json& json) { std::cout << json.dump(2) << "\n"; }

std::string DataFolderHelp(const std::string& data_dir) {
  return "Default files (the scenario of scene, clearance, plan and eval, configs/bench.yaml,\n"
         "eval --model NAME, the viewer bundle) are named from the project's root and looked up\n"
         "  1. in the working folder, then\n"
         "  2. in the data folder: --data-dir DIR, else $" + std::string(core::kDataDirVariable) +
         ", else the installed one\n"
         "     (<bin>/../share/uavnav beside this executable).\n"
         "Files you name are read as given, relative to the working folder.\n"
         "Data folder now: " + (data_dir.empty() ? std::string("none") : data_dir) + "\n";
}

std::string InstalledDataDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return "";
  return (exe.parent_path() / UAVNAV_DATA_FROM_BINDIR).lexically_normal().string();
}

CLI::Option* AddDefaultFileOption(CLI::App* cmd, const std::string& flag, std::string* path,
                                  const std::string& help) {
  return cmd->add_option(flag, *path,
                         help + " (default " + *path +
                             ": from the working folder, else the data folder; uavnav --help)");
}

void UseDefaultFile(const CLI::Option* option, std::string* path) {
  if (option->count() == 0) *path = core::FindDataFile(*path);
}

std::string FindShippedModel(const std::string& name) {
  if (name.empty() || name.find("..") != std::string::npos ||
      std::filesystem::path(name).is_absolute()) {
    throw geometry::ConfigError(
        "command line", "--model",
        "expected a shipped model's name (e.g. navigator_sac), got '" + name + "'");
  }
  const bool has_extension = std::filesystem::path(name).extension() == ".ckpt" ||
                             std::filesystem::path(name).extension() == ".policy";
  return core::FindDataFile("models/" + name + (has_extension ? "" : ".ckpt"));
}

}  // namespace uavnav::apps
