#pragma once
/**
 * @file
 * Static maps from files (DESIGN §15, docs/map_files.md): an OctoMap (`.bt`, `.ot`) becomes
 * box obstacles (its occupied voxels merged into larger boxes), a triangle mesh (OBJ, STL, PLY,
 * through assimp) becomes mesh-chunk obstacles (ShapeType::kMesh, a few hundred triangles
 * each), placed by a pose and a scale.
 */

#include <Eigen/Core>
#include <string>
#include <vector>

#include "uavnav/geometry/map_file_spec.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** A loaded map: its static obstacles and its summary. */
struct LoadedMap {
  /** Boxes (OctoMap) or mesh chunks, static, named after MapFileSpec::name. */
  std::vector<Obstacle> obstacles;
  /** What was loaded. */
  MapFileSummary summary;
};

/**
 * Reads spec.path and converts it (the kind from its extension: .bt, .ot, .obj, .stl, .ply,
 * case-insensitive).
 * @throws ConfigError(spec.path, "", what is wrong) on one line: a missing or unreadable file,
 * an unknown extension, a truncated or malformed file, an unsupported tree type, no occupied
 * voxel / no triangle, non-finite coordinates.
 */
LoadedMap LoadMapFile(const MapFileSpec& spec);

/**
 * The same from bytes in memory (`extension` with its dot, e.g. ".bt"), `spec.path` naming
 * them in errors: what LoadMapFile does after reading the file (the fuzz targets' entry).
 * @throws ConfigError as LoadMapFile.
 */
LoadedMap LoadMapData(const std::string& bytes, const std::string& extension,
                      const MapFileSpec& spec);

/** An axis-aligned box of whole voxels: cells [lo, lo + size) of an integer grid. */
struct VoxelBox {
  /** Lowest cell, grid units. */
  Eigen::Vector3i lo = Eigen::Vector3i::Zero();
  /** Cells along each axis (≥ 1). */
  Eigen::Vector3i size = Eigen::Vector3i::Ones();
};

/**
 * Covers a set of grid cells (coordinates in [0, 65535]; duplicates allowed) exactly by
 * disjoint boxes, greedily: from the lowest unclaimed cell in (z, y, x) order, grown along x,
 * then y, then z while every cell it would take is occupied and unclaimed.
 */
std::vector<VoxelBox> MergeVoxels(std::vector<Eigen::Vector3i> cells);

}  // namespace uavnav::geometry
