#include "map_file_parser.h"

#include <filesystem>

#include "uavnav/geometry/map_file.h"

namespace uavnav::geometry::internal {

std::vector<ScenarioMapFile> ParseMapFiles(const Reader& r, const YAML::Node& node,
                                           const std::string& source, std::set<std::string>* names,
                                           std::vector<Obstacle>* obstacles) {
  std::vector<ScenarioMapFile> out;
  if (node.IsNull()) return out;
  if (!node.IsSequence()) r.Fail("maps", "expected a list, got " + Describe(node));
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string path = "maps[" + std::to_string(k) + "]";
    const YAML::Node e = node[k];
    r.RequireMap(e, path);
    r.CheckKeys(e, path,
                {"file", "name", "position", "yaw", "rpy", "scale", "occupancy_threshold",
                 "drop_isolated_voxels", "max_boxes_per_chunk", "max_triangles_per_chunk"});
    MapFileSpec spec;
    spec.file = r.String(e, path, "file");
    if (spec.file.empty()) r.Fail(Reader::Join(path, "file"), "must not be empty");
    namespace fs = std::filesystem;
    const fs::path file(spec.file);
    spec.path =
        file.is_absolute() ? file.string() : (fs::path(source).parent_path() / file).string();
    spec.name = e["name"].IsDefined() ? r.String(e, path, "name") : "map" + std::to_string(k);
    if (e["position"].IsDefined()) spec.position_m = r.Vector3(e, path, "position");
    if (e["yaw"].IsDefined() && e["rpy"].IsDefined()) {
      r.Fail(Reader::Join(path, "rpy"), "give yaw or rpy, not both");
    }
    if (e["yaw"].IsDefined()) spec.rpy_deg.z() = r.Number(e, path, "yaw");
    if (e["rpy"].IsDefined()) spec.rpy_deg = r.Vector3(e, path, "rpy");
    if (e["scale"].IsDefined()) {
      const std::string key = Reader::Join(path, "scale");
      spec.scale = e["scale"].IsSequence() ? r.Vector<3>(e["scale"], key)
                                           : Eigen::Vector3d::Constant(r.Number(e["scale"], key));
      if ((spec.scale.array() <= 0).any()) r.Fail(key, "must be > 0");
    }
    const std::string ext = fs::path(spec.file).extension().string();
    const bool octomap = ext == ".bt" || ext == ".ot" || ext == ".BT" || ext == ".OT";
    if (e["occupancy_threshold"].IsDefined()) {
      const std::string key = Reader::Join(path, "occupancy_threshold");
      if (!octomap) r.Fail(key, "applies to OctoMap files (.bt, .ot) only");
      spec.occupancy_threshold = r.Number(e["occupancy_threshold"], key);
      if (!(spec.occupancy_threshold > 0 && spec.occupancy_threshold < 1)) {
        r.Fail(key, "must be in (0, 1), got " + FormatNumber(spec.occupancy_threshold));
      }
    }
    if (e["drop_isolated_voxels"].IsDefined()) {
      const std::string key = Reader::Join(path, "drop_isolated_voxels");
      if (!octomap) r.Fail(key, "applies to OctoMap files (.bt, .ot) only");
      spec.drop_isolated_voxels = r.Bool(e["drop_isolated_voxels"], key);
    }
    if (e["max_boxes_per_chunk"].IsDefined()) {
      const std::string key = Reader::Join(path, "max_boxes_per_chunk");
      if (!octomap) r.Fail(key, "applies to OctoMap files (.bt, .ot) only");
      spec.max_boxes_per_chunk = r.Integer(e["max_boxes_per_chunk"], key);
      if (spec.max_boxes_per_chunk < 1 || spec.max_boxes_per_chunk > 100000) {
        r.Fail(key, "must be in [1, 100000], got " + std::to_string(spec.max_boxes_per_chunk));
      }
    }
    if (e["max_triangles_per_chunk"].IsDefined()) {
      const std::string key = Reader::Join(path, "max_triangles_per_chunk");
      if (octomap) r.Fail(key, "applies to mesh files (.obj, .stl, .ply) only");
      spec.max_triangles_per_chunk = r.Integer(e["max_triangles_per_chunk"], key);
      if (spec.max_triangles_per_chunk < 1 || spec.max_triangles_per_chunk > 100000) {
        r.Fail(key, "must be in [1, 100000], got " + std::to_string(spec.max_triangles_per_chunk));
      }
    }
    LoadedMap map = LoadMapFile(spec);
    ScenarioMapFile entry;
    entry.spec = spec;
    entry.summary = map.summary;
    entry.first_obstacle = static_cast<int>(obstacles->size());
    for (Obstacle& o : map.obstacles) {
      if (!names->insert(o.name).second) {
        r.Fail(Reader::Join(path, "name"), "obstacle name '" + o.name +
                                               "' is taken (give the "
                                               "map another name)");
      }
      obstacles->push_back(std::move(o));
    }
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace uavnav::geometry::internal
