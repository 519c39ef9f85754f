#include "sim/objects/object_mass_properties.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "sim/model/mesh_cache.hpp"
#include "sim/model/model_error.hpp"

namespace aerowrench::sim {
namespace {

using std::numbers::pi;

// The triangles of the convex hull of `vertices` (each planar face fanned from its first
// vertex), counter-clockwise seen from outside, in the input's double coordinates.
std::vector<std::array<Eigen::Vector3d, 3>> hull_triangles(
    const std::vector<Eigen::Vector3d>& vertices) {
  btConvexHullComputer hull;
  hull.compute(vertices.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
               static_cast<int>(vertices.size()), 0.0, 0.0);
  const auto vertex = [&](int hull_index) -> const Eigen::Vector3d& {
    return vertices[static_cast<std::size_t>(hull.original_vertex_index[hull_index])];
  };
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int apex = first->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
         e->getTargetVertex() != apex; e = e->getNextEdgeOfFace()) {
      triangles.push_back(
          {vertex(apex), vertex(e->getSourceVertex()), vertex(e->getTargetVertex())});
    }
  }
  return triangles;
}

ObjectMassProperties mesh_unit_mass_properties(const Geometry& g) {
  const std::shared_ptr<const TriangleMesh> mesh =
      MeshCache::instance().mesh(g.mesh_path, g.mesh_scale);
  const std::vector<std::array<Eigen::Vector3d, 3>> triangles =
      mesh->vertices_m.size() >= 4 ? hull_triangles(mesh->vertices_m)
                                   : std::vector<std::array<Eigen::Vector3d, 3>>{};
  // The solid as tetrahedra from a reference point r (a hull vertex) to each face triangle
  // (a, b, c): volume V = (a−r)·((b−r)×(c−r))/6, centroid r + (a+b+c−3r)/4, and second moment
  // about r, ∫x xᵀ dV = V/20·(a aᵀ + b bᵀ + c cᵀ + (a+b+c)(a+b+c)ᵀ) with a, b, c relative to r.
  const Eigen::Vector3d r = triangles.empty() ? Eigen::Vector3d::Zero() : triangles.front()[0];
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = t[0] - r, b = t[1] - r, c = t[2] - r, sum = a + b + c;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first_moment += v / 4.0 * sum;
    second_moment +=
        v / 20.0 *
        (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (!(volume > 0) || !std::isfinite(volume)) {
    std::ostringstream out;
    out << g.mesh_path.string() << ": the convex hull of the mesh has volume " << volume
        << " m^3: expected a solid (a flat or degenerate mesh has no mass properties)";
    throw ModelError(out.str());
  }
  ObjectMassProperties p;
  p.volume_m3 = volume;
  p.mass_kg = 1.0;
  const Eigen::Vector3d d = first_moment / volume;  // C − r
  p.p_OC_m = r + d;
  // Per unit mass about C: the second moment shifted to C, then I = tr(S)·1 − S.
  const Eigen::Matrix3d S = second_moment / volume - d * d.transpose();
  const Eigen::Matrix3d inertia = S.trace() * Eigen::Matrix3d::Identity() - S;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertia);
  p.inertia_C_kgm2 = principal.eigenvalues();
  p.R_OC = principal.eigenvectors();
  if (p.R_OC.determinant() < 0) p.R_OC.col(2) *= -1.0;
  return p;
}

}  // namespace

Eigen::Isometry3d ObjectMassProperties::X_OC() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_OC;
  X.translation() = p_OC_m;
  return X;
}

Eigen::Matrix3d ObjectMassProperties::inertia_O_kgm2() const {
  const Eigen::Matrix3d I_C = R_OC * inertia_C_kgm2.asDiagonal() * R_OC.transpose();
  return I_C + mass_kg * (p_OC_m.squaredNorm() * Eigen::Matrix3d::Identity() -
                          p_OC_m * p_OC_m.transpose());
}

double solid_volume_m3(const Geometry& g) {
  switch (g.type) {
    case GeometryType::box:
      return g.box_size_m.prod();
    case GeometryType::cylinder:
      return pi * g.radius_m * g.radius_m * g.length_m;
    case GeometryType::sphere:
      return 4.0 / 3.0 * pi * std::pow(g.radius_m, 3);
    case GeometryType::mesh:
      break;
  }
  return mesh_unit_mass_properties(g).volume_m3;
}

ObjectMassProperties object_mass_properties(const Geometry& g, double mass_kg,
                                            double density_kg_m3) {
  if (!(mass_kg > 0.0) && !(density_kg_m3 > 0.0)) {
    std::ostringstream out;
    out << "object mass properties: mass " << mass_kg << " kg and density " << density_kg_m3
        << " kg/m^3: expected one of them > 0";
    throw std::invalid_argument(out.str());
  }
  ObjectMassProperties p;
  if (g.type == GeometryType::mesh) {
    p = mesh_unit_mass_properties(g);
  } else {
    p.volume_m3 = solid_volume_m3(g);
  }
  const double m = mass_kg > 0.0 ? mass_kg : density_kg_m3 * p.volume_m3;
  p.mass_kg = m;
  switch (g.type) {
    case GeometryType::box: {
      const Eigen::Vector3d s = g.box_size_m.cwiseProduct(g.box_size_m);
      p.inertia_C_kgm2 = m / 12.0 * Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y());
      break;
    }
    case GeometryType::cylinder: {
      const double r2 = g.radius_m * g.radius_m, h2 = g.length_m * g.length_m;
      const double lateral = m / 12.0 * (3.0 * r2 + h2);
      p.inertia_C_kgm2 = Eigen::Vector3d(lateral, lateral, 0.5 * m * r2);
      break;
    }
    case GeometryType::sphere:
      p.inertia_C_kgm2 = Eigen::Vector3d::Constant(0.4 * m * g.radius_m * g.radius_m);
      break;
    case GeometryType::mesh:
      p.inertia_C_kgm2 *= m;
      break;
  }
  return p;
}

}  // namespace aerowrench::sim
