#pragma once
// Where the rotors of a vehicle sit and point, read from its URDF and vehicle file: the input of
// the controller's allocation (control/rotor_allocation.hpp) and of the load-time layout checks.
//
// Per rotor, in the root link frame R of the URDF (x forward, y left, z up): the hub (the thrust
// point: the rotor link's origin or its <inertial> origin, RotorParams::hub), the unit thrust
// axis (+z of the rotor link) and the spin sign (+1 when the propeller turns counter-clockwise
// seen from the tip of the thrust axis, i.e. its angular velocity points along the axis).
//
// Refused with a VehicleConfigError naming the vehicle file, the URDF and the rotors:
//  - a rotor link carried by a moving joint (rotors must be rigidly attached to the root);
//  - two hubs closer than kCoincidentHubs_m (typically every hub at the root's origin: a file
//    that puts its propellers in the links' <inertial> origins read with hub: link_origin);
//  - a hub closer than kCoincidentHubs_m to the vertical axis through the root's origin: it
//    gives no roll or pitch moment, and in a multirotor that means the hub was read wrongly.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::sim {

inline constexpr double kCoincidentHubs_m = 1e-3;

struct RotorMount {
  std::string link;
  Eigen::Vector3d hub_R_m = Eigen::Vector3d::Zero();         // [m]
  Eigen::Vector3d thrust_axis_R = Eigen::Vector3d::UnitZ();  // unit
  double spin_sign = 1.0;                                    // +1 ccw about the thrust axis
};

// The mounts of config.rotors on `model` (check_vehicle_config() passed), in rotor order.
std::vector<RotorMount> rotor_mounts(const VehicleConfig& config, const UrdfModel& model);

}  // namespace aerowrench::sim
