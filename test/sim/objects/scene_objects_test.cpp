// Tests of scene objects: free fall against the semi-implicit Euler recursion and g·t, a box
// dropped on a table and a sphere and a cylinder dropped on the ground coming to rest at the
// heights the geometry gives (to the collision margin), static fixtures staying put, a sleeping
// object woken by a new velocity or pose, the solid inertias by hand, and bad specs rejected
// with the field named.

#include "sim/objects/scene_objects.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "support/temp_files.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kG = 9.80665;
constexpr double kDt = 1e-3;

SceneObjectSpec box(const std::string& name, double side_m, double mass_kg,
                    const Eigen::Vector3d& p_W) {
  SceneObjectSpec spec;
  spec.name = name;
  spec.geometry.type = GeometryType::box;
  spec.geometry.box_size_m = Eigen::Vector3d::Constant(side_m);
  spec.mass_kg = mass_kg;
  spec.X_WO.translation() = p_W;
  return spec;
}

TEST(SceneObjects, FreeFallFollowsGravity) {
  World world;
  SceneObjects objects(world);
  SceneObjectSpec spec = box("ball", 0.04, 0.2, Eigen::Vector3d(0.1, -0.2, 3.0));
  spec.geometry.type = GeometryType::sphere;
  spec.geometry.radius_m = 0.02;
  spec.v_WO_mps = Eigen::Vector3d(0.5, 0.0, 1.0);
  const int i = objects.add(spec);
  const int n = 400;
  for (int k = 0; k < n; ++k) world.step(kDt);
  const double t = n * kDt;
  // Semi-implicit Euler: v_n = v0 − g n dt, z_n = z0 + v0 t − g dt² n(n+1)/2.
  const Eigen::Vector3d v = objects.linear_velocity_W(i);
  const Eigen::Vector3d p = objects.pose_W(i).translation();
  EXPECT_NEAR(v.z(), 1.0 - kG * t, 1e-9);
  EXPECT_NEAR(v.x(), 0.5, 1e-12);
  EXPECT_NEAR(p.z(), 3.0 + 1.0 * t - kG * kDt * kDt * n * (n + 1) / 2.0, 1e-9);
  EXPECT_NEAR(p.x(), 0.1 + 0.5 * t, 1e-9);
  // Against the exact parabola: within the Euler error g·t·dt/2.
  EXPECT_NEAR(p.z(), 3.0 + t - 0.5 * kG * t * t, 0.5 * kG * t * kDt + 1e-9);
  EXPECT_NEAR(objects.angular_velocity_W(i).norm(), 0.0, 1e-12);
}

TEST(SceneObjects, BoxDroppedOnTableRestsOnIt) {
  World world;
  SceneObjects objects(world);
  const int table =
      objects.add(table_spec("table", Eigen::Vector3d(0.6, 0.8, 0.5), Eigen::Vector3d(1, 0, 0.5)));
  const int b = objects.add(box("box", 0.04, 0.2, Eigen::Vector3d(1.05, 0.1, 0.6)));
  EXPECT_TRUE(objects.is_static(table));
  EXPECT_FALSE(objects.is_static(b));
  for (int k = 0; k < 1500; ++k) world.step(kDt);
  const Eigen::Isometry3d X = objects.pose_W(b);
  // Centre one half side above the table top, to the collision margin; where it fell, to 0.25 mm:
  // it lands at 1.25 m/s, and the solver's warm start from the whole impulse of the impact step
  // (world.solver_warm_start 1) shifts it 0.10 mm sideways (measured; 0.026 mm at 0.85).
  EXPECT_NEAR(X.translation().z(), 0.5 + 0.02, world.settings().collision_margin_m);
  EXPECT_NEAR(X.translation().x(), 1.05, 2.5e-4);
  EXPECT_NEAR(X.translation().y(), 0.1, 2.5e-4);
  EXPECT_LT(objects.linear_velocity_W(b).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(X.linear()).angle(), 1e-3);
  // The table has not moved.
  EXPECT_NEAR((objects.pose_W(table).translation() - Eigen::Vector3d(1, 0, 0.25)).norm(), 0.0,
              1e-15);
}

// An object asleep on a table (Bullet neither integrates nor solves it) is woken when it is given
// a velocity or a pose: one thrown up at 0.5 m/s rises 0.5·t − g t²/2, one set 0.1 m above the
// table falls g t²/2 (t = 0.05 s, to 1 mm: the Euler steps and the contact release).
TEST(SceneObjects, SettingVelocityOrPoseWakesASleepingObject) {
  World world;
  SceneObjects objects(world);
  objects.add(table_spec("table", Eigen::Vector3d(0.6, 0.8, 0.5), Eigen::Vector3d(1, 0, 0.5)));
  const int a = objects.add(box("a", 0.04, 0.2, Eigen::Vector3d(1.05, 0.1, 0.5205)));
  const int b = objects.add(box("b", 0.04, 0.2, Eigen::Vector3d(0.9, -0.1, 0.5205)));
  for (int k = 0; k < 3000; ++k) world.step(kDt);
  ASSERT_TRUE(objects.is_asleep(a));
  ASSERT_TRUE(objects.is_asleep(b));
  const double z_a0 = objects.pose_W(a).translation().z();
  objects.set_velocity_W(a, Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::Zero());
  Eigen::Isometry3d X_b = objects.pose_W(b);
  X_b.translation().z() += 0.1;
  objects.set_pose_W(b, X_b);
  const double t = 0.05;
  for (int k = 0; k < 50; ++k) world.step(kDt);
  EXPECT_FALSE(objects.is_asleep(a));
  EXPECT_FALSE(objects.is_asleep(b));
  EXPECT_NEAR(objects.pose_W(a).translation().z() - z_a0, 0.5 * t - 0.5 * kG * t * t, 1e-3);
  EXPECT_NEAR(X_b.translation().z() - objects.pose_W(b).translation().z(), 0.5 * kG * t * t, 1e-3);
}

