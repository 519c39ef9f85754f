// Tests of the objects' mass properties against hand calculations: the solid box, cylinder and
// sphere (volume, moments, mass from a density); meshes written here as OBJ and STL files — a
// cube off the mesh origin (centre, volume, a²/6 per kg), a box turned and moved (the tensor about
// the origin against R diag(I) Rᵀ plus the parallel-axis term), the corner tetrahedron (its
// products of inertia about the origin, −m a²/20, are not zero), a cube with vertices inside
// and a non-convex L prism (their convex hulls), and a flat mesh refused naming the file.

#include "sim/objects/object_mass_properties.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <fstream>
#include <numbers>
#include <vector>

#include "sim/model/mesh_cache.hpp"
#include "sim/model/model_error.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::sim {
namespace {

using std::numbers::pi;
using Face = std::vector<int>;  // 0-based vertex indices, counter-clockwise seen from outside

std::filesystem::path write_obj(const std::string& name, const std::vector<Eigen::Vector3d>& v,
                                const std::vector<Face>& faces) {
  const auto path = test_support::fresh_dir("ObjectMassProperties", name) / (name + ".obj");
  std::ofstream out(path);
  out.precision(17);
  for (const Eigen::Vector3d& p : v) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const Face& f : faces) {
    out << "f";
    for (int i : f) out << " " << i + 1;
    out << "\n";
  }
  return path;
}

std::filesystem::path write_stl(const std::string& name, const std::vector<Eigen::Vector3d>& v,
                                const std::vector<std::array<int, 3>>& triangles) {
  const auto path = test_support::fresh_dir("ObjectMassProperties", name) / (name + ".stl");
  std::ofstream out(path);
  out.precision(17);
  out << "solid " << name << "\n";
  for (const auto& t : triangles) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
    for (int i : t) out << "   vertex " << v[i].x() << " " << v[i].y() << " " << v[i].z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return path;
}

// The 8 corners of a box of extents `size` centred at `centre`, turned by R about its centre.
std::vector<Eigen::Vector3d> box_corners(const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                                         const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    v.push_back(centre + R * s.cwiseProduct(size));
  }
  return v;
}

const std::vector<Face> kBoxFaces{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

Geometry mesh(const std::filesystem::path& path) {
  Geometry g;
  g.type = GeometryType::mesh;
  g.mesh_path = path;
  return g;
}

// assimp reads vertices as float (6e-8 relative): the sums are double.
constexpr double kRel = 1e-6;

TEST(ObjectMassProperties, SolidShapesByHand) {
  Geometry box;
  box.box_size_m = Eigen::Vector3d(0.1, 0.2, 0.3);
  const ObjectMassProperties b = object_mass_properties(box, 0.6, 0.0);
  EXPECT_DOUBLE_EQ(b.volume_m3, 0.006);
  EXPECT_DOUBLE_EQ(b.inertia_C_kgm2.x(), 0.6 / 12 * (0.04 + 0.09));
  EXPECT_DOUBLE_EQ(b.inertia_C_kgm2.y(), 0.6 / 12 * (0.01 + 0.09));
  EXPECT_DOUBLE_EQ(b.inertia_C_kgm2.z(), 0.6 / 12 * (0.01 + 0.04));
  EXPECT_EQ(b.p_OC_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(b.R_OC, Eigen::Matrix3d::Identity());

  Geometry cylinder;
  cylinder.type = GeometryType::cylinder;
  cylinder.radius_m = 0.1;
  cylinder.length_m = 0.4;
  const ObjectMassProperties c = object_mass_properties(cylinder, 0.0, 1000.0);  // water
  EXPECT_NEAR(c.volume_m3, pi * 0.01 * 0.4, 1e-15);
  EXPECT_NEAR(c.mass_kg, 1000.0 * pi * 0.004, 1e-12);
  EXPECT_NEAR(c.inertia_C_kgm2.x(), c.mass_kg / 12 * (3 * 0.01 + 0.16), 1e-12);
  EXPECT_NEAR(c.inertia_C_kgm2.z(), 0.5 * c.mass_kg * 0.01, 1e-12);

  Geometry sphere;
  sphere.type = GeometryType::sphere;
  sphere.radius_m = 0.05;
  const ObjectMassProperties s = object_mass_properties(sphere, 0.0, 2700.0);  // aluminium
  EXPECT_NEAR(s.mass_kg, 2700.0 * 4.0 / 3.0 * pi * 1.25e-4, 1e-12);
  EXPECT_NEAR(s.inertia_C_kgm2.y(), 0.4 * s.mass_kg * 0.0025, 1e-15);
  EXPECT_THROW(object_mass_properties(sphere, 0.0, 0.0), std::invalid_argument);
}

TEST(ObjectMassProperties, CubeMeshOffTheOriginHasItsCentreThere) {
  const double a = 0.04;
  const Eigen::Vector3d centre(0.01, -0.02, 0.03);
  const auto path = write_obj("cube", box_corners(Eigen::Vector3d::Constant(a), centre), kBoxFaces);
  const ObjectMassProperties p = object_mass_properties(mesh(path), 0.2, 0.0);
  EXPECT_NEAR(p.volume_m3, a * a * a, kRel * a * a * a);
  EXPECT_LT((p.p_OC_m - centre).norm(), 1e-8);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.inertia_C_kgm2[i], 0.2 * a * a / 6, kRel * 0.2 * a * a);
  // The same cube read from 12 STL triangles, and by density.
  std::vector<std::array<int, 3>> triangles;
  for (const Face& f : kBoxFaces) {
    triangles.push_back({f[0], f[1], f[2]});
    triangles.push_back({f[0], f[2], f[3]});
  }
  const auto stl =
      write_stl("cube_stl", box_corners(Eigen::Vector3d::Constant(a), centre), triangles);
  const ObjectMassProperties q = object_mass_properties(mesh(stl), 0.0, 500.0);
  EXPECT_NEAR(q.mass_kg, 500.0 * a * a * a, kRel * q.mass_kg);
  EXPECT_LT((q.p_OC_m - centre).norm(), 1e-8);
}

TEST(ObjectMassProperties, TurnedBoxMeshAboutTheOriginByParallelAxes) {
  const Eigen::Vector3d size(0.02, 0.05, 0.08), centre(0.1, 0.05, -0.03);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.4, Eigen::Vector3d(1, 1, 0).normalized()))
                                .toRotationMatrix();
  const auto path = write_obj("turned_box", box_corners(size, centre, R), kBoxFaces);
  const double m = 0.3;
  const ObjectMassProperties p = object_mass_properties(mesh(path), m, 0.0);
  const Eigen::Vector3d s = size.cwiseProduct(size);
  const Eigen::Vector3d moments =
      m / 12 * Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y());
  const Eigen::Matrix3d expected =
      R * moments.asDiagonal() * R.transpose() +
      m * (centre.squaredNorm() * Eigen::Matrix3d::Identity() - centre * centre.transpose());
  EXPECT_LT((p.inertia_O_kgm2() - expected).norm(), kRel * expected.norm());
  EXPECT_LT((p.p_OC_m - centre).norm(), 1e-8);
  // C is a principal frame: the tensor about C in C's axes is diagonal, its moments R's.
  EXPECT_NEAR(std::abs(p.R_OC.determinant()), 1.0, 1e-12);
  Eigen::Vector3d sorted = p.inertia_C_kgm2;
  std::sort(sorted.data(), sorted.data() + 3);
  Eigen::Vector3d sorted_expected = moments;
  std::sort(sorted_expected.data(), sorted_expected.data() + 3);
  EXPECT_LT((sorted - sorted_expected).norm(), kRel * moments.norm());
}

