#include "uavnav/core/data_files.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "uavnav/core/build_info.h"
#include "uavnav/core/config_error.h"

namespace uavnav::core {
namespace {

namespace fs = std::filesystem;

// A working folder and two data folders, each with configs/x.yaml holding its own name, and
// the process's data folder settings as a fresh process has them. Restores the working folder.
struct Folders {
  // One per process: ctest -j runs the test cases side by side.
  fs::path root =
      fs::temp_directory_path() / ("uavnav_core_data_files_" + std::to_string(getpid()));
  fs::path work = root / "work", installed = root / "installed", other = root / "other";
  fs::path previous = fs::current_path();

  Folders() {
    fs::remove_all(root);
    for (const fs::path& dir : {work, installed, other}) fs::create_directories(dir / "configs");
    for (const fs::path& dir : {installed, other}) {
      std::ofstream(dir / "configs" / "x.yaml") << dir.filename().string();
    }
    fs::current_path(work);
    unsetenv(kDataDirVariable);
    SetDataDir("");
    SetInstalledDataDir(installed.string());
  }
  ~Folders() {
    fs::current_path(previous);
    unsetenv(kDataDirVariable);
    SetDataDir("");
    SetInstalledDataDir("");
    fs::remove_all(root);
  }
};

TEST_CASE("A default file is looked up in the working folder, then in the data folder", "[core]") {
  Folders f;
  CHECK(FindDataFile("configs/x.yaml") == (f.installed / "configs" / "x.yaml").string());
  CHECK(CurrentDataFolder().origin == "the installation");

  // UAVNAV_DATA_DIR over the installed folder, SetDataDir (--data-dir) over both.
  setenv(kDataDirVariable, f.other.c_str(), 1);
  CHECK(FindDataFile("configs/x.yaml") == (f.other / "configs" / "x.yaml").string());
  CHECK(CurrentDataFolder().origin == "UAVNAV_DATA_DIR");
  setenv(kDataDirVariable, "", 1);  // empty: as if unset
  CHECK(CurrentDataFolder().origin == "the installation");
  setenv(kDataDirVariable, f.other.c_str(), 1);
  SetDataDir(f.installed.string());
  CHECK(FindDataFile("configs/x.yaml") == (f.installed / "configs" / "x.yaml").string());
  CHECK(CurrentDataFolder().origin == "--data-dir");

  // The working folder first, whatever the data folder: the path comes back as it was given.
  std::ofstream(f.work / "configs" / "x.yaml") << "work";
  CHECK(FindDataFile("configs/x.yaml") == "configs/x.yaml");
  // A folder is not a default file, in either place.
  CHECK_THROWS_AS(FindDataFile("configs"), ConfigError);
}

TEST_CASE("A default file in neither folder is refused naming both", "[core]") {
  Folders f;
  const std::string cwd = fs::current_path().string();
  REQUIRE_THROWS_WITH(FindDataFile("configs/none.yaml"),
                      "configs/none.yaml: not in the working folder " + cwd +
                          " nor in the data folder " + f.installed.string() +
                          " (the installation); give the file, or the data folder with "
                          "--data-dir DIR or UAVNAV_DATA_DIR");
  SetInstalledDataDir("");
  REQUIRE_THROWS_WITH(FindDataFile("configs/x.yaml"),
                      "configs/x.yaml: not in the working folder " + cwd +
                          " and no data folder is known; give the file, or the data folder "
                          "with --data-dir DIR or UAVNAV_DATA_DIR");
  setenv(kDataDirVariable, (f.root / "missing").c_str(), 1);
  REQUIRE_THROWS_WITH(FindDataFile("configs/x.yaml"),
                      "configs/x.yaml: not in the working folder " + cwd +
                          " nor in the data folder " + (f.root / "missing").string() +
                          " (UAVNAV_DATA_DIR); give the file, or the data folder with "
                          "--data-dir DIR or UAVNAV_DATA_DIR");
}

TEST_CASE("SetDataDir refuses what is not a folder and names its origin", "[core]") {
  Folders f;
  REQUIRE_THROWS_WITH(SetDataDir((f.root / "missing").string()),
                      "--data-dir: not a folder: '" + (f.root / "missing").string() + "'");
  REQUIRE_THROWS_WITH(
      SetDataDir((f.installed / "configs" / "x.yaml").string(), "set_data_dir"),
      "set_data_dir: not a folder: '" + (f.installed / "configs" / "x.yaml").string() + "'");
  // A refused folder leaves the one in effect.
  CHECK(CurrentDataFolder().path == f.installed.string());
}

TEST_CASE("The version string names the build's parts", "[core]") {
  const BuildInfo& b = GetBuildInfo();
  CHECK_FALSE(b.version.empty());
  CHECK_FALSE(b.build_type.empty());
  // 12 hex digits (and -dirty), or unknown outside a git checkout.
  const std::string hex = b.commit.substr(0, b.commit.find('-'));
  CHECK(((hex.size() == 12 && hex.find_first_not_of("0123456789abcdef") == std::string::npos) ||
         b.commit == "unknown"));
  CHECK((b.simd.rfind("-march=native:", 0) == 0 || b.simd.rfind("portable:", 0) == 0));
  CHECK(VersionString() == "uavnav " + b.version + " (commit " + b.commit + ", " + b.build_type +
                               ", " + b.compiler + ", " + b.simd + ")");
#ifdef __AVX2__
  CHECK(b.simd.find(" avx2") != std::string::npos);
#else
  CHECK(b.simd.find(" avx2") == std::string::npos);
#endif
}

}  // namespace
}  // namespace uavnav::core