TEST(SceneObjects, SphereAndCylinderRestOnTheGround) {
  World world;
  SceneObjects objects(world);
  SceneObjectSpec sphere = box("sphere", 0.0, 0.1, Eigen::Vector3d(0, 0, 0.2));
  sphere.geometry.type = GeometryType::sphere;
  sphere.geometry.radius_m = 0.03;
  // Standing 1 mm above the ground (dropped from higher, a can lands on its rim and topples).
  SceneObjectSpec cylinder = box("can", 0.0, 0.3, Eigen::Vector3d(0.5, 0, 0.061));
  cylinder.geometry.type = GeometryType::cylinder;
  cylinder.geometry.radius_m = 0.033;
  cylinder.geometry.length_m = 0.12;
  sphere.continuous_collision = true;
  const int s = objects.add(sphere);
  const int c = objects.add(cylinder);
  for (int k = 0; k < 1500; ++k) world.step(kDt);
  EXPECT_NEAR(objects.pose_W(s).translation().z(), 0.03, world.settings().collision_margin_m);
  EXPECT_NEAR(objects.pose_W(c).translation().z(), 0.06, world.settings().collision_margin_m)
      << "tilt " << Eigen::AngleAxisd(objects.pose_W(c).linear()).angle() << " rad";
  EXPECT_LT(objects.linear_velocity_W(s).norm(), 1e-3);
  EXPECT_LT(objects.linear_velocity_W(c).norm(), 1e-3);
}

TEST(SceneObjects, SolidInertiasByHand) {
  World world;
  SceneObjects objects(world);
  SceneObjectSpec b = box("b", 0.0, 0.6, Eigen::Vector3d(0, 0, 1));
  b.geometry.box_size_m = Eigen::Vector3d(0.1, 0.2, 0.3);
  const int i = objects.add(b);
  EXPECT_NEAR(objects.inertia_O(i)(0, 0), 0.6 / 12 * (0.04 + 0.09), 1e-15);
  EXPECT_NEAR(objects.inertia_O(i)(2, 2), 0.6 / 12 * (0.01 + 0.04), 1e-15);
  SceneObjectSpec c = box("c", 0.0, 2.0, Eigen::Vector3d(1, 0, 1));
  c.geometry.type = GeometryType::cylinder;
  c.geometry.radius_m = 0.1;
  c.geometry.length_m = 0.4;
  const int j = objects.add(c);
  EXPECT_NEAR(objects.inertia_O(j)(0, 0), 2.0 / 12 * (3 * 0.01 + 0.16), 1e-15);
  EXPECT_NEAR(objects.inertia_O(j)(2, 2), 0.5 * 2.0 * 0.01, 1e-15);
  // Bullet integrates with them: a spin about the box's x axis is kept (torque-free, principal).
  objects.set_velocity_W(i, Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0, 0));
  world.step(kDt);
  EXPECT_NEAR(objects.angular_velocity_W(i).x(), 2.0, 1e-12);
}

// A bar 10 × 2 × 2 cm as an OBJ mesh whose origin is at one end (x from 0 to 0.1 m, z from 0 to
// 0.02 m): its centre of mass is 5 cm from O along x.
SceneObjectSpec end_origin_bar(const std::string& name, const Eigen::Vector3d& p_WO) {
  const auto path = test_support::fresh_dir("SceneObjects", name) / "bar.obj";
  std::ofstream obj(path);
  for (int i = 0; i < 8; ++i) {
    obj << "v " << ((i & 1) ? 0.1 : 0.0) << " " << ((i & 2) ? 0.01 : -0.01) << " "
        << ((i & 4) ? 0.02 : 0.0) << "\n";
  }
  obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  obj.close();
  SceneObjectSpec spec;
  spec.name = name;
  spec.geometry.type = GeometryType::mesh;
  spec.geometry.mesh_path = path;
  spec.density_kg_m3 = 700.0;  // wood
  spec.X_WO.translation() = p_WO;
  return spec;
}

