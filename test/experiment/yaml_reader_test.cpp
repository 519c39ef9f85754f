#include "experiment/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace aerowrench::experiment {
namespace {

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsValuesAndKeepsDefaultsForAbsentKeys) {
  YamlReader reader(YAML::Load("mass_kg: 1.5\nname: pelican\ngains: [1, 2, 3]\nflag: true\n"),
                    "s.yaml");
  double mass = 0.0, absent = 7.0;
  std::string name;
  Eigen::Vector3d gains;
  bool flag = false;
  reader.read("mass_kg", mass);
  reader.read("absent", absent);
  reader.require("name", name);
  reader.read("gains", gains);
  reader.read("flag", flag);
  reader.finish();
  EXPECT_EQ(mass, 1.5);
  EXPECT_EQ(absent, 7.0);
  EXPECT_EQ(name, "pelican");
  EXPECT_EQ(gains, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(flag);
}

TEST(YamlReader, UnknownKeyNamesFileLineAndSuggestsTheNearestKey) {
  YamlReader root(YAML::Load("controller:\n  positon: 3\n"), "case.yaml");
  YamlReader controller = root.child("controller");
  double position = 0.0;
  controller.read("position", position);
  const std::string message = error_of([&] { controller.finish(); });
  EXPECT_NE(message.find("case.yaml:2:3"), std::string::npos) << message;
  EXPECT_NE(message.find("'controller.positon'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'position'"), std::string::npos) << message;
}

TEST(YamlReader, WrongTypeNamesKeyAndValue) {
  YamlReader reader(YAML::Load("duration_s: fast\n"), "a.yaml");
  double duration = 0.0;
  const std::string message = error_of([&] { reader.read("duration_s", duration); });
  EXPECT_NE(message.find("a.yaml:1:13"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a number, found 'fast'"), std::string::npos) << message;
}

TEST(YamlReader, RejectsNanAndWrongVectorLength) {
  YamlReader reader(YAML::Load("x: .nan\nv: [1, 2]\n"), "a.yaml");
  double x = 0.0;
  Eigen::Vector3d v;
  EXPECT_NE(error_of([&] { reader.read("x", x); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] { reader.read("v", v); }).find("expected 3 numbers, found 2"),
            std::string::npos);
}

TEST(YamlReader, MissingRequiredKeyIsAnError) {
  YamlReader reader(YAML::Load("a: 1\n"), "a.yaml");
  std::string robot;
  EXPECT_NE(error_of([&] { reader.require("robot", robot); }).find("'robot' is required"),
            std::string::npos);
}

TEST(ApplyOverride, SetsNestedValuesCreatingMappings) {
  YAML::Node root = YAML::Load("estimator:\n  omega_n: 7\n");
  apply_override(root, "estimator.omega_n=15");
  apply_override(root, "controller.position.stiffness=[1, 2, 3]");
  EXPECT_EQ(root["estimator"]["omega_n"].as<double>(), 15.0);
  EXPECT_EQ(root["controller"]["position"]["stiffness"][2].as<double>(), 3.0);
  EXPECT_THROW(apply_override(root, "no_equals_sign"), ScenarioError);
  EXPECT_THROW(apply_override(root, "estimator.omega_n.deeper=1"), ScenarioError);
}

TEST(ApplyOverride, AddressesListElementsByIndex) {
  YAML::Node root = YAML::Load("disturbances: [{type: fan, exit_speed_mps: 5.2}, {type: drag}]");
  apply_override(root, "disturbances[0].exit_speed_mps=3.5");
  apply_override(root, "disturbances[1]={type: wind}");
  EXPECT_EQ(root["disturbances"][0]["exit_speed_mps"].as<double>(), 3.5);
  EXPECT_EQ(root["disturbances"][0]["type"].as<std::string>(), "fan");
  EXPECT_EQ(root["disturbances"][1]["type"].as<std::string>(), "wind");
  EXPECT_EQ(root["disturbances"].size(), 2u);
  EXPECT_THROW(apply_override(root, "disturbances[2].exit_speed_mps=1"), ScenarioError);
  EXPECT_THROW(apply_override(root, "disturbances[x].exit_speed_mps=1"), ScenarioError);
  EXPECT_THROW(apply_override(root, "nothing[0].a=1"), ScenarioError);
}

TEST(RejectKeyProblems, NamesBothLinesOfADuplicateKeyAtAnyDepth) {
  EXPECT_EQ(error_of([] { reject_key_problems(YAML::Load("a: 1\nb: 2\na: 3\n"), "s.yaml"); }),
            "s.yaml:3:1: key 'a': duplicate key: first given at line 1, again at line 3: give "
            "each key once");
  const std::string nested = error_of([] {
    reject_key_problems(YAML::Load("list:\n  - {x: 1}\n  - {y: 1,\n     y: 2}\n"), "s.yaml");
  });
  EXPECT_NE(nested.find("s.yaml:4:6: key 'list[1].y': duplicate key: first given at line 3"),
            std::string::npos)
      << nested;
  EXPECT_EQ(error_of([] { reject_key_problems(YAML::Load("a: {b: 1}\nc: [1, 2]\n"), "s.yaml"); }),
            "");
}

TEST(RejectKeyProblems, RefusesKeysThatAreNotNames) {
  const std::string list_key =
      error_of([] { reject_key_problems(YAML::Load("robot:\n  ? [a, b]\n  : 1\n"), "s.yaml"); });
  EXPECT_NE(list_key.find("s.yaml:2:5: key 'robot': a mapping key is a list: expected a name"),
            std::string::npos)
      << list_key;
  YAML::Node root = YAML::Load("estimator: {}\n");
  EXPECT_NE(error_of([&] {
              apply_override(root, "estimator={? {a: 1} : 2}");
            }).find("a mapping key is a mapping"),
            std::string::npos);
}

TEST(RejectKeyProblems, WalksEachAliasedNodeOnce) {
  // Nine levels of ten aliases each: 10^9 paths, but ten nodes.
  std::string text = "l0: &l0 [1, 2]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string previous = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += (j ? ", " : "") + previous;
    text += "]\n";
  }
  EXPECT_EQ(error_of([&] { reject_key_problems(YAML::Load(text), "s.yaml"); }), "");
}

TEST(MissingFileReason, SaysWhyAPathIsNoFile) {
  EXPECT_EQ(missing_file_reason(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "README.md"), "");
  EXPECT_EQ(missing_file_reason(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "no_such_file"),
            "does not exist");
  EXPECT_EQ(missing_file_reason(AEROWRENCH_SOURCE_DIR), "is not a regular file");
  EXPECT_EQ(missing_file_reason(std::string(300, 'a') + ".yaml"),
            "cannot be read: File name too long");
}

TEST(NearestKey, FindsCloseKeysOnly) {
  EXPECT_EQ(nearest_key("durtion_s", {"duration_s", "seed"}), "duration_s");
  EXPECT_EQ(nearest_key("zzzzzz", {"duration_s", "seed"}), "");
}

}  // namespace
}  // namespace aerowrench::experiment
