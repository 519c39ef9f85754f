#pragma once
// summary.json `joints` (docs/log-format.md): each logged servo joint — the log's q_<joint>,
// tau_<joint> and servo_target_<joint> columns — with its URDF type and the units of its
// position and effort, so that a figure can label them.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::experiment {

// [{name, type, position_unit, effort_unit}] in the order of `names`: "rad" and "N m" for
// revolute and continuous joints, "m" and "N" for prismatic ones. Throws sim::ModelError for a
// name that is not a joint of `model`.
nlohmann::json logged_joints_json(const sim::UrdfModel& model,
                                  const std::vector<std::string>& names);

}  // namespace aerowrench::experiment
