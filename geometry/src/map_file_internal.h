#pragma once
// Internal: the map file readers (octomap_file.cpp, mesh_file.cpp) and what they share.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/map_file.h"

namespace uavnav::geometry::internal {

/** The one-line error for a bad map file: "<path>: <detail>". */
[[noreturn]] inline void FailMap(const MapFileSpec& spec, const std::string& detail) {
  throw ConfigError(spec.path, "", detail);
}

/** The map's rotation, file frame to world (RotationFromRpy of spec.rpy_deg). */
Eigen::Matrix3d MapRotation(const MapFileSpec& spec);

/** An OctoMap's bytes (binary: a .bt file, else an .ot file) as merged box obstacles. */
LoadedMap ReadOctomap(const std::string& bytes, bool binary, const MapFileSpec& spec);

/** A mesh file's bytes (extension with its dot: .obj, .stl, .ply) as mesh-chunk obstacles. */
LoadedMap ReadMesh(const std::string& bytes, const std::string& extension, const MapFileSpec& spec);

/**
 * A PLY file's vertices (file frame) and faces (vertex indices, unchecked against the vertex
 * count), read by ply_file.cpp (assimp's PLY reader crashes on truncated files).
 */
void ReadPly(const std::string& bytes, const MapFileSpec& spec,
             std::vector<Eigen::Vector3d>* vertices, std::vector<std::vector<int64_t>>* faces);

}  // namespace uavnav::geometry::internal
