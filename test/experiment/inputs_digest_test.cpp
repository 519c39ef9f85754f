// The inputs hash of summary.json (experiment/inputs_digest.hpp): a one-byte change in any input
// — the scenario, the URDF, the vehicle file, a collision mesh of the URDF, a scene object's mesh
// — or a --set override changes it; the same files copied to another folder hash alike.

#include "experiment/inputs_digest.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kUrdfDir = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf";

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

const std::string kCube =
    "v 0 0 0\nv 0.04 0 0\nv 0 0.04 0\nv 0.04 0.04 0\nv 0 0 0.04\nv 0.04 0 0.04\nv 0 0.04 0.04\n"
    "v 0.04 0.04 0.04\nf 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

// pelican_arm with its left finger's pad as a mesh, and a scenario with a mesh object.
fs::path write_inputs(const fs::path& dir) {
  std::string urdf = test_support::read_text(kUrdfDir / "pelican_arm.urdf");
  const std::string pad = R"(<geometry><box size="0.02 0.003 0.045"/></geometry>)";
  const auto at = urdf.find(pad);
  EXPECT_NE(at, std::string::npos);
  urdf.replace(at, pad.size(), R"(<geometry><mesh filename="../meshes/pad.obj"/></geometry>)");
  write(dir / "urdf" / "pelican_arm.urdf", urdf);
  write(dir / "urdf" / "pelican_arm.yaml", test_support::read_text(kUrdfDir / "pelican_arm.yaml"));
  write(dir / "meshes" / "pad.obj", kCube);
  write(dir / "meshes" / "block.obj", kCube);
  write(dir / "scenario.yaml", R"(name: hashed
robot:
  urdf: urdf/pelican_arm.urdf
  initial_position_m: [0.0, 0.0, 1.0]
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
objects:
  - {name: block, shape: mesh, mesh: meshes/block.obj, density_kg_m3: 2700.0, position_m: [0.5, 0.0, 0.0]}
tasks:
  - {type: hold, name: wait, duration_s: 0.5}
)");
  return dir / "scenario.yaml";
}

std::string digest_of(const fs::path& scenario, const std::vector<std::string>& overrides = {}) {
  return inputs_digest(load_scenario(scenario, overrides)).sha256;
}

TEST(InputsDigest, ListsEveryFileTheRunReads) {
  const fs::path scenario = write_inputs(test_support::fresh_dir("InputsDigest", "list"));
  const InputsDigest d = inputs_digest(load_scenario(scenario, {}));
  ASSERT_EQ(d.files.size(), 4u);
  EXPECT_EQ(d.files[0].role, "urdf");
  EXPECT_EQ(d.files[1].role, "vehicle");
  EXPECT_EQ(d.files[2].role, "collision_mesh finger_left");
  EXPECT_EQ(d.files[3].role, "object_mesh block");
  EXPECT_EQ(d.files[3].path.filename(), "block.obj");
  EXPECT_EQ(d.sha256.size(), 64u);
}

TEST(InputsDigest, AnyByteOfAnyInputChangesIt) {
  const fs::path dir = test_support::fresh_dir("InputsDigest", "bytes");
  const fs::path scenario = write_inputs(dir);
  const std::string original = digest_of(scenario);
  for (const fs::path& file :
       {scenario, dir / "urdf" / "pelican_arm.urdf", dir / "urdf" / "pelican_arm.yaml",
        dir / "meshes" / "pad.obj", dir / "meshes" / "block.obj"}) {
    const std::string text = test_support::read_text(file);
    write(file, text + " ");
    EXPECT_NE(digest_of(scenario), original) << file << " changed by one byte";
    write(file, text);
    EXPECT_EQ(digest_of(scenario), original) << file << " restored";
  }
  EXPECT_NE(digest_of(scenario, {"seed=2"}), original) << "a --set override";
}

TEST(InputsDigest, TheSameFilesElsewhereHashAlike) {
  const fs::path a = write_inputs(test_support::fresh_dir("InputsDigest", "a"));
  const fs::path b = write_inputs(test_support::fresh_dir("InputsDigest", "elsewhere_b"));
  EXPECT_EQ(digest_of(a), digest_of(b));
}

}  // namespace
}  // namespace aerowrench::experiment
