#pragma once
// Kinematics and mass properties computed straight from a UrdfModel, without Bullet: used by
// `aerowrench inspect`, and as an independent reference for the Bullet-built robot in tests.
// Everything is expressed in the root link frame R.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {

// Pose of the child link frame in the parent link frame for joint position q [rad or m]:
// X_PC = X_PJ · Rot(axis_J, q) (revolute, continuous) or X_PJ · Trans(q · axis_J) (prismatic);
// q is ignored for fixed joints.
Eigen::Isometry3d joint_transform(const Joint& joint, double q);

// X_RL of every link (index as in model.links). q holds one entry per joint (model.joints order;
// entries of fixed joints are ignored); an empty q means all zeros.
std::vector<Eigen::Isometry3d> link_poses_in_root(const UrdfModel& model,
                                                  const Eigen::VectorXd& q = {});

struct MassProperties {
  double total_mass_kg = 0.0;
  Eigen::Vector3d com_R = Eigen::Vector3d::Zero();                // whole-body centre of mass [m]
  Eigen::Matrix3d inertia_about_com_R = Eigen::Matrix3d::Zero();  // [kg m²], axes of R
};

// Whole-body mass properties at joint positions q (empty = zero positions).
MassProperties compute_mass_properties(const UrdfModel& model, const Eigen::VectorXd& q = {});

// A rotor frame: a link whose name is rotor_<n> (n a positive integer).
struct RotorFrame {
  int number = 0;                                 // n in rotor_<n>
  int link = -1;                                  // index into model.links
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  // link frame origin in the root frame [m]
  // Unit spin axis in the root frame: the axis of the link's parent joint when that joint is
  // revolute or continuous, otherwise the z axis of the link frame.
  Eigen::Vector3d axis_R = Eigen::Vector3d::UnitZ();
};

// Rotor frames at zero joint positions, sorted by number. Throws ModelError if a number repeats.
std::vector<RotorFrame> find_rotor_frames(const UrdfModel& model);

}  // namespace aerowrench::sim
