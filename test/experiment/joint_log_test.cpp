// The servo joints in a run's outputs (docs/log-format.md): summary.json `joints` gives each
// logged joint's URDF type and units (a revolute, a continuous and a prismatic joint of a URDF
// written here), and log.csv's servo_target_<joint> the target it tracks — checked on arm_swing
// (pelican_arm_pendulum, three revolute arm servos): the shoulder's target swings through its
// range while the joint follows it with the servo's lag, and in the settle hold each joint sits
// at its target.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "experiment/joint_summary.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "sim/model/model_error.hpp"
#include "support/log_columns.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

TEST(JointLog, UnitsFollowTheJointType) {
  const std::string inertial =
      "<inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" "
      "iyz=\"0\" izz=\"1e-4\"/></inertial>";
  const auto link = [&](const char* name) {
    return "<link name=\"" + std::string(name) + "\">" + inertial + "</link>";
  };
  const auto joint = [](const char* name, const char* type, const char* parent, const char* child) {
    return "<joint name=\"" + std::string(name) + "\" type=\"" + type + "\"><parent link=\"" +
           parent + "\"/><child link=\"" + child +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
           "velocity=\"1\"/></joint>";
  };
  const sim::UrdfModel model = sim::parse_urdf_string(
      "<robot name=\"r\">" + link("base") + link("a") + link("b") + link("c") +
          joint("slide", "prismatic", "base", "a") + joint("turn", "continuous", "a", "b") +
          joint("bend", "revolute", "b", "c") + "</robot>",
      "joints.urdf");
  const nlohmann::json joints = logged_joints_json(model, {"bend", "slide", "turn"});
  ASSERT_EQ(joints.size(), 3u);
  EXPECT_EQ(joints[0], nlohmann::json({{"name", "bend"},
                                       {"type", "revolute"},
                                       {"position_unit", "rad"},
                                       {"effort_unit", "N m"}}));
  EXPECT_EQ(joints[1], nlohmann::json({{"name", "slide"},
                                       {"type", "prismatic"},
                                       {"position_unit", "m"},
                                       {"effort_unit", "N"}}));
  EXPECT_EQ(joints[2].at("type"), "continuous");
  EXPECT_EQ(joints[2].at("position_unit"), "rad");
  EXPECT_THROW(logged_joints_json(model, {"elbow"}), sim::ModelError);
}

TEST(JointLog, SummaryNamesTheServosAndTheLogHasTheirTargets) {
  const auto dir = test_support::fresh_dir("joint_log", "arm_swing");
  RunOptions options;
  options.out_dir = dir;
  run_scenario(load_scenario(std::filesystem::path(AEROWRENCH_SOURCE_DIR) /
                                 "experiments/manipulation/arm_swing.yaml",
                             {"duration_s=9"}),
               options);
  const nlohmann::json summary =
      nlohmann::json::parse(test_support::read_text(dir / "summary.json"));
  const nlohmann::json& joints = summary.at("joints");
  ASSERT_EQ(joints.size(), 3u) << joints.dump();
  const char* const names[] = {"arm_joint_1", "arm_joint_2", "arm_joint_3"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(joints[i].at("name"), names[i]);
    EXPECT_EQ(joints[i].at("type"), "revolute");
    EXPECT_EQ(joints[i].at("position_unit"), "rad");
  }

  auto columns = test_support::read_log_columns(dir / "log.csv");
  for (const char* name : names) {
    ASSERT_TRUE(columns.count("servo_target_" + std::string(name))) << name;
  }
  const std::vector<double>& t = columns.at("t_s");
  const std::vector<double>& q = columns.at("q_arm_joint_2");
  const std::vector<double>& target = columns.at("servo_target_arm_joint_2");
  // The reaches swing the shoulder's target through more than 1 rad.
  const auto [lo, hi] = std::minmax_element(target.begin(), target.end());
  EXPECT_GT(*hi - *lo, 1.0);
  // The joint follows: where the target's swing is largest the joint gets within 0.1 rad of
  // it, and it lags — the largest |target − q| is over 0.05 rad while the target moves (0.11).
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(target[k] - q[k]));
  EXPECT_GT(worst, 0.05);
  const std::size_t at_hi = static_cast<std::size_t>(hi - target.begin());
  double closest = 1e9;
  for (std::size_t k = at_hi; k < std::min(t.size(), at_hi + 150); ++k) {
    closest = std::min(closest, std::abs(target[k] - q[k]));
  }
  EXPECT_LT(closest, 0.1);
  // The settle hold (tasks[1]): every joint at its target, its last half second.
  const nlohmann::json& settle = summary.at("tasks").at(1);
  ASSERT_EQ(settle.at("name"), "settle");
  const double end_s = settle.at("end_s").get<double>();
  for (const char* name : names) {
    const std::vector<double>& qj = columns.at("q_" + std::string(name));
    const std::vector<double>& tj = columns.at("servo_target_" + std::string(name));
    const double tolerance = 0.02;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < end_s - 0.5 || t[k] > end_s) continue;
      EXPECT_NEAR(qj[k], tj[k], tolerance) << name << " at t = " << t[k];
    }
  }
}

}  // namespace
}  // namespace aerowrench::experiment
