#pragma once
// The MuJoCo side of bench/engine_bench.cpp: a shipped URDF as MuJoCo 2.2.2 reads it, with its
// collisions, on a ground plane; and free boxes on a ground plane as MJCF.
//
// Robot: the URDF text with a world link and a floating joint to the root
// (test/support/mujoco_urdf.hpp, collisions kept, fixed-joint links fused into their parent as
// the Bullet side merges them), compiled by MuJoCo's URDF importer, written back as MJCF
// (mj_saveLastXML) and compiled again with a plane z = 0 in the world body. MuJoCo's URDF has no
// plane, and a world link's box would be a narrow-phase partner of every geom.
//
// Contact parameters as the Bullet side: sliding friction 0.64 on every geom (Bullet multiplies
// the two sides' 0.8; MuJoCo takes the larger of the two), MuJoCo's defaults otherwise (condim
// 3, pyramidal cones, soft contacts solref 0.02 s, Newton solver, 100 iterations at most,
// tolerance 1e-8, Euler integrator).

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/mujoco_urdf.hpp"

namespace aerowrench::bench {

inline constexpr double kMujocoFriction = 0.64;

inline std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Room for the contacts of a cluttered scene (2.2.2's URDF default is 100).
inline std::string with_ground_and_room(const std::string& mjcf) {
  std::string text = std::regex_replace(mjcf, std::regex(R"(<size[^>]*/>)"),
                                        R"(<size njmax="3000" nconmax="600"/>)");
  const auto world = text.find("<worldbody>");
  if (world == std::string::npos) throw std::runtime_error("MJCF has no <worldbody>");
  const auto at = world + std::string("<worldbody>").size();
  return text.substr(0, at) + "\n<geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>" +
         text.substr(at);
}

inline void set_friction(mjModel& m, double friction) {
  for (int g = 0; g < m.ngeom; ++g) m.geom_friction[3 * g] = friction;
}

inline test::MujocoModel mujoco_robot_on_ground(const std::filesystem::path& urdf_path) {
  const std::string urdf = test::mujoco_urdf_from(read_text_file(urdf_path),
                                                  {.keep_collisions = true, .fuse_static = true});
  test::MujocoModel from_urdf = test::load_mujoco_text(urdf, "robot.urdf");
  const std::filesystem::path saved = std::filesystem::temp_directory_path() /
                                      ("aerowrench_engine_bench_" + urdf_path.stem().string() +
                                       "_" + std::to_string(::getpid()) + ".xml");
  char error[1000] = "";
  if (mj_saveLastXML(saved.c_str(), from_urdf.get(), error, sizeof(error)) == 0) {
    throw std::runtime_error(std::string("MuJoCo cannot write MJCF: ") + error);
  }
  const std::string mjcf = read_text_file(saved);
  std::filesystem::remove(saved);
  test::MujocoModel model = test::load_mujoco_text(with_ground_and_room(mjcf), "robot.xml");
  set_friction(*model, kMujocoFriction);
  return model;
}

// Free cubes of side side_m [m] and mass mass_kg [kg] at the given centres, axis-aligned, on a
// ground plane.
inline test::MujocoModel mujoco_boxes_on_ground(const std::vector<Eigen::Vector3d>& centres_W,
                                                double side_m, double mass_kg) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"boxes\"><option timestep=\"0.001\" gravity=\"0 0 -9.80665\"/>"
      << "<size njmax=\"3000\" nconmax=\"600\"/><worldbody>"
      << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>";
  const double half_m = 0.5 * side_m;
  for (const Eigen::Vector3d& p : centres_W) {
    xml << "<body pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z() << "\"><freejoint/>"
        << "<geom type=\"box\" size=\"" << half_m << ' ' << half_m << ' ' << half_m << "\" mass=\""
        << mass_kg << "\"/></body>";
  }
  xml << "</worldbody></mujoco>";
  test::MujocoModel model = test::load_mujoco_text(xml.str(), "boxes.xml");
  set_friction(*model, kMujocoFriction);
  return model;
}

// Distinct geom pairs among the active contacts: MuJoCo's counterpart of a Bullet manifold.
inline int contact_pairs(const mjData& d) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < d.ncon; ++i) {
    const auto pair = std::minmax(d.contact[i].geom1, d.contact[i].geom2);
    pairs.emplace_back(pair.first, pair.second);
  }
  std::sort(pairs.begin(), pairs.end());
  return static_cast<int>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

}  // namespace aerowrench::bench
