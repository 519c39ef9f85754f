#pragma once
// Collision meshes read with assimp (STL, OBJ, Collada DAE and whatever else assimp reads), and a
// process-wide cache of them keyed by (absolute path, scale), so that loading the same robot
// again — a batch of runs, a test suite — costs no file I/O and no convex-hull computation.
//
// Geometry conventions: every sub-mesh of the file, with its node transforms baked in, scaled
// per axis by `scale`, in the URDF link's geometry frame. Collada files are converted to metres
// and z up from their <unit> and <up_axis> (as Gazebo and RViz show them); STL and OBJ carry no
// units and are taken as metres.
//
// Thread safety: the cache is guarded by a mutex; what it hands out is immutable.

#include <LinearMath/btVector3.h>

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class btCollisionShape;

namespace aerowrench::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;  // scaled [m]
  std::vector<std::array<int, 3>> triangles;
};

// Reads a mesh file (no cache). Throws ModelError naming the file when assimp cannot read it or
// it holds no triangles.
TriangleMesh read_triangle_mesh(const std::filesystem::path& path, const Eigen::Vector3d& scale);

class MeshCache {
 public:
  static MeshCache& instance();

  std::shared_ptr<const TriangleMesh> mesh(const std::filesystem::path& path,
                                           const Eigen::Vector3d& scale);
  // Vertices of the convex hull of the scaled mesh (btConvexHullShape::optimizeConvexHull).
  std::shared_ptr<const std::vector<btVector3>> convex_hull(const std::filesystem::path& path,
                                                            const Eigen::Vector3d& scale);
  // A btBvhTriangleMeshShape of the scaled mesh with the given collision margin [m], for links
  // that never move. Shared: callers must not modify it.
  std::shared_ptr<btCollisionShape> static_triangle_shape(const std::filesystem::path& path,
                                                          const Eigen::Vector3d& scale,
                                                          double margin_m);
  void clear();
  std::size_t mesh_count() const;

 private:
  MeshCache() = default;
  static std::string key(const std::filesystem::path& path, const Eigen::Vector3d& scale);

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
  std::map<std::string, std::shared_ptr<const std::vector<btVector3>>> hulls_;
  std::map<std::string, std::shared_ptr<btCollisionShape>> static_shapes_;
};

}  // namespace aerowrench::sim
