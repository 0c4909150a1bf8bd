// Mesh files (OBJ, STL, PLY, read by assimp) as mesh-chunk obstacles (map_file.h): the
// triangles posed and scaled into the world frame, then split by a median cut of their
// centroids along the longest axis until a chunk holds at most max_triangles_per_chunk, so that
// the spatial index culls chunks the way it culls primitives.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

#include "map_file_internal.h"
#include "uavnav/geometry/map_file.h"
#include "uavnav/geometry/triangle_mesh.h"

namespace uavnav::geometry::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Soup {
  std::vector<Eigen::Vector3d> vertices;  // world frame
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Eigen::Vector3d> centroids;
};

// assimp's message, first line only (some are several).
std::string FirstLine(const char* text) {
  std::string s = text ? text : "";
  const size_t end = s.find_first_of("\r\n");
  if (end != std::string::npos) s.resize(end);
  return s.empty() ? std::string("unreadable") : s;
}

// Appends a triangle (world frame) unless it is degenerate (zero area adds nothing that its
// neighbours lack).
void AddTriangle(const Eigen::Vector3i& t, Soup* soup) {
  const Eigen::Vector3d& a = soup->vertices[t[0]];
  const Eigen::Vector3d& b = soup->vertices[t[1]];
  const Eigen::Vector3d& c = soup->vertices[t[2]];
  if (!((b - a).cross(c - a).squaredNorm() > 1e-24)) return;
  soup->triangles.push_back(t);
  soup->centroids.push_back((a + b + c) / 3.0);
}

// Appends the node's meshes (their vertices through the accumulated node transform).
void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             const MapFileSpec& spec, const Eigen::Matrix3d& rotation, Soup* soup, int depth) {
  if (depth > 64) FailMap(spec, "malformed: the scene's node tree is deeper than 64");
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes) FailMap(spec, "malformed: a node names no mesh");
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(soup->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      const Eigen::Vector3d local(p.x, p.y, p.z);
      if (!local.allFinite()) {
        FailMap(spec, "malformed: vertex " + std::to_string(v) + " is not finite");
      }
      soup->vertices.push_back(spec.position_m + rotation * local.cwiseProduct(spec.scale));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (triangulated otherwise)
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices) {
          FailMap(spec, "malformed: face " + std::to_string(f) + " names a missing vertex");
        }
        t[k] = base + static_cast<int>(face.mIndices[k]);
      }
      AddTriangle(t, soup);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    Collect(scene, *node.mChildren[c], transform, spec, rotation, soup, depth + 1);
  }
}

// A PLY file (ply_file.cpp): its polygons fanned into triangles.
void CollectPly(const std::string& bytes, const MapFileSpec& spec, const Eigen::Matrix3d& rotation,
                Soup* soup) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int64_t>> faces;
  ReadPly(bytes, spec, &vertices, &faces);
  for (size_t v = 0; v < vertices.size(); ++v) {
    if (!vertices[v].allFinite()) {
      FailMap(spec, "malformed: vertex " + std::to_string(v) + " is not finite");
    }
    soup->vertices.push_back(spec.position_m + rotation * vertices[v].cwiseProduct(spec.scale));
  }
  for (size_t f = 0; f < faces.size(); ++f) {
    for (const int64_t index : faces[f]) {
      if (index < 0 || index >= static_cast<int64_t>(vertices.size())) {
        FailMap(spec, "malformed: face " + std::to_string(f) + " names a missing vertex");
      }
    }
    for (size_t k = 1; k + 1 < faces[f].size(); ++k) {
      AddTriangle(Eigen::Vector3i(static_cast<int>(faces[f][0]), static_cast<int>(faces[f][k]),
                                  static_cast<int>(faces[f][k + 1])),
                  soup);
    }
  }
}

