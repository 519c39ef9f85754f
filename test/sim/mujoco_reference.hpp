// MuJoCo 2.2.2 as an independent reference engine for the sim tests.
//
// The URDF is loaded by MuJoCo's own URDF importer (mj_loadXML), so neither the
// URDF parsing nor the frame bookkeeping is shared with src/sim. The text given to
// MuJoCo is derived from the same URDF file the Bullet loader reads by
// test/support/mujoco_urdf.hpp: a world link and a floating joint to the root link (a MuJoCo
// free joint), fusestatic="false" (fixed-joint links stay separate bodies, so their frames
// can be compared), the URDF <inertial> as written, and every <visual> and <collision>
// removed: only the dynamics are compared, contacts are disabled anyway, and meshes need not
// be found. xpos/xquat are directly comparable with URDF link-frame poses.
//
// Options set after loading: contacts, joint limits and friction loss disabled
// (MuJoCo's friction loss is a dry-friction constraint, not the smoothed law of
// src/sim; a test that needs friction adds that law as an applied force). Joint
// damping from URDF <dynamics damping> stays: MuJoCo applies it as a passive force,
// an independent check of the damping src/sim adds. Armature is 0 (URDF has none).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "support/mujoco_urdf.hpp"

namespace aerowrench::sim::test {

using aerowrench::test::mujoco_urdf_from;
using aerowrench::test::urdf_root_link;

/// A floating-base URDF model simulated by MuJoCo, with joint torques and a base wrench
/// held constant over each step (zero-order hold), as in the Bullet world.
class MujocoReference {
 public:
  /// @param urdf_text  the URDF as the Bullet loader reads it
  /// @param dt_s       time step [s]
  /// @param gravity_W  gravity in the world frame (z up) [m/s^2]
  /// @param integrator mjINT_RK4 (reference) or mjINT_EULER (semi-implicit, like Bullet)
  MujocoReference(const std::string& urdf_text, double dt_s, const Eigen::Vector3d& gravity_W,
                  int integrator = mjINT_RK4) {
    model_ = aerowrench::test::load_mujoco_text(mujoco_urdf_from(urdf_text), "crosscheck.urdf");
    root_link_ = urdf_root_link(urdf_text);
    mjModel* m = model_.get();
    m->opt.timestep = dt_s;
    m->opt.integrator = integrator;
    m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_FRICTIONLOSS;
    for (int i = 0; i < 3; ++i) {
      m->opt.gravity[i] = gravity_W[i];
    }
    for (int i = 0; i < m->nv; ++i) {
      m->dof_armature[i] = 0.0;
    }
    data_.reset(mj_makeData(m));
    root_body_ = body_id(root_link_);
    mj_forward(m, data_.get());
  }

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  double time_s() const { return data_->time; }

  int body_id(const std::string& link) const {
    const int id = mj_name2id(model_.get(), mjOBJ_BODY, link.c_str());
    if (id < 0) {
      throw std::runtime_error("MuJoCo model has no body for link " + link);
    }
    return id;
  }

  int joint_id(const std::string& joint) const {
    const int id = mj_name2id(model_.get(), mjOBJ_JOINT, joint.c_str());
    if (id < 0) {
      throw std::runtime_error("MuJoCo model has no joint " + joint);
    }
    return id;
  }

  /// Sets the generalized force of a 1-DoF joint [N m or N] for the next step.
  void set_joint_effort(const std::string& joint, double effort) {
    data_->qfrc_applied[model_->jnt_dofadr[joint_id(joint)]] = effort;
  }

  /// Sets the force [N] and torque [N m] (world frame, at the root link's COM) for the next step.
  void set_base_wrench(const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) {
    for (int i = 0; i < 3; ++i) {
      data_->xfrc_applied[6 * root_body_ + i] = force_W[i];
      data_->xfrc_applied[6 * root_body_ + 3 + i] = torque_W[i];
    }
  }

  /// Sets the root link's URDF-frame pose and the joint positions [rad or m]; velocities zero.
  void set_root_pose(const Eigen::Isometry3d& T_W_root) {
    const int q = model_->jnt_qposadr[joint_id("world_to_" + root_link_)];
    const Eigen::Quaterniond quat(T_W_root.rotation());
    for (int i = 0; i < 3; ++i) {
      data_->qpos[q + i] = T_W_root.translation()[i];
    }
    data_->qpos[q + 3] = quat.w();
    data_->qpos[q + 4] = quat.x();
    data_->qpos[q + 5] = quat.y();
    data_->qpos[q + 6] = quat.z();
    mj_forward(model_.get(), data_.get());
  }

  void set_joint_position(const std::string& joint, double position) {
    data_->qpos[model_->jnt_qposadr[joint_id(joint)]] = position;
    mj_forward(model_.get(), data_.get());
  }

  /// One step of dt; the applied efforts and wrench stay as set (zero-order hold).
  void step() { mj_step(model_.get(), data_.get()); }

  /// World pose of a link's URDF frame (MuJoCo body frame).
  Eigen::Isometry3d link_pose(const std::string& link) const {
    const int b = body_id(link);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const mjtNum* q = data_->xquat + 4 * b;
    T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    T.translation() =
        Eigen::Vector3d(data_->xpos[3 * b], data_->xpos[3 * b + 1], data_->xpos[3 * b + 2]);
    return T;
  }

  double joint_position(const std::string& joint) const {
    return data_->qpos[model_->jnt_qposadr[joint_id(joint)]];
  }

  double joint_velocity(const std::string& joint) const {
    return data_->qvel[model_->jnt_dofadr[joint_id(joint)]];
  }

  /// Whole-body centre of mass [m] and inertia about it [kg m^2], world axes, from MuJoCo's
  /// body COM frames (xipos, ximat) and principal moments (body_inertia).
  void mass_properties(Eigen::Vector3d& com_W, Eigen::Matrix3d& inertia_W) const {
    const double mass = total_mass_kg();
    com_W.setZero();
    for (int b = 0; b < model_->nbody; ++b) {
      com_W += model_->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(data_->xipos + 3 * b);
    }
    com_W /= mass;
    inertia_W.setZero();
    for (int b = 0; b < model_->nbody; ++b) {
      const Eigen::Matrix3d R =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->ximat + 9 * b);
      const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(data_->xipos + 3 * b) - com_W;
      inertia_W +=
          R * Eigen::Map<const Eigen::Vector3d>(model_->body_inertia + 3 * b).asDiagonal() *
              R.transpose() +
          model_->body_mass[b] *
              (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
  }

  double total_mass_kg() const {
    double mass = 0.0;
    for (int b = 0; b < model_->nbody; ++b) {
      mass += model_->body_mass[b];
    }
    return mass;
  }

 private:
  aerowrench::test::MujocoModel model_;
  aerowrench::test::MujocoData data_;
  std::string root_link_;
  int root_body_ = -1;
};

}  // namespace aerowrench::sim::test
