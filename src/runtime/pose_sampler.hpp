#pragma once
// The world poses of every body of a co-simulation's scene at one instant, for the pose log
// (pose_log_writer.hpp) and the replay: every URDF link of the robot (UrdfModel order, merged
// fixed links included: each is a frame on its Bullet body, sim/model/robot.hpp), then every
// scene object (tables and free objects, SceneObjects order). Read-only: sampling changes
// nothing in the simulation.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "runtime/plant.hpp"

namespace aerowrench::runtime {

struct PoseBody {
  enum class Kind { link, object };
  Kind kind = Kind::link;
  std::string name;  // URDF link name or scene object name
  // Its geometry in its own frame: a link's collision geometries (X_LG) or the object's single
  // geometry (identity offset); and a link's <visual> elements (objects have none).
  std::vector<sim::Collision> geometry;
  std::vector<sim::Visual> visuals;
  bool moves = true;  // false: a static object (a table)
};

// "link", "object".
const char* to_string(PoseBody::Kind kind);

class PoseSampler {
 public:
  explicit PoseSampler(Plant& plant);

  const std::vector<PoseBody>& bodies() const { return bodies_; }
  // True when something besides the base moves relative to it or the scene has objects: a
  // moving URDF joint (arm, gripper, pendulum) or any scene object.
  bool has_articulation_or_objects() const;
  // X_W of every body at the current simulation state, in bodies() order.
  void sample(std::vector<Eigen::Isometry3d>& X_W) const;

 private:
  Plant& plant_;
  std::vector<PoseBody> bodies_;
};

}  // namespace aerowrench::runtime
