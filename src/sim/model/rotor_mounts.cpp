#include "sim/model/rotor_mounts.hpp"

#include <sstream>

#include "sim/actuators/rotor_model.hpp"
#include "sim/model/model_kinematics.hpp"

namespace aerowrench::sim {
namespace {

std::string point(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return out.str();
}

std::string rotor_name(const VehicleConfig& config, std::size_t i) {
  return "rotor " + std::to_string(i + 1) + " ('" + config.rotors[i].link + "')";
}

const char* hub_hint(RotorHub hub) {
  return hub == RotorHub::link_origin
             ? "; if the file puts its propellers in the links' <inertial> origins (as "
               "PyBullet-style files do), set hub: inertial_origin"
             : "";
}

}  // namespace

std::vector<RotorMount> rotor_mounts(const VehicleConfig& config, const UrdfModel& model) {
  const std::string files = config.source_path.string() + " (" + model.source_path.string() + ")";
  const std::vector<Eigen::Isometry3d> X_RL = link_poses_in_root(model);
  std::vector<RotorMount> mounts;
  for (std::size_t i = 0; i < config.rotors.size(); ++i) {
    const RotorParams& rotor = config.rotors[i];
    const int link = model.link_index(rotor.link);
    for (int l = link; model.links[static_cast<std::size_t>(l)].parent_joint >= 0;) {
      const Joint& joint = model.joints[static_cast<std::size_t>(
          model.links[static_cast<std::size_t>(l)].parent_joint)];
      if (joint.moving()) {
        throw VehicleConfigError(files + ": " + rotor_name(config, i) + " is carried by the " +
                                 std::string(to_string(joint.type)) + " joint '" + joint.name +
                                 "': expected rotors rigidly attached to the root link");
      }
      l = joint.parent_link;
    }
    RotorMount mount;
    mount.link = rotor.link;
    const Eigen::Isometry3d& X = X_RL[static_cast<std::size_t>(link)];
    mount.hub_R_m = X * rotor_hub_in_link(model, rotor);
    mount.thrust_axis_R = X.linear().col(2);
    mount.spin_sign = spin_sign(rotor.spin);
    if (mount.hub_R_m.head<2>().norm() < kCoincidentHubs_m) {
      throw VehicleConfigError(files + ": " + rotor_name(config, i) + " has its hub at " +
                               point(mount.hub_R_m) +
                               ", on the vertical axis of the root link: it could give no roll "
                               "or pitch moment" +
                               hub_hint(rotor.hub));
    }
    for (std::size_t j = 0; j < mounts.size(); ++j) {
      if ((mounts[j].hub_R_m - mount.hub_R_m).norm() < kCoincidentHubs_m) {
        throw VehicleConfigError(files + ": " + rotor_name(config, j) + " and " +
                                 rotor_name(config, i) + " have their hubs at the same point " +
                                 point(mount.hub_R_m) + hub_hint(rotor.hub));
      }
    }
    mounts.push_back(mount);
  }
  return mounts;
}

}  // namespace aerowrench::sim
