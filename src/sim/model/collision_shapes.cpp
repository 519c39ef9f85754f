#include "sim/model/collision_shapes.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "sim/model/mesh_cache.hpp"

namespace aerowrench::sim {

std::shared_ptr<btCollisionShape> make_collision_shape(const Geometry& geometry, bool static_link,
                                                       double margin_m) {
  switch (geometry.type) {
    case GeometryType::box: {
      const Eigen::Vector3d half = 0.5 * geometry.box_size_m;
      auto shape = std::make_shared<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
      shape->setMargin(margin_m);
      return shape;
    }
    case GeometryType::cylinder: {
      auto shape = std::make_shared<btCylinderShapeZ>(
          btVector3(geometry.radius_m, geometry.radius_m, 0.5 * geometry.length_m));
      shape->setMargin(margin_m);
      return shape;
    }
    case GeometryType::sphere:
      return std::make_shared<btSphereShape>(geometry.radius_m);
    case GeometryType::mesh: {
      MeshCache& cache = MeshCache::instance();
      if (static_link) {
        return cache.static_triangle_shape(geometry.mesh_path, geometry.mesh_scale, margin_m);
      }
      const auto hull = cache.convex_hull(geometry.mesh_path, geometry.mesh_scale);
      auto shape = std::make_shared<btConvexHullShape>(
          hull->front().m_floats, static_cast<int>(hull->size()), sizeof(btVector3));
      shape->setMargin(margin_m);
      shape->recalcLocalAabb();
      return shape;
    }
  }
  return nullptr;
}

ModelError collision_mesh_error(const UrdfModel& model, const Link& link,
                                const ModelError& mesh_error) {
  return ModelError(model.source_path.string() + ": link '" + link.name + "': collision mesh " +
                    mesh_error.what());
}

void check_collision_meshes(const UrdfModel& model) {
  MeshCache& cache = MeshCache::instance();
  for (const Link& link : model.links) {
    for (const Collision& collision : link.collisions) {
      if (collision.geometry.type != GeometryType::mesh) continue;
      try {
        cache.mesh(collision.geometry.mesh_path, collision.geometry.mesh_scale);
      } catch (const ModelError& e) {
        throw collision_mesh_error(model, link, e);
      }
    }
  }
}

}  // namespace aerowrench::sim
