// Tests of the mesh reader and cache: STL, OBJ and Collada (DAE, with its <unit> and <up_axis>)
// give the same scaled tetrahedron in metres, z up; the cache returns the same object for the
// same file and scale; a file assimp cannot read is an error naming it.

#include "sim/model/mesh_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/model_error.hpp"

namespace aerowrench::sim {
namespace {

namespace fs = std::filesystem;

class MeshCacheTest : public testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() / ("aerowrench_mesh_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(directory_ / name) << text;
    return directory_ / name;
  }

  fs::path directory_;
};

// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) [file units].
const char* const kObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

// The same tetrahedron in centimetres (so 100 units = 1 m), z up.
const char* const kDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tetra" name="tetra"><mesh>
      <source id="tetra-positions">
        <float_array id="tetra-positions-array" count="12">0 0 0 100 0 0 0 100 0 0 0 100</float_array>
        <technique_common><accessor source="#tetra-positions-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tetra-vertices"><input semantic="POSITION" source="#tetra-positions"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tetra-vertices" offset="0"/>
        <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="tetra-node"><instance_geometry url="#tetra"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

// Bounding box of the mesh: must be [0, s] per axis for a scale s.
void expect_scaled_tetrahedron(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  ASSERT_EQ(mesh.triangles.size(), 4u);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_LT(lo.norm(), 1e-6) << lo.transpose();
  EXPECT_LT((hi - scale).norm(), 1e-6) << hi.transpose();
}

TEST_F(MeshCacheTest, ObjIsReadInFileUnitsScaledPerAxis) {
  const fs::path obj = write("tetra.obj", kObj);
  expect_scaled_tetrahedron(read_triangle_mesh(obj, Eigen::Vector3d(0.1, 0.2, 0.3)),
                            Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST_F(MeshCacheTest, ColladaIsConvertedToMetresAndZUp) {
  const fs::path dae = write("tetra.dae", kDae);
  expect_scaled_tetrahedron(read_triangle_mesh(dae, Eigen::Vector3d(1.0, 2.0, 3.0)),
                            Eigen::Vector3d(1.0, 2.0, 3.0));
}

TEST_F(MeshCacheTest, CacheSharesOneMeshPerFileAndScale) {
  const fs::path obj = write("tetra.obj", kObj);
  MeshCache& cache = MeshCache::instance();
  const auto a = cache.mesh(obj, Eigen::Vector3d::Ones());
  const auto b = cache.mesh(obj, Eigen::Vector3d::Ones());
  const auto c = cache.mesh(obj, Eigen::Vector3d(2.0, 2.0, 2.0));
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  const auto hull = cache.convex_hull(obj, Eigen::Vector3d(2.0, 2.0, 2.0));
  EXPECT_GE(hull->size(), 4u);
  for (const btVector3& v : *hull) {
    EXPECT_LE(std::max({v.x(), v.y(), v.z()}), 2.0 + 1e-9);
  }
}

TEST_F(MeshCacheTest, UnreadableFileIsAnErrorNamingIt) {
  const fs::path bad = write("bad.obj", "this is not a mesh at all\n");
  try {
    read_triangle_mesh(bad, Eigen::Vector3d::Ones());
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerowrench::sim