// The bar lies across a table's edge (x = 0) with O on the table: with its centre of mass 1 cm
// beyond the edge it tips off, 1 cm before it it stays (with C taken at O both would stay).
TEST(SceneObjects, MeshObjectBalancesOnItsCentreOfMassNotItsOrigin) {
  World world;
  SceneObjects objects(world);
  objects.add(table_spec("table", Eigen::Vector3d(0.4, 0.4, 0.5), Eigen::Vector3d(-0.2, 0, 0.5)));
  const double margin = world.settings().collision_margin_m;
  const int over = objects.add(end_origin_bar("over", Eigen::Vector3d(-0.04, 0.0, 0.5 + margin)));
  const int on = objects.add(end_origin_bar("on", Eigen::Vector3d(-0.06, 0.1, 0.5 + margin)));
  EXPECT_NEAR(objects.mass_kg(on), 700.0 * 0.1 * 0.02 * 0.02, 1e-6 * 0.028);
  EXPECT_LT((objects.center_of_mass_W(on) - Eigen::Vector3d(-0.01, 0.1, 0.51 + margin)).norm(),
            1e-7);
  EXPECT_LT((objects.mass_properties(on).p_OC_m - Eigen::Vector3d(0.05, 0, 0.01)).norm(), 1e-7);
  for (int k = 0; k < 1000; ++k) world.step(kDt);
  EXPECT_LT(objects.pose_W(over).translation().z(), 0.45) << "did not tip off the edge";
  EXPECT_NEAR(objects.pose_W(on).translation().z(), 0.5, 2 * margin);
  EXPECT_LT((objects.pose_W(on).translation().head<2>() - Eigen::Vector2d(-0.06, 0.1)).norm(),
            1e-3);
  EXPECT_LT(Eigen::AngleAxisd(objects.pose_W(on).linear()).angle(), 1e-2);
}

// Poses and velocities are O's although Bullet's body frame is C: set and read back, and C's
// velocity is O's plus ω × (C − O).
TEST(SceneObjects, MeshObjectPoseAndVelocityAreItsOrigins) {
  World world;
  SceneObjects objects(world);
  const int i = objects.add(end_origin_bar("bar", Eigen::Vector3d(0, 0, 2)));
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(0.3, -0.2, 1.5);
  objects.set_pose_W(i, X_WO);
  EXPECT_LT((objects.pose_W(i).matrix() - X_WO.matrix()).norm(), 1e-6);
  const Eigen::Vector3d v_O(0.4, 0.1, -0.2), w(1.0, -2.0, 0.5);
  objects.set_velocity_W(i, v_O, w);
  EXPECT_LT((objects.linear_velocity_W(i) - v_O).norm(), 1e-6);
  const Eigen::Vector3d p_OC_W = objects.center_of_mass_W(i) - objects.pose_W(i).translation();
  EXPECT_NEAR(p_OC_W.norm(), std::sqrt(0.05 * 0.05 + 0.01 * 0.01), 1e-6);
  const btVector3& v_C = objects.body(i).getLinearVelocity();
  EXPECT_LT((Eigen::Vector3d(v_C.x(), v_C.y(), v_C.z()) - (v_O + w.cross(p_OC_W))).norm(), 1e-6);
  // Free flight: C falls as the semi-implicit Euler recursion gives, g dt² n(n+1)/2 after n
  // steps, whatever the spin.
  const Eigen::Vector3d c0 = objects.center_of_mass_W(i);
  const int n = 100;
  for (int k = 0; k < n; ++k) world.step(kDt);
  const Eigen::Vector3d fall(0, 0, 0.5 * kG * kDt * kDt * n * (n + 1));
  EXPECT_LT((objects.center_of_mass_W(i) - (c0 + (v_O + w.cross(p_OC_W)) * n * kDt - fall)).norm(),
            1e-6);
}

TEST(SceneObjects, RejectsBadSpecs) {
  World world;
  SceneObjects objects(world);
  SceneObjectSpec bad = box("crate", 0.04, -1.0, Eigen::Vector3d::Zero());
  try {
    objects.add(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("object.crate.mass_kg = -1"), std::string::npos)
        << e.what();
  }
  bad = box("crate", 0.04, 0.2, Eigen::Vector3d::Zero());
  bad.geometry.box_size_m.y() = 0.0;
  EXPECT_THROW(objects.add(bad), std::invalid_argument);
  bad = box("crate", 0.04, 0.2, Eigen::Vector3d::Zero());
  bad.X_WO.linear() *= 2.0;
  EXPECT_THROW(objects.add(bad), std::invalid_argument);
  objects.add(box("crate", 0.04, 0.2, Eigen::Vector3d(0, 0, 1)));
  EXPECT_THROW(objects.add(box("crate", 0.04, 0.2, Eigen::Vector3d(0, 0, 2))),
               std::invalid_argument);
  const int table =
      objects.add(table_spec("t", Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(3, 0, 1)));
  EXPECT_THROW(objects.set_pose_W(table, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(objects.index("nothing"), std::invalid_argument);
  bad = box("both", 0.04, 0.2, Eigen::Vector3d(0, 0, 3));
  bad.density_kg_m3 = 800.0;
  try {
    objects.add(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("object.both.density_kg_m3 = 800"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(objects.index("t"), table);
}

}  // namespace
}  // namespace aerowrench::sim
