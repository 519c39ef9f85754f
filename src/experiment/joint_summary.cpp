#include "experiment/joint_summary.hpp"

namespace aerowrench::experiment {

nlohmann::json logged_joints_json(const sim::UrdfModel& model,
                                  const std::vector<std::string>& names) {
  nlohmann::json joints = nlohmann::json::array();
  for (const std::string& name : names) {
    const sim::Joint& joint = model.joints[static_cast<std::size_t>(model.joint_index(name))];
    const bool prismatic = joint.type == sim::JointType::prismatic;
    joints.push_back({{"name", name},
                      {"type", std::string(sim::to_string(joint.type))},
                      {"position_unit", prismatic ? "m" : "rad"},
                      {"effort_unit", prismatic ? "N" : "N m"}});
  }
  return joints;
}

}  // namespace aerowrench::experiment
