#pragma once
// Bullet collision shapes for URDF collision geometry.

#include <memory>

#include "sim/model/model_error.hpp"
#include "sim/model/urdf_model.hpp"

class btCollisionShape;

namespace aerowrench::sim {

// box → btBoxShape (half extents), cylinder → btCylinderShapeZ (URDF cylinders lie along z),
// sphere → btSphereShape, mesh → btConvexHullShape of the scaled mesh (moving links) or a shared
// btBvhTriangleMeshShape (links that never move). Convex shapes get margin_m [m]; a sphere's
// margin is its radius, as in Bullet. Meshes come from MeshCache; throws ModelError naming the
// mesh file when it cannot be read.
std::shared_ptr<btCollisionShape> make_collision_shape(const Geometry& geometry, bool static_link,
                                                       double margin_m);

// The ModelError for a collision mesh of `link` that cannot be used, `mesh_error` being what
// MeshCache threw (it names the mesh file):
//   "<urdf>: link '<link>': collision mesh <mesh file>: <reason>".
// Robot reports a bad mesh with it, and so does check_collision_meshes().
ModelError collision_mesh_error(const UrdfModel& model, const Link& link,
                                const ModelError& mesh_error);

// Reads every collision mesh of `model` through MeshCache, as Robot does when it builds the
// colliders, so that a mesh that cannot be read, holds no triangles or has non-finite vertices
// is found without building a world (aerowrench inspect). Throws collision_mesh_error().
void check_collision_meshes(const UrdfModel& model);

}  // namespace aerowrench::sim
