#include "sim/model/mesh_cache.hpp"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <sstream>
#include <system_error>

#include "sim/model/input_file.hpp"
#include "sim/model/model_error.hpp"

namespace aerowrench::sim {
namespace {

bool is_collada(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".dae";
}

std::size_t triangle_count(const aiScene& scene) {
  std::size_t count = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    for (unsigned f = 0; f < scene.mMeshes[m]->mNumFaces; ++f) {
      if (scene.mMeshes[m]->mFaces[f].mNumIndices >= 3) ++count;
    }
  }
  return count;
}

std::size_t vertex_count(const aiScene& scene) {
  std::size_t count = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) count += scene.mMeshes[m]->mNumVertices;
  return count;
}

// The triangle mesh and its BVH shape, which points into it: kept alive together.
struct StaticTriangleShape {
  btTriangleMesh triangles{true, false};  // 32-bit indices, 3-component vertices
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

}  // namespace

TriangleMesh read_triangle_mesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  std::error_code size_error;
  const std::uintmax_t size_bytes = std::filesystem::file_size(path, size_error);
  if (!size_error) {
    if (const std::string problem = input_size_problem(size_bytes, kMaxMeshInputBytes, "a mesh");
        !problem.empty())
      throw ModelError(path.string() + ": cannot read mesh: it " + problem);
  }
  Assimp::Importer importer;
  // Only positions and faces are needed; dropping the rest makes large files load faster.
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    const std::string reason = importer.GetErrorString();
    // Removing points and lines leaves nothing of a file without faces, which assimp reports as
    // a failure; read it again without post-processing to say so plainly.
    Assimp::Importer plain;
    const aiScene* unprocessed = plain.ReadFile(path.string(), 0);
    if (unprocessed != nullptr && triangle_count(*unprocessed) == 0) {
      throw ModelError(path.string() + ": mesh has no triangles (" +
                       std::to_string(vertex_count(*unprocessed)) +
                       " vertices; only points or lines, or nothing)");
    }
    throw ModelError(path.string() + ": cannot read mesh (assimp: " + reason + ")");
  }
  // assimp turns a Collada file into y up (rotating a <up_axis>Z_UP</up_axis> file by −90°
  // about x); rotate by +90° about x to get the file's geometry back in a z-up frame.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (is_collada(path)) R = Eigen::AngleAxisd(EIGEN_PI / 2.0, Eigen::Vector3d::UnitX()).matrix();

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    const int offset = static_cast<int>(mesh.vertices_m.size());
    for (unsigned v = 0; v < source->mNumVertices; ++v) {
      const aiVector3D& p = source->mVertices[v];
      mesh.vertices_m.push_back((R * Eigen::Vector3d(p.x, p.y, p.z)).cwiseProduct(scale));
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                                offset + static_cast<int>(face.mIndices[1]),
                                offset + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) {
    throw ModelError(path.string() + ": mesh has no triangles (" +
                     std::to_string(mesh.vertices_m.size()) +
                     " vertices; only points or lines, or nothing)");
  }
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices_m[i];
    if (!v.allFinite()) {
      std::ostringstream out;
      out << path.string() << ": mesh has a non-finite vertex (vertex " << i << " of "
          << mesh.vertices_m.size() << ": " << v.x() << " " << v.y() << " " << v.z()
          << " after scaling)";
      throw ModelError(out.str());
    }
  }
  return mesh;
}

MeshCache& MeshCache::instance() {
  static MeshCache cache;
  return cache;
}

std::string MeshCache::key(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  std::ostringstream out;
  out.precision(17);
  out << path.string() << '|' << scale.x() << '|' << scale.y() << '|' << scale.z();
  return out.str();
}

std::shared_ptr<const TriangleMesh> MeshCache::mesh(const std::filesystem::path& path,
                                                    const Eigen::Vector3d& scale) {
  const std::string k = key(path, scale);
  std::lock_guard lock(mutex_);
  auto& entry = meshes_[k];
  if (!entry) entry = std::make_shared<const TriangleMesh>(read_triangle_mesh(path, scale));
  return entry;
}

std::shared_ptr<const std::vector<btVector3>> MeshCache::convex_hull(
    const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  const std::string k = key(path, scale);
  {
    std::lock_guard lock(mutex_);
    const auto it = hulls_.find(k);
    if (it != hulls_.end()) return it->second;
  }
  const std::shared_ptr<const TriangleMesh> source = mesh(path, scale);
  std::vector<btVector3> points;
  points.reserve(source->vertices_m.size());
  for (const Eigen::Vector3d& v : source->vertices_m) points.emplace_back(v.x(), v.y(), v.z());
  btConvexHullShape hull(points.front().m_floats, static_cast<int>(points.size()),
                         sizeof(btVector3));
  hull.optimizeConvexHull();
  auto vertices = std::make_shared<std::vector<btVector3>>(
      hull.getUnscaledPoints(), hull.getUnscaledPoints() + hull.getNumPoints());
  std::lock_guard lock(mutex_);
  auto& entry = hulls_[k];
  if (!entry) entry = std::move(vertices);
  return entry;
}

std::shared_ptr<btCollisionShape> MeshCache::static_triangle_shape(
    const std::filesystem::path& path, const Eigen::Vector3d& scale, double margin_m) {
  std::ostringstream margin_key;
  margin_key.precision(17);
  margin_key << key(path, scale) << "|margin " << margin_m;
  const std::string k = margin_key.str();
  {
    std::lock_guard lock(mutex_);
    const auto it = static_shapes_.find(k);
    if (it != static_shapes_.end()) return it->second;
  }
  const std::shared_ptr<const TriangleMesh> source = mesh(path, scale);
  auto owner = std::make_shared<StaticTriangleShape>();
  const auto vertex = [&source](int i) {
    const Eigen::Vector3d& p = source->vertices_m[static_cast<std::size_t>(i)];
    return btVector3(p.x(), p.y(), p.z());
  };
  for (const std::array<int, 3>& t : source->triangles) {
    owner->triangles.addTriangle(vertex(t[0]), vertex(t[1]), vertex(t[2]), false);
  }
  owner->shape = std::make_unique<btBvhTriangleMeshShape>(&owner->triangles, true, true);
  owner->shape->setMargin(margin_m);
  std::shared_ptr<btCollisionShape> shape(owner, owner->shape.get());
  std::lock_guard lock(mutex_);
  auto& entry = static_shapes_[k];
  if (!entry) entry = std::move(shape);
  return entry;
}

void MeshCache::clear() {
  std::lock_guard lock(mutex_);
  meshes_.clear();
  hulls_.clear();
  static_shapes_.clear();
}

std::size_t MeshCache::mesh_count() const {
  std::lock_guard lock(mutex_);
  return meshes_.size();
}

}  // namespace aerowrench::sim
