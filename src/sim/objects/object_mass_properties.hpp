#pragma once
// Mass properties of a scene object's solid of uniform density: its volume, mass, centre of
// mass C and principal moments of inertia about C, in the object frame O (the geometry frame,
// sim/objects/scene_objects.hpp).
//
//  - box (extents a, b, c): V = a b c, C = O, I = m/12·(b²+c², a²+c², a²+b²);
//  - cylinder (radius r, length h along z): V = π r² h, C = O,
//    I = (m/12·(3r²+h²), m/12·(3r²+h²), m r²/2);
//  - sphere (radius r): V = 4/3·π r³, C = O, I = 2/5·m r²;
//  - mesh: the solid bounded by the convex hull of the scaled mesh's vertices (the shape it
//    collides with, sim/model/collision_shapes.hpp; a non-convex mesh is filled in). The hull's
//    faces come from Bullet's btConvexHullComputer (on the mesh's double vertices); volume,
//    centre and inertia are sums over tetrahedra from a hull vertex to each face triangle, in
//    double, and the principal axes Eigen's SelfAdjointEigenSolver's. (Bullet's
//    btConvexTriangleMeshShape::calculatePrincipalAxisTransform sums the same tetrahedra but
//    finds the axes by a Jacobi sweep that stops at 1e-5: moments off by 5e-4 relative for a box
//    10 cm from its origin; here 2e-8, assimp reading vertices as float.) C and the principal
//    axes follow from the mesh; its origin need not be its centroid.
// The mass is given, or the density times V.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {

struct ObjectMassProperties {
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
  Eigen::Vector3d p_OC_m = Eigen::Vector3d::Zero();          // centre of mass C in O [m]
  Eigen::Matrix3d R_OC = Eigen::Matrix3d::Identity();        // principal axes (columns) in O
  Eigen::Vector3d inertia_C_kgm2 = Eigen::Vector3d::Zero();  // principal moments about C

  // X_OC: the principal frame C in O.
  Eigen::Isometry3d X_OC() const;
  // The inertia tensor about O in O axes (parallel-axis theorem) [kg m²].
  Eigen::Matrix3d inertia_O_kgm2() const;
};

// The solid's volume [m³]. Meshes are read through MeshCache (ModelError naming the file when it
// cannot be read; a hull of zero volume, e.g. a flat mesh, is a ModelError too).
double solid_volume_m3(const Geometry& geometry);

// With mass_kg > 0, or else density_kg_m3 > 0 (mass = density · volume); std::invalid_argument
// when neither is > 0. Meshes as solid_volume_m3.
ObjectMassProperties object_mass_properties(const Geometry& geometry, double mass_kg,
                                            double density_kg_m3);

}  // namespace aerowrench::sim
