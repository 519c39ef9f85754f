// `aerowrench replay` through the real CLI: a run of
// experiments/manipulation/objects/pick_mesh.yaml (the arm, tables, a mesh object) gives a
// folder with the page, three.js and data.js holding every logged frame and the meshes as
// vertex arrays, the links' <visual> meshes in their URDF colours; `--beside` puts a second run
// in the data with the beside layout; a run directory without poses.bin is bad input (exit 2,
// naming the file), and so are --ghost and --beside together.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_command.hpp"
#include "support/temp_files.hpp"

namespace {

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);

using aerowrench::test_support::exit_code_of;
using aerowrench::test_support::quoted;

TEST(ReplayCommand, WritesASelfContainedFolder) {
  const auto dir = aerowrench::test_support::fresh_dir("replay_command", "folder");
  std::string out;
  ASSERT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " run " +
                             quoted(kSource / "experiments/manipulation/objects/pick_mesh.yaml") +
                             " --set duration_s=0.5 --out " + quoted(dir / "run"),
                         out),
            0)
      << out;
  out.clear();
  ASSERT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " replay " + quoted(dir / "run") + " --out " +
                             quoted(dir / "page"),
                         out),
            0)
      << out;
  for (const char* file :
       {"index.html", "replay.js", "replay.css", "three.min.js", "OrbitControls.js", "data.js"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "page" / file)) << file;
  }
  const std::string text = aerowrench::test_support::read_text(dir / "page" / "data.js");
  const std::size_t begin = text.find('{'), end = text.rfind('}');
  ASSERT_NE(begin, std::string::npos);
  const nlohmann::json data = nlohmann::json::parse(text.substr(begin, end - begin + 1));
  const nlohmann::json& run = data.at("runs").at(0);
  EXPECT_EQ(run.at("frame_count").get<int>(), 51);  // t = 0, 0.01, …, 0.5 s
  // The base64 of 51 frames of floats_per_frame float32.
  const std::size_t bytes = 51 * 4 * run.at("header").at("floats_per_frame").get<std::size_t>();
  EXPECT_EQ(run.at("poses_base64").get<std::string>().size(), (bytes + 2) / 3 * 4);
  EXPECT_EQ(run.at("log").at("t").size(), 50u);  // log.csv's rows
  EXPECT_EQ(run.at("log").at("f_hat").size(), 150u);
  ASSERT_FALSE(data.at("meshes").empty());  // the object's OBJ, the links' STLs
  EXPECT_EQ(data.at("layout"), "ghost");
  // pelican_arm.urdf: base_link's visual is meshes/pelican_frame.stl in material "carbon"
  // (0.15 0.15 0.17 1, defined once at the top of the file), its collision geometry 7 shapes.
  const nlohmann::json& base = run.at("header").at("bodies").at(0);
  ASSERT_EQ(base.at("name"), "base_link");
  EXPECT_EQ(base.at("geometry").size(), 7u);
  ASSERT_EQ(base.at("visual").size(), 1u);
  const nlohmann::json& visual = base.at("visual").at(0);
  EXPECT_EQ(visual.at("type"), "mesh");
  EXPECT_EQ(data.at("meshes").at(visual.at("mesh").get<std::string>()).at("file"),
            "pelican_frame.stl");
  EXPECT_NEAR(visual.at("rgba").at(0).get<double>(), 0.15, 1e-6);
  EXPECT_NEAR(visual.at("rgba").at(2).get<double>(), 0.17, 1e-6);
  EXPECT_NEAR(visual.at("rgba").at(3).get<double>(), 1.0, 1e-6);
  // A scene object has no visual of its own.
  const nlohmann::json& last = run.at("header").at("bodies").back();
  EXPECT_EQ(last.at("kind"), "object");
  EXPECT_TRUE(last.at("visual").empty());

  out.clear();
  ASSERT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " replay " + quoted(dir / "run") +
                             " --beside " + quoted(dir / "run") + " --out " + quoted(dir / "two"),
                         out),
            0)
      << out;
  const std::string two = aerowrench::test_support::read_text(dir / "two" / "data.js");
  const nlohmann::json both =
      nlohmann::json::parse(two.substr(two.find('{'), two.rfind('}') - two.find('{') + 1));
  EXPECT_EQ(both.at("layout"), "beside");
  EXPECT_EQ(both.at("runs").size(), 2u);
  out.clear();
  EXPECT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " replay " + quoted(dir / "run") +
                             " --ghost " + quoted(dir / "run") + " --beside " + quoted(dir / "run"),
                         out),
            2);
  EXPECT_NE(out.find("excludes"), std::string::npos) << out;
  for (const auto& [id, mesh] : data.at("meshes").items()) {
    EXPECT_EQ(mesh.at("vertices_m").size() % 3, 0u) << id;
    EXPECT_EQ(mesh.at("indices").size() % 3, 0u) << id;
    EXPECT_GT(mesh.at("indices").size(), 0u) << id;
  }
}

TEST(ReplayCommand, ARunWithoutPosesIsBadInput) {
  const auto dir = aerowrench::test_support::fresh_dir("replay_command", "no_poses");
  std::string out;
  EXPECT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " replay " + quoted(dir), out), 2);
  EXPECT_NE(out.find((dir / "poses.bin").string()), std::string::npos) << out;
  EXPECT_NE(out.find("log.poses: on"), std::string::npos) << out;
}

}  // namespace
