#pragma once
// The vehicle as the controller knows it when a scenario does not say otherwise: the robot
// itself, read from its URDF at the initial joint positions and from its vehicle file.
//   - mass, centre of mass and inertia about it: all links (sim::compute_mass_properties), the
//     inertia turned into the paper body frame Σb (x forward, y right, z down);
//   - the rotors: hub, thrust axis and spin (sim::rotor_mounts), turned into Σb about the root
//     link's origin (the point the controller flies), with the vehicle file's ρ_u, c and speed
//     limits;
//   - the slowest motor time constant of the rotors (the gain check's τ_m).
// The scenario's `nominal` block overrides single values (experiment/scenario.hpp).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "control/rotor_allocation.hpp"
#include "control/vehicle_params.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::runtime {

struct NominalVehicle {
  // mass_kg, inertia_body_kgm2 (Σb, about the centre of mass), gravity_mps2; thrust_coeff_Ns2,
  // drag_coeff_Nms2: the rotors' means; arm_length_m: the hubs' mean distance from the root's
  // vertical axis (what the paper's l is for a "+" vehicle).
  control::VehicleParams params;
  Eigen::Vector3d com_R_m = Eigen::Vector3d::Zero();  // centre of mass in the URDF root frame [m]
  std::vector<control::RotorGeometry> rotors;         // Σb, in the vehicle file's order
  double motor_time_constant_s = 0.0;                 // max of T_up, T_down over the rotors [s]
};

// The rotors of `config` on `model` as the controller knows them: hub, axis and spin from
// sim::rotor_mounts turned into Σb, ρ_u, c and speed limits from the vehicle file. Throws
// sim::VehicleConfigError (sim/model/rotor_mounts.hpp).
std::vector<control::RotorGeometry> nominal_rotors(const sim::VehicleConfig& config,
                                                   const sim::UrdfModel& model);

// q: one entry per URDF joint (empty: zero positions). Throws sim::VehicleConfigError (rotor
// layout, sim/model/rotor_mounts.hpp) or std::invalid_argument (a robot without mass).
NominalVehicle nominal_vehicle(const sim::UrdfModel& model, const sim::VehicleConfig& config,
                               const Eigen::VectorXd& q, double gravity_mps2);

// The same from the files, with the named joints at the given positions (others at zero).
NominalVehicle load_nominal_vehicle(const std::filesystem::path& urdf_path,
                                    const std::filesystem::path& vehicle_path,
                                    const std::vector<std::string>& joint_names,
                                    const std::vector<double>& joint_positions,
                                    double gravity_mps2);

}  // namespace aerowrench::runtime
