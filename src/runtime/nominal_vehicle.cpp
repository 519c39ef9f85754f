#include "runtime/nominal_vehicle.hpp"

#include <algorithm>
#include <stdexcept>

#include "runtime/frame_adapter.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/rotor_mounts.hpp"

namespace aerowrench::runtime {

std::vector<control::RotorGeometry> nominal_rotors(const sim::VehicleConfig& config,
                                                   const sim::UrdfModel& model) {
  const std::vector<sim::RotorMount> mounts = sim::rotor_mounts(config, model);
  std::vector<control::RotorGeometry> rotors;
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    const sim::RotorParams& p = config.rotors[i];
    control::RotorGeometry r;
    r.name = p.link;
    r.position_B_m = body_paper_to_urdf(mounts[i].hub_R_m);  // P is its own inverse
    r.thrust_axis_B = body_paper_to_urdf(mounts[i].thrust_axis_R);
    r.spin_sign = mounts[i].spin_sign;  // a proper rotation keeps ω along the axis
    r.thrust_coeff_Ns2 = p.thrust_coeff_Ns2;
    r.drag_coeff_Nms2 = p.drag_coeff_Nms2;
    r.min_speed_radps = p.min_speed_radps;
    r.max_speed_radps = p.max_speed_radps;
    rotors.push_back(r);
  }
  return rotors;
}

NominalVehicle nominal_vehicle(const sim::UrdfModel& model, const sim::VehicleConfig& config,
                               const Eigen::VectorXd& q, double gravity_mps2) {
  const sim::MassProperties mass = sim::compute_mass_properties(model, q);
  if (!(mass.total_mass_kg > 0.0)) {
    throw std::invalid_argument(
        model.source_path.string() +
        ": the robot has no mass (no link has an <inertial> with mass > 0)");
  }
  NominalVehicle n;
  n.com_R_m = mass.com_R;
  n.params.mass_kg = mass.total_mass_kg;
  const Mat3 P = Vec3(1.0, -1.0, -1.0).asDiagonal();  // frame_adapter.hpp: Σb from the URDF body
  n.params.inertia_body_kgm2 = P * mass.inertia_about_com_R * P;
  n.params.gravity_mps2 = gravity_mps2;

  n.rotors = nominal_rotors(config, model);
  double rho_sum = 0.0, c_sum = 0.0, arm_sum = 0.0;
  for (std::size_t i = 0; i < n.rotors.size(); ++i) {
    const sim::RotorParams& p = config.rotors[i];
    rho_sum += p.thrust_coeff_Ns2;
    c_sum += p.drag_coeff_Nms2;
    arm_sum += n.rotors[i].position_B_m.head<2>().norm();
    n.motor_time_constant_s =
        std::max({n.motor_time_constant_s, p.time_constant_up_s, p.time_constant_down_s});
  }
  const double count = static_cast<double>(n.rotors.size());
  n.params.thrust_coeff_Ns2 = rho_sum / count;
  n.params.drag_coeff_Nms2 = c_sum / count;
  n.params.arm_length_m = arm_sum / count;
  return n;
}

NominalVehicle load_nominal_vehicle(const std::filesystem::path& urdf_path,
                                    const std::filesystem::path& vehicle_path,
                                    const std::vector<std::string>& joint_names,
                                    const std::vector<double>& joint_positions,
                                    double gravity_mps2) {
  const sim::UrdfModel model = sim::parse_urdf_file(urdf_path);
  const sim::VehicleConfig config = sim::load_vehicle_config(vehicle_path);
  sim::check_vehicle_config(config, model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.joint_count());
  for (std::size_t i = 0; i < joint_names.size(); ++i) {
    q[model.joint_index(joint_names[i])] = joint_positions.at(i);
  }
  return nominal_vehicle(model, config, q, gravity_mps2);
}

}  // namespace aerowrench::runtime
