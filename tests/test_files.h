#pragma once
// File helpers shared by the tests that write runs to disk.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace uavnav::testing {

// An empty folder <build>/test_tmp/<name> (removed first if it exists).
inline std::string TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UAVNAV_BINARY_DIR) / "test_tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The lines of a text file, without their newlines.
inline std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace uavnav::testing
