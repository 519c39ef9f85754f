#include "sim/model/model_kinematics.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "sim/model/model_error.hpp"

namespace aerowrench::sim {

Eigen::Isometry3d joint_transform(const Joint& joint, double q) {
  Eigen::Isometry3d X_JC = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::revolute:
    case JointType::continuous:
      X_JC.linear() = Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
      break;
    case JointType::prismatic:
      X_JC.translation() = q * joint.axis_J;
      break;
    case JointType::fixed:
      break;
  }
  return joint.X_PJ * X_JC;
}

std::vector<Eigen::Isometry3d> link_poses_in_root(const UrdfModel& model,
                                                  const Eigen::VectorXd& q) {
  if (q.size() != 0 && q.size() != model.joint_count()) {
    throw ModelError(model.source_path.string() + ": " + std::to_string(q.size()) +
                     " joint positions given, the model has " +
                     std::to_string(model.joint_count()) + " joints");
  }
  std::vector<Eigen::Isometry3d> X_RL(model.links.size(), Eigen::Isometry3d::Identity());
  // Parents precede children (UrdfModel numbering), so one forward pass suffices.
  for (int j = 0; j < model.joint_count(); ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const double q_j = q.size() == 0 ? 0.0 : q[j];
    X_RL[static_cast<std::size_t>(joint.child_link)] =
        X_RL[static_cast<std::size_t>(joint.parent_link)] * joint_transform(joint, q_j);
  }
  return X_RL;
}

MassProperties compute_mass_properties(const UrdfModel& model, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> X_RL = link_poses_in_root(model, q);
  MassProperties result;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // Σ m_i c_i [kg m]
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const auto& inertial = model.links[i].inertial;
    if (!inertial) continue;
    result.total_mass_kg += inertial->mass_kg;
    first_moment += inertial->mass_kg * (X_RL[i] * inertial->X_LI).translation();
  }
  if (result.total_mass_kg <= 0.0) return result;
  result.com_R = first_moment / result.total_mass_kg;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const auto& inertial = model.links[i].inertial;
    if (!inertial) continue;
    const Eigen::Isometry3d X_RI = X_RL[i] * inertial->X_LI;
    const Eigen::Matrix3d R = X_RI.linear();
    const Eigen::Vector3d d = X_RI.translation() - result.com_R;
    // Rotate to R's axes, then shift from the link COM to the whole-body COM (parallel axes).
    result.inertia_about_com_R +=
        R * inertial->I_I * R.transpose() +
        inertial->mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return result;
}

namespace {

// n > 0 when `name` is rotor_<n> with n a decimal positive integer, else 0.
int rotor_number(const std::string& name) {
  constexpr std::string_view prefix = "rotor_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(),
                                        [](unsigned char c) { return std::isdigit(c) != 0; })) {
    return 0;
  }
  return std::stoi(digits);
}

}  // namespace

std::vector<RotorFrame> find_rotor_frames(const UrdfModel& model) {
  const std::vector<Eigen::Isometry3d> X_RL = link_poses_in_root(model);
  std::vector<RotorFrame> rotors;
  for (int i = 0; i < model.link_count(); ++i) {
    const Link& link = model.links[static_cast<std::size_t>(i)];
    const int n = rotor_number(link.name);
    if (n <= 0) continue;
    RotorFrame rotor;
    rotor.number = n;
    rotor.link = i;
    rotor.p_R = X_RL[static_cast<std::size_t>(i)].translation();
    rotor.axis_R = X_RL[static_cast<std::size_t>(i)].linear().col(2);
    if (link.parent_joint >= 0) {
      const Joint& joint = model.joints[static_cast<std::size_t>(link.parent_joint)];
      if (joint.type == JointType::revolute || joint.type == JointType::continuous) {
        // At q = 0 the child frame is the joint frame, so the axis maps with the link rotation.
        rotor.axis_R = X_RL[static_cast<std::size_t>(i)].linear() * joint.axis_J;
      }
    }
    rotors.push_back(rotor);
  }
  std::sort(rotors.begin(), rotors.end(),
            [](const RotorFrame& a, const RotorFrame& b) { return a.number < b.number; });
  for (std::size_t k = 1; k < rotors.size(); ++k) {
    if (rotors[k].number == rotors[k - 1].number) {
      throw ModelError(model.source_path.string() + ": two rotor links numbered " +
                       std::to_string(rotors[k].number));
    }
  }
  return rotors;
}

}  // namespace aerowrench::sim