// Splits triangles [begin, end) of `order` into chunks of at most `limit`.
void Split(const Soup& soup, std::vector<int>& order, size_t begin, size_t end, size_t limit,
           std::vector<std::pair<size_t, size_t>>* chunks) {
  if (end - begin <= limit) {
    chunks->emplace_back(begin, end);
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d hi = -lo;
  for (size_t k = begin; k < end; ++k) {
    lo = lo.cwiseMin(soup.centroids[order[k]]);
    hi = hi.cwiseMax(soup.centroids[order[k]]);
  }
  int axis;
  (hi - lo).maxCoeff(&axis);
  const size_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int a, int b) { return soup.centroids[a][axis] < soup.centroids[b][axis]; });
  Split(soup, order, begin, mid, limit, chunks);
  Split(soup, order, mid, end, limit, chunks);
}

void ReadWithAssimp(const std::string& bytes, const std::string& extension, const MapFileSpec& spec,
                    Soup* soup);
LoadedMap Chunk(Soup& soup, const MapFileSpec& spec);

}  // namespace

LoadedMap ReadMesh(const std::string& bytes, const std::string& extension,
                   const MapFileSpec& spec) {
  Soup soup;
  if (extension == ".ply") {
    CollectPly(bytes, spec, MapRotation(spec), &soup);
  } else {
    ReadWithAssimp(bytes, extension, spec, &soup);
  }
  if (soup.triangles.empty()) FailMap(spec, "no triangle in the mesh");
  return Chunk(soup, spec);
}

namespace {

// OBJ and STL through assimp.
void ReadWithAssimp(const std::string& bytes, const std::string& extension, const MapFileSpec& spec,
                    Soup* soup) {
  Assimp::Importer importer;
  // Meshes only: no normals, materials or animations are needed.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags =
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, extension.c_str() + 1);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    FailMap(spec,
            "malformed " + extension.substr(1) + " mesh: " + FirstLine(importer.GetErrorString()));
  }
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), spec, MapRotation(spec), soup, 0);
}

// The soup split into chunk obstacles.
LoadedMap Chunk(Soup& soup, const MapFileSpec& spec) {
  std::vector<int> order(soup.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::pair<size_t, size_t>> chunks;
  Split(soup, order, 0, order.size(),
        static_cast<size_t>(std::max(1, spec.max_triangles_per_chunk)), &chunks);

  LoadedMap map;
  map.summary.kind = MapFileKind::kMesh;
  map.summary.triangles = static_cast<long long>(soup.triangles.size());
  map.summary.vertices = static_cast<long long>(soup.vertices.size());
  Eigen::Vector3d lo_world = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d hi_world = -lo_world;
  for (size_t c = 0; c < chunks.size(); ++c) {
    auto mesh = std::make_shared<TriangleMesh>();
    std::unordered_map<int, int> index;  // soup vertex -> chunk vertex
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf);
    Eigen::Vector3d hi = -lo;
    for (size_t k = chunks[c].first; k < chunks[c].second; ++k) {
      const Eigen::Vector3i& t = soup.triangles[order[k]];
      Eigen::Vector3i local;
      for (int j = 0; j < 3; ++j) {
        const auto [at, added] = index.emplace(t[j], static_cast<int>(mesh->vertices.size()));
        if (added) {
          mesh->vertices.push_back(soup.vertices[t[j]]);
          lo = lo.cwiseMin(soup.vertices[t[j]]);
          hi = hi.cwiseMax(soup.vertices[t[j]]);
        }
        local[j] = at->second;
      }
      mesh->triangles.push_back(local);
    }
    // The chunk's frame: its box's centre, the world's axes.
    const Eigen::Vector3d center = 0.5 * (lo + hi);
    for (Eigen::Vector3d& v : mesh->vertices) v -= center;
    mesh->Finalize();
    lo_world = lo_world.cwiseMin(lo);
    hi_world = hi_world.cwiseMax(hi);
    Obstacle o;
    o.name = spec.name + "_m" + std::to_string(c);
    o.shape.type = ShapeType::kMesh;
    o.shape.mesh = std::move(mesh);
    TrajectoryParams q;
    q.center_m = center;
    o.trajectory = Trajectory(q);
    map.obstacles.push_back(std::move(o));
  }
  map.summary.obstacles = static_cast<int>(map.obstacles.size());
  map.summary.bounds_min_m = lo_world;
  map.summary.bounds_max_m = hi_world;
  return map;
}

}  // namespace

}  // namespace uavnav::geometry::internal
