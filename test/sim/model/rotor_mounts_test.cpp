// Rotor mounts read from the URDF and the vehicle file: the shipped Pelican's "+" layout, the hub
// taken from the link's <inertial> origin, and the layouts that are refused at load.

#include "sim/model/rotor_mounts.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {
namespace {

const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

// A body and four massless propeller links on fixed joints, PyBullet-style: the joints have no
// origin and each prop's position is in its <inertial> origin (an X layout at 45°, arm 0.04 m).
UrdfModel props_in_inertial_origins() {
  std::string xml = R"(<robot name="x_quad">
  <link name="base_link"><inertial><mass value="0.03"/>
    <inertia ixx="1.4e-5" ixy="0" ixz="0" iyy="1.4e-5" iyz="0" izz="2.2e-5"/></inertial></link>)";
  const char* xy[4] = {"0.0283 -0.0283", "-0.0283 -0.0283", "-0.0283 0.0283", "0.0283 0.0283"};
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i);
    xml += "<link name=\"prop" + n + "\"><inertial><origin xyz=\"" + xy[i] +
           " 0.01\"/><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" "
           "iyz=\"0\" izz=\"0\"/></inertial></link><joint name=\"prop" +
           n + "_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"prop" + n +
           "\"/></joint>";
  }
  return parse_urdf_string(xml + "</robot>", kUrdfDir / "x_quad.urdf");
}

VehicleConfig props(const std::string& hub) {
  return parse_vehicle_config("rotor_defaults: {hub: " + hub +
                                  "}\nrotors:\n  - {link: prop0, spin: cw}\n"
                                  "  - {link: prop1, spin: ccw}\n  - {link: prop2, spin: cw}\n"
                                  "  - {link: prop3, spin: ccw}\n",
                              kUrdfDir / "x_quad.yaml");
}

std::string rejection(const VehicleConfig& config, const UrdfModel& model) {
  try {
    rotor_mounts(config, model);
  } catch (const VehicleConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RotorMounts, PelicanIsAPlusLayoutAtTheArmLength) {
  const VehicleConfig config = load_vehicle_config(kUrdfDir / "pelican.yaml");
  const std::vector<RotorMount> mounts = rotor_mounts(config, parse_urdf_file(config.model_path));
  ASSERT_EQ(mounts.size(), 4u);
  // Rotor 1 back, 2 left, 3 front, 4 right at l = 0.21 m (paper, Section 7.1), spins ccw, cw, ...
  const Eigen::Vector3d xy[4] = {{-0.21, 0, 0}, {0, 0.21, 0}, {0.21, 0, 0}, {0, -0.21, 0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((mounts[i].hub_R_m.head<2>() - xy[i].head<2>()).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR((mounts[i].thrust_axis_R - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_EQ(mounts[i].spin_sign, i % 2 == 0 ? 1.0 : -1.0);
  }
}

TEST(RotorMounts, HubFromTheInertialOriginOfAMasslessPropLink) {
  const UrdfModel model = props_in_inertial_origins();
  const std::vector<RotorMount> mounts = rotor_mounts(props("inertial_origin"), model);
  ASSERT_EQ(mounts.size(), 4u);
  EXPECT_NEAR((mounts[2].hub_R_m - Eigen::Vector3d(-0.0283, 0.0283, 0.01)).norm(), 0.0, 1e-12);
  EXPECT_EQ(mounts[1].spin_sign, 1.0);
}

TEST(RotorMounts, RefusesHubsOnTheAxisOrCoincidentWithTheHint) {
  const UrdfModel model = props_in_inertial_origins();
  const std::string message = rejection(props("link_origin"), model);
  EXPECT_NE(message.find("rotor 1 ('prop0') has its hub at (0, 0, 0) m, on the vertical axis"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("set hub: inertial_origin"), std::string::npos) << message;
  VehicleConfig twice = props("inertial_origin");
  twice.rotors[3].link = "prop1";
  EXPECT_NE(rejection(twice, model)
                .find("rotor 2 ('prop1') and rotor 4 ('prop1') have their "
                      "hubs at the same point"),
            std::string::npos);
}

TEST(RotorMounts, RefusesARotorOnAMovingJoint) {
  VehicleConfig config = load_vehicle_config(kUrdfDir / "pelican_arm.yaml");
  config.rotors[0].link = "arm_link_2";
  const std::string message = rejection(config, parse_urdf_file(config.model_path));
  EXPECT_NE(message.find("rotor 1 ('arm_link_2') is carried by the revolute joint"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace aerowrench::sim
