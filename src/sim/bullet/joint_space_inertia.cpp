#include "sim/bullet/joint_space_inertia.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace aerowrench::sim {
bool JointSpaceInertia::supports(const btMultiBody& body) {
  if (body.isBaseKinematic()) return false;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink::eFeatherstoneJointType type = body.getLink(i).m_jointType;
    const bool one_axis_or_none = type == btMultibodyLink::eRevolute ||
                                  type == btMultibodyLink::ePrismatic ||
                                  type == btMultibodyLink::eFixed;
    if (!one_axis_or_none || body.isLinkKinematic(i)) return false;
  }
  return true;
}

bool JointSpaceInertia::update(const btMultiBody& body) {
  body_ = &body;
  coordinates_ = body.getNumDofs() + 6;
  fixed_base_ = body.hasFixedBase();
  base_position_W_ = body.getBasePos();
  const int links = body.getNumLinks();
  world_to_link_.resize(links);
  com_W_.resize(links);
  axis_top_W_.resize(links);
  axis_bottom_W_.resize(links);
  const btMatrix3x3 world_to_base(body.getWorldToBaseRot());
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const int parent = link.m_parent;  // Bullet orders parents before their children
    const btMatrix3x3& world_to_parent = parent < 0 ? world_to_base : world_to_link_[parent];
    const btVector3& parent_com_W = parent < 0 ? base_position_W_ : com_W_[parent];
    world_to_link_[i] = btMatrix3x3(link.m_cachedRotParentToThis) * world_to_parent;
    const btMatrix3x3 link_to_world = world_to_link_[i].transpose();
    com_W_[i] = parent_com_W + link_to_world * link.m_cachedRVector;
    if (link.m_dofCount == 1) {
      axis_top_W_[i] = link_to_world * link.getAxisTop(0);
      axis_bottom_W_[i] = link_to_world * link.getAxisBottom(0);
    }
  }

  mass_matrix_.setZero(coordinates_, coordinates_);
  column_index_.resize(coordinates_);
  column_angular_.resize(coordinates_);
  column_linear_.resize(coordinates_);
  add_body(-1, body.getBaseMass(), body.getBaseInertia(), world_to_base, base_position_W_);
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    add_body(i, link.m_mass, link.m_inertiaLocal, world_to_link_[i], com_W_[i]);
  }

  return factorize();
}

// M = L Lᵀ over the coordinates that move (all but a fixed base's six), by Eigen's LLT in place
// (L overwrites M's lower triangle), then M⁻¹ by solving M X = I; a fixed base's rows and
// columns of M⁻¹ stay zero.
bool JointSpaceInertia::factorize() {
  const int moving = coordinates_ - (fixed_base_ ? 6 : 0);
  inverse_mass_.setZero(coordinates_, coordinates_);
  if (moving == 0) return true;  // a fixed base without joints
  Eigen::Ref<Eigen::MatrixXd> moving_block = mass_matrix_.bottomRightCorner(moving, moving);
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(moving_block);
  // LLT stops at a pivot <= 0, not at a NaN one; a NaN pivot makes every later one NaN.
  if (llt.info() != Eigen::Success || !std::isfinite(moving_block(moving - 1, moving - 1))) {
    return false;
  }
  auto inverse_moving = inverse_mass_.bottomRightCorner(moving, moving);
  inverse_moving.setIdentity();
  llt.solveInPlace(inverse_moving);
  return true;
}

void JointSpaceInertia::add_body(int first_link, double mass_kg,
                                 const btVector3& principal_inertia_kgm2,
                                 const btMatrix3x3& world_to_body, const btVector3& com_W) {
  // M += m Jᵥᵀ Jᵥ + J_ωᵀ I_W J_ω over the lower triangle; I_W = R diag(I) Rᵀ, R body to world.
  const btMatrix3x3 body_to_world = world_to_body.transpose();
  const btMatrix3x3 inertia_W =
      body_to_world.scaled(principal_inertia_kgm2) * body_to_world.transpose();
  Eigen::MatrixXd& M = mass_matrix_;

  // The base's block. Its angular velocity ω moves the centre of mass at ω × r, r the lever from
  // the base's: columns e_k × r of Jᵥ; its linear velocity at v: columns e_k.
  const btVector3 r = com_W - base_position_W_;
  const btVector3 lever_columns[3] = {btVector3(0, -r.z(), r.y()), btVector3(r.z(), 0, -r.x()),
                                      btVector3(-r.y(), r.x(), 0)};  // e_k × r
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      M(j, i) += inertia_W[i][j] + mass_kg * lever_columns[i].dot(lever_columns[j]);
    }
    for (int j = 0; j < 3; ++j) M(3 + j, i) += mass_kg * lever_columns[i][j];
    M(3 + i, 3 + i) += mass_kg;
  }

  // The joints that move the body: angular velocity a and centre-of-mass velocity l per unit
  // rate; with the base ((e_k·I_W a) + m (r × l)_k, m l_k) and with each other.
  int columns = 0;
  for (int l = first_link; l >= 0; l = body_->getLink(l).m_parent) {
    const btMultibodyLink& link = body_->getLink(l);
    if (link.m_dofCount != 1) continue;
    column_index_[columns] = 6 + link.m_dofOffset;
    column_angular_[columns] = axis_top_W_[l];
    column_linear_[columns++] = axis_top_W_[l].cross(com_W - com_W_[l]) + axis_bottom_W_[l];
  }
  for (int j = 0; j < columns; ++j) {
    const int c = column_index_[j];
    const btVector3 inertia_times_angular = inertia_W * column_angular_[j];
    const btVector3 mass_times_linear = mass_kg * column_linear_[j];
    const btVector3 angular_row = inertia_times_angular + r.cross(mass_times_linear);
    for (int k = 0; k < 3; ++k) {
      M(c, k) += angular_row[k];
      M(c, 3 + k) += mass_times_linear[k];
    }
    for (int i = 0; i <= j; ++i) {
      const int row = std::min(column_index_[i], c);
      const int column = std::max(column_index_[i], c);
      M(column, row) +=
          column_angular_[i].dot(inertia_times_angular) + column_linear_[i].dot(mass_times_linear);
    }
  }
}

void JointSpaceInertia::contact_jacobian(int link, const btVector3& point_W,
                                         const btVector3& direction_W, btScalar* jacobian) const {
  const btVector3 base_torque_axis = (point_W - base_position_W_).cross(direction_W);
  for (int i = 0; i < 3; ++i) {
    jacobian[i] = base_torque_axis[i];
    jacobian[3 + i] = direction_W[i];
  }
  for (int i = 6; i < coordinates_; ++i) jacobian[i] = 0.0;
  for (int l = link; l >= 0; l = body_->getLink(l).m_parent) {
    const btMultibodyLink& joint = body_->getLink(l);
    if (joint.m_dofCount != 1) continue;
    jacobian[6 + joint.m_dofOffset] =
        direction_W.dot(axis_top_W_[l].cross(point_W - com_W_[l]) + axis_bottom_W_[l]);
  }
}

void JointSpaceInertia::apply_inverse(const btScalar* generalized_impulse,
                                      btScalar* velocity_change) const {
  const int n = coordinates_;
  double* __restrict change = velocity_change;  // never this object's storage
  for (int i = 0; i < n; ++i) change[i] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double impulse = generalized_impulse[k];
    const double* __restrict column = inverse_mass_.data() + k * n;
    for (int i = 0; i < n; ++i) change[i] += column[i] * impulse;
  }
}

}  // namespace aerowrench::sim
