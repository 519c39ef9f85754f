// `aerowrench inspect FILE.urdf [--vehicle FILE.yaml] [--json] [--nominal]`: what the simulator
// makes of a robot description.
//
// Reads and checks every collision mesh as the simulation would, then prints the links (mass,
// centre of mass, and the inertial origin of massless links that declare one), the joints (type,
// parent, child, axis, limits, damping, friction), the total mass, the whole-body centre of mass
// and the inertia about it in the root link frame R at zero joint positions, and the rotor
// frames. Rotors come from the vehicle YAML beside the URDF (same stem, e.g. urdf/pelican.yaml
// for urdf/pelican.urdf) when there is one — it is then checked against the URDF — otherwise
// from the links named rotor_<n>. With a vehicle file the rotor layout is checked as a run would
// check it (sim/model/rotor_mounts.hpp, control::check_rotor_layout at the robot's weight) and the
// hover speeds and thrust-to-weight ratio are printed.
// --json prints one JSON object instead (keys total_mass_kg, com_m, inertia_about_com_kgm2,
// links, joints, rotors, rotor_source, and with a vehicle file nominal and hover).
// --nominal prints only a ready `nominal:` block for a scenario: the robot itself
// (runtime/nominal_vehicle.hpp), what the controller knows when a scenario has no such block.
// A URDF, mesh or vehicle file that cannot be simulated: its message on stderr, exit code 2.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "control/rotor_allocation.hpp"
#include "runtime/nominal_vehicle.hpp"
#include "sim/model/collision_shapes.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/rotor_mounts.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::cli {
namespace {

using nlohmann::json;

struct InspectOptions {
  std::filesystem::path urdf_path;
  std::filesystem::path vehicle_path;  // empty: the URDF's path with .yaml, if it exists
  bool json_output = false;
  bool nominal_only = false;
};

// The vehicle as a controller would know it, and its hover.
struct VehicleReport {
  runtime::NominalVehicle nominal;
  std::vector<double> hover_speeds_radps;  // the allocation's at the robot's weight
  double thrust_to_weight = 0.0;           // all rotors at max speed / weight
};

// One rotor as inspect reports it: where it is, which way it pushes and spins.
struct RotorReport {
  std::string link;
  std::string spin;                                   // "ccw", "cw", or "" when unknown
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();      // hub in the root frame [m]
  Eigen::Vector3d axis_R = Eigen::Vector3d::UnitZ();  // thrust direction (+z of the link)
};

struct Report {
  sim::UrdfModel model;
  sim::MassProperties mass;
  std::vector<RotorReport> rotors;
  std::filesystem::path rotor_source;    // the vehicle YAML, or empty (rotor_<n> links)
  std::optional<VehicleReport> vehicle;  // with a vehicle YAML
};

VehicleReport vehicle_report(const sim::UrdfModel& model, const sim::VehicleConfig& config) {
  VehicleReport v;
  v.nominal = runtime::nominal_vehicle(model, config, {}, control::VehicleParams{}.gravity_mps2);
  const double weight_N = v.nominal.params.mass_kg * v.nominal.params.gravity_mps2;
  control::check_rotor_layout(v.nominal.rotors, weight_N);
  const control::RotorAllocation allocation(v.nominal.rotors);
  const control::RotorVector hover =
      allocation.mix(weight_N, Eigen::Vector3d::Zero()).rotor_speeds_radps;
  v.hover_speeds_radps.assign(hover.data(), hover.data() + hover.size());
  control::RotorVector full(allocation.rotor_count());
  for (int i = 0; i < allocation.rotor_count(); ++i) full[i] = v.nominal.rotors[i].max_speed_radps;
  v.thrust_to_weight = allocation.wrench_from_speeds(full)[0] / weight_N;
  return v;
}

Report build_report(const InspectOptions& options) {
  Report report;
  report.model = sim::parse_urdf_file(options.urdf_path);
  sim::check_collision_meshes(report.model);  // as the simulation will read them
  report.mass = sim::compute_mass_properties(report.model);
  std::filesystem::path yaml_path = options.vehicle_path;
  if (yaml_path.empty()) {
    yaml_path = options.urdf_path;
    yaml_path.replace_extension(".yaml");
  }
  if (!options.vehicle_path.empty() || std::filesystem::is_regular_file(yaml_path)) {
    const sim::VehicleConfig config = sim::load_vehicle_config(yaml_path);
    sim::check_vehicle_config(config, report.model);
    report.vehicle = vehicle_report(report.model, config);
    report.rotor_source = yaml_path;
    const std::vector<sim::RotorMount> mounts = sim::rotor_mounts(config, report.model);
    for (std::size_t i = 0; i < mounts.size(); ++i) {
      report.rotors.push_back({mounts[i].link, std::string(sim::to_string(config.rotors[i].spin)),
                               mounts[i].hub_R_m, mounts[i].thrust_axis_R});
    }
  } else {
    for (const sim::RotorFrame& frame : sim::find_rotor_frames(report.model)) {
      report.rotors.push_back({report.model.links[static_cast<std::size_t>(frame.link)].name, "",
                               frame.p_R, frame.axis_R});
    }
  }
  return report;
}

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json matrix_json(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(json::array({m(i, 0), m(i, 1), m(i, 2)}));
  return rows;
}

json report_json(const Report& r) {
  const sim::UrdfModel& model = r.model;
  json links = json::array();
  for (const sim::Link& link : model.links) {
    json entry{{"name", link.name}, {"collision_count", link.collisions.size()}};
    if (link.parent_joint >= 0) {
      entry["parent_joint"] = model.joints[static_cast<std::size_t>(link.parent_joint)].name;
    } else {
      entry["parent_joint"] = nullptr;
    }
    if (link.inertial) {
      entry["mass_kg"] = link.inertial->mass_kg;
      entry["com_in_link_m"] = vector_json(link.inertial->X_LI.translation());
    } else {
      entry["mass_kg"] = 0.0;
      entry["com_in_link_m"] = nullptr;
    }
    entry["inertial_origin_in_link_m"] =
        link.inertial_origin_L ? vector_json(link.inertial_origin_L->translation()) : json(nullptr);
    links.push_back(entry);
  }
  json joints = json::array();
  for (const sim::Joint& joint : model.joints) {
    json entry{{"name", joint.name},
               {"type", std::string(sim::to_string(joint.type))},
               {"parent", model.links[static_cast<std::size_t>(joint.parent_link)].name},
               {"child", model.links[static_cast<std::size_t>(joint.child_link)].name},
               {"origin_xyz_m", vector_json(joint.X_PJ.translation())}};
    if (joint.moving()) {
      entry["axis"] = vector_json(joint.axis_J);
      json limits{{"effort", joint.limits.effort}, {"velocity", joint.limits.velocity}};
      if (joint.limits.has_position_limits) {
        limits["lower"] = joint.limits.lower;
        limits["upper"] = joint.limits.upper;
      }
      entry["limits"] = limits;
      entry["damping"] = joint.damping;
      entry["friction"] = joint.friction;
    }
    joints.push_back(entry);
  }
  json rotors = json::array();
  for (const RotorReport& rotor : r.rotors) {
    json entry{{"link", rotor.link},
               {"position_m", vector_json(rotor.p_R)},
               {"thrust_axis", vector_json(rotor.axis_R)}};
    entry["spin"] = rotor.spin.empty() ? json(nullptr) : json(rotor.spin);
    rotors.push_back(entry);
  }
  json out{{"robot", model.name},
           {"file", model.source_path.string()},
           {"frame", "root link '" + model.links.front().name + "', zero joint positions"},
           {"total_mass_kg", r.mass.total_mass_kg},
           {"com_m", vector_json(r.mass.com_R)},
           {"inertia_about_com_kgm2", matrix_json(r.mass.inertia_about_com_R)},
           {"links", links},
           {"joints", joints},
           {"rotors", rotors},
           {"rotor_source",
            r.rotor_source.empty() ? json("rotor_<n> links") : json(r.rotor_source.string())}};
  if (r.vehicle) {
    const control::VehicleParams& n = r.vehicle->nominal.params;
    out["nominal"] = {{"mass_kg", n.mass_kg},
                      {"inertia_body_kgm2", matrix_json(n.inertia_body_kgm2)},
                      {"frame", "paper body frame: x forward, y right, z down; about the COM"}};
    out["hover"] = {{"speeds_radps", r.vehicle->hover_speeds_radps},
                    {"thrust_to_weight", r.vehicle->thrust_to_weight}};
  }
  return out;
}

// The `nominal:` block of a scenario that states the robot itself.
void print_nominal_block(const Report& r, std::ostream& out) {
  const runtime::NominalVehicle& n = r.vehicle->nominal;
  const Eigen::Matrix3d& I = n.params.inertia_body_kgm2;
  out << std::setprecision(9) << "# aerowrench inspect " << r.model.source_path.string()
      << " --nominal: the robot itself at zero joint positions\n"
      << "nominal:\n"
      << "  mass_kg: " << n.params.mass_kg << "\n"
      << "  inertia_diagonal_kgm2: [" << I(0, 0) << ", " << I(1, 1) << ", " << I(2, 2)
      << "]  # about the COM, paper body frame (x forward, y right, z down)\n";
  const double largest_product =
      std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
  if (largest_product > 1e-9 * I.diagonal().maxCoeff()) {  // beyond rounding
    out << "  # products of inertia (no key; the robot's own nominal keeps them): Ixy = " << I(0, 1)
        << ", Ixz = " << I(0, 2) << ", Iyz = " << I(1, 2) << " kg m^2\n";
  }
  bool same_rho = true, same_c = true;
  for (const control::RotorGeometry& rotor : n.rotors) {
    same_rho = same_rho && rotor.thrust_coeff_Ns2 == n.rotors.front().thrust_coeff_Ns2;
    same_c = same_c && rotor.drag_coeff_Nms2 == n.rotors.front().drag_coeff_Nms2;
  }
  if (same_rho) out << "  thrust_coeff_Ns2: " << n.rotors.front().thrust_coeff_Ns2 << "\n";
  if (same_c) out << "  drag_coeff_Nms2: " << n.rotors.front().drag_coeff_Nms2 << "\n";
  out << "  gravity_mps2: " << n.params.gravity_mps2 << "\n";
}

std::string vector_text(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(6) << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

void print_text(const Report& r, std::ostream& out) {
  const sim::UrdfModel& model = r.model;
  out << std::setprecision(6);
  out << "robot '" << model.name << "' from " << model.source_path.string() << "\n"
      << "frame: root link '" << model.links.front().name << "', zero joint positions\n\n";
  out << "links (" << model.link_count() << "):\n";
  for (const sim::Link& link : model.links) {
    out << "  " << std::left << std::setw(22) << link.name << std::right;
    if (link.inertial) {
      out << " mass " << link.inertial->mass_kg << " kg, COM in link "
          << vector_text(link.inertial->X_LI.translation()) << " m";
    } else if (link.inertial_origin_L) {
      out << " massless (mass 0), inertial origin in link "
          << vector_text(link.inertial_origin_L->translation()) << " m";
    } else {
      out << " massless frame";
    }
    out << ", " << link.collisions.size() << " collision shape(s)\n";
  }
  out << "\njoints (" << model.joint_count() << "):\n";
  for (const sim::Joint& joint : model.joints) {
    out << "  " << std::left << std::setw(22) << joint.name << std::right << " "
        << sim::to_string(joint.type) << ", "
        << model.links[static_cast<std::size_t>(joint.parent_link)].name << " -> "
        << model.links[static_cast<std::size_t>(joint.child_link)].name;
    if (joint.moving()) {
      const bool prismatic = joint.type == sim::JointType::prismatic;
      const char* q_unit = prismatic ? "m" : "rad";
      out << ", axis " << vector_text(joint.axis_J);
      if (joint.limits.has_position_limits) {
        out << ", range [" << joint.limits.lower << ", " << joint.limits.upper << "] " << q_unit;
      }
      out << ", effort " << joint.limits.effort << (prismatic ? " N" : " N m") << ", velocity "
          << joint.limits.velocity << (prismatic ? " m/s" : " rad/s");
      if (joint.damping > 0.0) out << ", damping " << joint.damping;
      if (joint.friction > 0.0) out << ", friction " << joint.friction;
    }
    out << "\n";
  }
  const Eigen::Matrix3d& I = r.mass.inertia_about_com_R;
  out << "\ntotal mass: " << r.mass.total_mass_kg << " kg\n"
      << "centre of mass: " << vector_text(r.mass.com_R) << " m\n"
      << "inertia about the centre of mass [kg m^2]:\n";
  for (int i = 0; i < 3; ++i) {
    out << "  " << std::setw(14) << I(i, 0) << std::setw(14) << I(i, 1) << std::setw(14) << I(i, 2)
        << "\n";
  }
  out << "\nrotors (" << r.rotors.size() << ", from "
      << (r.rotor_source.empty() ? std::string("rotor_<n> links; no vehicle YAML beside the URDF")
                                 : r.rotor_source.string())
      << "):\n";
  for (const RotorReport& rotor : r.rotors) {
    out << "  " << std::left << std::setw(10) << rotor.link << std::right << " at "
        << vector_text(rotor.p_R) << " m, thrust along " << vector_text(rotor.axis_R);
    if (!rotor.spin.empty()) out << ", spin " << rotor.spin;
    out << "\n";
  }
  if (r.vehicle) {
    out << "rotor layout: rank, hover balance and hover margin checked; hover at the robot's "
           "weight with speeds [";
    for (std::size_t i = 0; i < r.vehicle->hover_speeds_radps.size(); ++i) {
      out << (i ? ", " : "") << r.vehicle->hover_speeds_radps[i];
    }
    out << "] rad/s, thrust-to-weight " << r.vehicle->thrust_to_weight << "\n";
  }
}

void run_inspect(const InspectOptions& options) {
  Report report;
  try {
    report = build_report(options);
  } catch (const sim::ModelError& e) {
    std::cerr << "aerowrench inspect: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const std::invalid_argument& e) {  // the vehicle file, the rotor layout
    std::cerr << "aerowrench inspect: " << options.urdf_path.string()
              << " with its vehicle file: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const sim::VehicleConfigError& e) {
    std::cerr << "aerowrench inspect: " << options.urdf_path.string()
              << " with its vehicle file: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
  if (options.nominal_only) {
    if (!report.vehicle) {
      std::cerr << "aerowrench inspect --nominal: no vehicle file for "
                << options.urdf_path.string()
                << ": the rotors' constants come from it (give --vehicle FILE)\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    print_nominal_block(report, std::cout);
  } else if (options.json_output) {
    std::cout << report_json(report).dump(2) << "\n";
  } else {
    print_text(report, std::cout);
  }
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto options = std::make_shared<InspectOptions>();
  CLI::App* inspect = app.add_subcommand(
      "inspect", "Show the links, joints, mass properties and rotors of a URDF robot");
  inspect->add_option("urdf", options->urdf_path, "URDF file")->required();
  inspect->add_option("--vehicle", options->vehicle_path,
                      "Vehicle YAML (default: the URDF's path with .yaml, if it exists)");
  inspect->add_flag("--json", options->json_output, "Print one JSON object");
  inspect->add_flag("--nominal", options->nominal_only,
                    "Print a ready nominal: block for a scenario (the robot itself)");
  inspect->callback([options] { run_inspect(*options); });
}

}  // namespace aerowrench::cli
