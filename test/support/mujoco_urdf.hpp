#pragma once
// A URDF as MuJoCo 2.2.2's own URDF importer (mj_loadXML) should read it for a floating-base
// robot, for the sim tests (test/sim/mujoco_reference.hpp) and the engine bench
// (bench/engine_bench.cpp). Header-only; it needs MuJoCo, which the layers in src/ do not.
//
// What is added to the text:
// - a <link name="world"/> and a joint of type "floating" from it to the root link (MuJoCo's
//   importer would otherwise weld the root to the world); the floating joint becomes a MuJoCo
//   free joint named "world_to_<root>";
// - a <mujoco><compiler .../></mujoco> element: inertiafromgeom="false" (the URDF <inertial> is
//   used as written), balanceinertia="false" (a bad tensor is an error, not silently fixed),
//   discardvisual="true" and fusestatic as asked (false: fixed-joint links stay separate bodies).
// Every <visual> element is removed, and every <collision> unless the collisions are kept.
// MuJoCo body frames of an imported URDF are the URDF link frames (body pos/quat = joint
// origin, joints at the body origin, the inertial frame in ipos/iquat).

#include <mujoco/mujoco.h>

#include <algorithm>
#include <memory>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>

namespace aerowrench::test {

struct MujocoModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MujocoDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MujocoModel = std::unique_ptr<mjModel, MujocoModelDeleter>;
using MujocoData = std::unique_ptr<mjData, MujocoDataDeleter>;

/// Name of the one link of `urdf_text` that is nobody's child.
inline std::string urdf_root_link(const std::string& urdf_text) {
  std::set<std::string> links;
  std::set<std::string> children;
  const std::regex link_re(R"re(<link\s+name\s*=\s*"([^"]+)")re");
  const std::regex child_re(R"re(<child\s+link\s*=\s*"([^"]+)")re");
  for (std::sregex_iterator it(urdf_text.begin(), urdf_text.end(), link_re), end; it != end; ++it) {
    links.insert((*it)[1]);
  }
  for (std::sregex_iterator it(urdf_text.begin(), urdf_text.end(), child_re), end; it != end;
       ++it) {
    children.insert((*it)[1]);
  }
  std::string root;
  for (const auto& link : links) {
    if (children.count(link) == 0) {
      if (!root.empty()) {
        throw std::runtime_error("URDF has two root links: " + root + " and " + link);
      }
      root = link;
    }
  }
  if (root.empty()) {
    throw std::runtime_error("URDF has no root link");
  }
  return root;
}

struct MujocoUrdfOptions {
  bool keep_collisions = false;  // false: every <collision> removed (dynamics only)
  bool fuse_static = false;      // true: fixed-joint links are merged into their parent body
};

/// The URDF text MuJoCo should load for a floating base (see the file comment).
inline std::string mujoco_urdf_from(const std::string& urdf_text,
                                    const MujocoUrdfOptions& options = {}) {
  const std::string root = urdf_root_link(urdf_text);
  std::string text = std::regex_replace(urdf_text, std::regex(R"(<visual[\s\S]*?</visual>)"), "");
  if (!options.keep_collisions) {
    text = std::regex_replace(text, std::regex(R"(<collision[\s\S]*?</collision>)"), "");
  }
  const auto robot_begin = text.find("<robot");
  if (robot_begin == std::string::npos) {
    throw std::runtime_error("URDF text has no <robot> element");
  }
  const auto robot_end = text.find('>', robot_begin) + 1;
  const std::string fuse = options.fuse_static ? "true" : "false";
  const std::string extra = "\n<mujoco><compiler angle=\"radian\" fusestatic=\"" + fuse +
                            "\" inertiafromgeom=\"false\""
                            " balanceinertia=\"false\" discardvisual=\"true\"/></mujoco>\n"
                            "<link name=\"world\"/>\n"
                            "<joint name=\"world_to_" +
                            root + "\" type=\"floating\"><parent link=\"world\"/><child link=\"" +
                            root + "\"/></joint>\n";
  return text.substr(0, robot_end) + extra + text.substr(robot_end);
}

/// Compiles MuJoCo XML (URDF or MJCF) given as text, through a virtual file named `file_name`
/// (its extension tells MuJoCo the format). Throws std::runtime_error with MuJoCo's message.
inline MujocoModel load_mujoco_text(const std::string& text, const char* file_name) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), file_name, static_cast<int>(text.size())) != 0) {
    throw std::runtime_error(std::string("MuJoCo VFS: cannot create ") + file_name);
  }
  const int index = mj_findFileVFS(vfs.get(), file_name);
  std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1000] = "";
  MujocoModel model(mj_loadXML(file_name, vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!model) {
    throw std::runtime_error(std::string("MuJoCo cannot load ") + file_name + ": " + error);
  }
  return model;
}

}  // namespace aerowrench::test
