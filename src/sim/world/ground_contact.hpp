#pragma once
// Queries between a robot and the world's ground plane z = 0: contacts (from the contact
// manifolds Bullet kept after the last step) and links placed below it.

#include <optional>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {

// The links of `robot` that touch the ground (a contact point at distance <= tolerance_m [m]),
// in link order; empty without a ground plane.
std::vector<int> links_touching_ground(World& world, const Robot& robot, double tolerance_m = 1e-3);

struct LinkBelowGround {
  int link = -1;       // index into the robot's model links
  double depth_m = 0;  // how far its collision geometry's bounding box reaches below z = 0 [m]
};

// The first link (in link order) whose collision geometry's world bounding box reaches more than
// depth_m [m] below z = 0, or nothing; nothing as well without a ground plane.
std::optional<LinkBelowGround> first_link_below_ground(World& world, const Robot& robot,
                                                       double depth_m);

}  // namespace aerowrench::sim
