// Map files: the entry points (map_file.h) and what the readers share.
#include "uavnav/geometry/map_file.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "map_file_internal.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/shape.h"

namespace uavnav::geometry {

std::string ToString(MapFileKind kind) { return kind == MapFileKind::kMesh ? "mesh" : "octomap"; }

namespace internal {

Eigen::Matrix3d MapRotation(const MapFileSpec& spec) {
  const Eigen::Vector3d rpy = (M_PI / 180.0) * spec.rpy_deg;
  return RotationFromRpy(rpy[0], rpy[1], rpy[2]);
}

}  // namespace internal

LoadedMap LoadMapData(const std::string& bytes, const std::string& extension,
                      const MapFileSpec& spec) {
  const auto started = std::chrono::steady_clock::now();
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!spec.scale.allFinite() || (spec.scale.array() <= 0).any()) {
    internal::FailMap(spec, "scale must be finite and > 0");
  }
  LoadedMap map;
  if (ext == ".bt" || ext == ".ot") {
    map = internal::ReadOctomap(bytes, ext == ".bt", spec);
  } else if (ext == ".obj" || ext == ".stl" || ext == ".ply") {
    map = internal::ReadMesh(bytes, ext, spec);
  } else {
    internal::FailMap(
        spec, "unknown map format '" + extension + "' (expected .bt, .ot, .obj, .stl or .ply)");
  }
  map.summary.file = spec.file.empty() ? spec.path : spec.file;
  map.summary.load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return map;
}

LoadedMap LoadMapFile(const MapFileSpec& spec) {
  const auto started = std::chrono::steady_clock::now();
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(spec.path, error);
  if (error || !fs::exists(status)) internal::FailMap(spec, "no such map file");
  if (!fs::is_regular_file(status)) internal::FailMap(spec, "not a regular file");
  // A scan of a city at 5 cm is a few hundred MB; a larger "file" is a mistake (or /proc).
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{4} << 30;
  const std::uintmax_t bytes_on_disk = fs::file_size(spec.path, error);
  if (error || bytes_on_disk > kMaxBytes) internal::FailMap(spec, "larger than 4 GiB or unsized");
  std::ifstream in(spec.path, std::ios::binary);
  if (!in) internal::FailMap(spec, "cannot open the map file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) internal::FailMap(spec, "cannot read the map file");
  const std::string bytes = buffer.str();
  if (bytes.empty()) internal::FailMap(spec, "the map file is empty");
  LoadedMap map = LoadMapData(bytes, fs::path(spec.path).extension().string(), spec);
  map.summary.load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return map;
}

}  // namespace uavnav::geometry