TEST(ObjectMassProperties, CornerTetrahedronHasProductsOfInertia) {
  const double a = 0.06, m = 0.1;
  const auto path = write_obj("tetrahedron",
                              {Eigen::Vector3d::Zero(), a * Eigen::Vector3d::UnitX(),
                               a * Eigen::Vector3d::UnitY(), a * Eigen::Vector3d::UnitZ()},
                              {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  const ObjectMassProperties p = object_mass_properties(mesh(path), m, 0.0);
  EXPECT_NEAR(p.volume_m3, a * a * a / 6, kRel * a * a * a);
  EXPECT_LT((p.p_OC_m - Eigen::Vector3d::Constant(a / 4)).norm(), 1e-8);
  // About the corner: ∫(y² + z²) dm = m a²/5, ∫x y dm = m a²/20.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(-m * a * a / 20);
  expected.diagonal().setConstant(m * a * a / 5);
  EXPECT_LT((p.inertia_O_kgm2() - expected).norm(), kRel * expected.norm());
}

TEST(ObjectMassProperties, MeshesAreTheSolidsOfTheirConvexHulls) {
  const double a = 0.05;
  std::vector<Eigen::Vector3d> v =
      box_corners(Eigen::Vector3d::Constant(a), Eigen::Vector3d::Zero());
  v.push_back(Eigen::Vector3d(0.01, 0.0, -0.005));  // inside, in a stray triangle
  std::vector<Face> faces = kBoxFaces;
  faces.push_back({8, 0, 1});
  const ObjectMassProperties cube =
      object_mass_properties(mesh(write_obj("cube_inside", v, faces)), 1.0, 0.0);
  EXPECT_NEAR(cube.volume_m3, a * a * a, kRel * a * a * a);
  EXPECT_LT(cube.p_OC_m.norm(), 1e-8);
  // An L prism (a 2×2 square less one quarter, extruded by h): its hull cuts the notch by the
  // diagonal, filling half the missing quarter: area 3.5 of 4 quarters.
  const double q = 0.02, h = 0.03;
  std::vector<Eigen::Vector3d> l;
  const std::array<Eigen::Vector2d, 6> outline{
      Eigen::Vector2d(0, 0), Eigen::Vector2d(2 * q, 0), Eigen::Vector2d(2 * q, q),
      Eigen::Vector2d(q, q), Eigen::Vector2d(q, 2 * q), Eigen::Vector2d(0, 2 * q)};
  for (double z : {0.0, h}) {
    for (const Eigen::Vector2d& c : outline) l.emplace_back(c.x(), c.y(), z);
  }
  std::vector<Face> l_faces{{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (int i = 0; i < 6; ++i) l_faces.push_back({i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i});
  const ObjectMassProperties hull =
      object_mass_properties(mesh(write_obj("l_prism", l, l_faces)), 0.0, 1000.0);
  EXPECT_NEAR(hull.volume_m3, 3.5 * q * q * h, kRel * q * q * h);
  // Its centre: the 2q square's (at q) less the cut corner triangle's (area q²/2, at 5q/3), on
  // the diagonal, at z = h/2.
  const double cx = (4 * q * q * q - 0.5 * q * q * (5.0 / 3.0 * q)) / (3.5 * q * q);
  EXPECT_LT((hull.p_OC_m - Eigen::Vector3d(cx, cx, h / 2)).norm(), 1e-8);
}

TEST(ObjectMassProperties, FlatMeshIsRefusedNamingTheFile) {
  const auto path = write_obj("flat",
                              {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0),
                               Eigen::Vector3d(0.1, 0.1, 0), Eigen::Vector3d(0, 0.1, 0)},
                              {{0, 1, 2, 3}});
  try {
    object_mass_properties(mesh(path), 0.1, 0.0);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("volume"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerowrench::sim
