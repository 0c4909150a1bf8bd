#include "uavnav/core/atomic_file.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "uavnav/core/config_error.h"

namespace uavnav::core {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path FreshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("uavnav_core_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST_CASE("WriteFileAtomically writes, replaces and leaves no temporary", "[core]") {
  const fs::path dir = FreshFolder("atomic");
  const std::string path = (dir / "out.txt").string();
  WriteFileAtomically(path, "first");
  CHECK(Read(path) == "first");
  const std::string binary("a\0b", 3);
  WriteFileAtomically(path, binary);
  CHECK(Read(path) == binary);
  CHECK_FALSE(fs::exists(TemporaryPathFor(path)));
  fs::remove_all(dir);
}

TEST_CASE("A failed atomic write names the file and leaves the old one intact", "[core]") {
  const fs::path dir = FreshFolder("atomic_fail");
  CHECK_THROWS_WITH(WriteFileAtomically((dir / "missing" / "x.txt").string(), "x"),
                    Catch::StartsWith((dir / "missing" / "x.txt").string() + ": cannot open ") &&
                        Catch::Contains("for writing"));
  // The target is a folder: the rename fails, the temporary is removed.
  const fs::path target = dir / "folder";
  fs::create_directories(target / "inside");
  CHECK_THROWS_WITH(WriteFileAtomically(target.string(), "x"), Catch::Contains("cannot rename"));
  CHECK(fs::is_directory(target / "inside"));
  CHECK_FALSE(fs::exists(TemporaryPathFor(target.string())));
  fs::remove_all(dir);
}

TEST_CASE("CommitTemporaryFile renames a finished temporary over the target", "[core]") {
  const fs::path dir = FreshFolder("commit");
  const std::string temporary = (dir / "log.partial").string(), path = (dir / "log").string();
  std::ofstream(temporary) << "done";
  CommitTemporaryFile(temporary, path);
  CHECK(Read(path) == "done");
  CHECK_FALSE(fs::exists(temporary));
  CHECK_THROWS_AS(CommitTemporaryFile(temporary, path), ConfigError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavnav::core
