#include "runtime/plant.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/model/arm_setup.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/world/ground_contact.hpp"

namespace aerowrench::runtime {
namespace {

using Eigen::Vector3d;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// Each fault's targets (rotor numbers, stalled joints) on the vehicle.
void check_fault_targets(const CoSimulationConfig& config, int rotor_count,
                         const std::vector<std::string>& servo_joints) {
  const FaultVehicle vehicle{rotor_count, servo_joints, config.vehicle_path};
  for (std::size_t i = 0; i < config.faults.size(); ++i) {
    config.faults[i]->check_vehicle(vehicle, "faults[" + std::to_string(i) + "]");
  }
}

// The chain ArmKinematics resolves for an arm of the vehicle file.
sim::ArmChainSpec chain_spec(const sim::ArmConfig& arm) {
  sim::ArmChainSpec spec;
  spec.joints = arm.joints;
  spec.tool_link = arm.tool_link;
  spec.p_tool_L_m = arm.tool_point_m;
  return spec;
}

}  // namespace

void apply_mismatch(sim::UrdfModel& model, const ModelMismatch& mismatch) {
  if (!model.links[0].inertial) {
    throw std::invalid_argument(model.source_path.string() +
                                ": the root link has no <inertial> to apply the mismatch to");
  }
  sim::Inertial& inertial = *model.links[0].inertial;
  const Eigen::Matrix3d R_LI = inertial.X_LI.linear();
  Eigen::Matrix3d I_L = R_LI * (mismatch.inertia_scale * inertial.I_I) * R_LI.transpose();
  const double m0 = inertial.mass_kg, m1 = mismatch.added_mass_kg;
  const Vector3d c0 = inertial.X_LI.translation(), c1 = mismatch.added_mass_position_B_m;
  const double m = m0 + m1;
  const Vector3d c = (m0 * c0 + m1 * c1) / m;
  auto parallel_axis = [](double mass, const Vector3d& r) {
    return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  I_L += parallel_axis(m0, c0 - c) + parallel_axis(m1, c1 - c);
  inertial.mass_kg = m;
  inertial.X_LI = Eigen::Isometry3d::Identity();
  inertial.X_LI.translation() = c;
  inertial.I_I = I_L;
}

Plant::Plant(const CoSimulationConfig& config)
    : vehicle_(sim::load_vehicle_config(config.vehicle_path)) {
  const sim::VehicleConfig& vehicle = vehicle_;
  sim::UrdfModel model = sim::parse_urdf_file(config.urdf_path);
  sim::check_vehicle_config(vehicle, model);
  apply_mismatch(model, config.mismatch);

  world_ = std::make_unique<sim::World>(config.world);
  sim::RobotOptions options;
  options.X_WB.translation() = config.initial_position_W_m;
  options.X_WB.linear() =
      Eigen::AngleAxisd(config.initial_yaw_rad, Vector3d::UnitZ()).toRotationMatrix();
  robot_ = &world_->add_robot(std::move(model), options);

  std::vector<sim::RotorParams> rotor_params = vehicle.rotors;
  for (auto& r : rotor_params) {
    r.thrust_coeff_Ns2 *= config.mismatch.thrust_coeff_scale;
    r.drag_coeff_Nms2 *= config.mismatch.drag_coeff_scale;
  }
  rotors_ = std::make_unique<sim::RotorSet>(rotor_params, *robot_);

  std::vector<sim::ServoParams> servo_params = vehicle.servos;
  const bool manipulation = !config.tasks.empty();
  if (manipulation) {
    if (vehicle.arms.empty()) {
      throw sim::VehicleConfigError(config.vehicle_path.string() +
                                    ": the scenario has tasks, which need an arm: declare one "
                                    "under arms (joints, tool_link, tool_point_m)");
    }
    if (const auto& gripper = vehicle.arms.front().gripper) {
      const sim::GripperDriveParams drive = sim::gripper_drive_params(*gripper, robot_->model());
      std::erase_if(servo_params, [&](const sim::ServoParams& p) {
        return std::find(drive.finger_joints.begin(), drive.finger_joints.end(), p.joint) !=
               drive.finger_joints.end();
      });
      for (const std::string& j : drive.finger_joints) {
        robot_->set_joint_position(robot_->joint_index(j), drive.open_position_m);
      }
      gripper_ = std::make_unique<sim::GripperDrive>(*robot_, drive);
    }
    for (sim::ServoParams& p : servo_params) {
      p.kp *= config.arm_kp_scale;
      p.kd *= config.arm_kd_scale;
    }
  }
  add_servos(config, std::move(servo_params));
  check_fault_targets(config, rotors_->size(), servo_joints_);
  if (manipulation) add_manipulation(config, vehicle);
  // A robot placed into the ground would be shot out of it by the contact solver.
  if (const auto below = sim::first_link_below_ground(*world_, *robot_, 0.005)) {
    throw std::invalid_argument(
        "robot.initial_position_m: link '" + robot_->model().links[below->link].name + "' starts " +
        std::to_string(below->depth_m) + " m below the ground (z = 0); raise the initial position");
  }
}

void Plant::add_servos(const CoSimulationConfig& config, std::vector<sim::ServoParams> params) {
  if (!params.empty()) {
    servos_ = std::make_unique<sim::ServoSet>(params, *robot_);
    Eigen::VectorXd targets = Eigen::VectorXd::Zero(servos_->size());
    for (int i = 0; i < servos_->size(); ++i) {
      servo_joints_.push_back(servos_->params(i).joint);
      for (std::size_t j = 0; j < config.servo_joint_targets_names.size(); ++j) {
        if (config.servo_joint_targets_names[j] == servos_->params(i).joint) {
          targets[i] = config.servo_joint_targets[j];
          robot_->set_joint_position(servos_->joint_index(i), targets[i]);
        }
      }
    }
    servos_->set_targets(targets);
    servos_->refresh_effective_inertias(*robot_);
  }
  for (const std::string& name : config.servo_joint_targets_names) {
    if (std::find(servo_joints_.begin(), servo_joints_.end(), name) == servo_joints_.end()) {
      throw std::invalid_argument("robot.joint_targets: '" + name + "' is not a servo joint of " +
                                  config.vehicle_path.string() +
                                  " (servos: " + joined(servo_joints_) + ")");
    }
  }
}

void Plant::add_manipulation(const CoSimulationConfig& config, const sim::VehicleConfig& vehicle) {
  const sim::ArmConfig& arm_config = vehicle.arms.front();
  objects_ = std::make_unique<sim::SceneObjects>(*world_);
  for (const sim::SceneObjectSpec& o : config.objects) objects_->add(o);
  arm_ = std::make_unique<sim::ArmKinematics>(robot_->model(), chain_spec(arm_config));
  std::vector<sim::ServoParams> arm_servos;
  for (int i = 0; i < arm_->size(); ++i) {
    const auto it = std::find(servo_joints_.begin(), servo_joints_.end(),
                              robot_->model().joints[arm_->model_joint(i)].name);
    arm_servo_.push_back(static_cast<int>(it - servo_joints_.begin()));
    arm_servos.push_back(servos_->params(arm_servo_.back()));
  }
  if (!config.grasp_object.empty()) {
    if (!arm_config.gripper) {
      throw sim::VehicleConfigError(config.vehicle_path.string() + ": arm '" + arm_config.name +
                                    "' has no gripper, which grasp.object '" + config.grasp_object +
                                    "' needs");
    }
    monitor_ = std::make_unique<sim::GraspMonitor>(
        *world_, *robot_, *objects_, objects_->index(config.grasp_object),
        sim::grasp_monitor_params(*arm_config.gripper, robot_->model()));
  }
  SequencerConfig seq = config.sequencer;
  seq.control_period_s = config.controller.period_s;
  seq.arm_limits = motion_limits_from_servos(arm_servos, config.arm_velocity_fraction,
                                             config.arm_acceleration_radps2);
  if (seq.arm_home_rad.size() == 0 && !arm_config.home.empty()) {
    seq.arm_home_rad = Eigen::Map<const Eigen::VectorXd>(
        arm_config.home.data(), static_cast<Eigen::Index>(arm_config.home.size()));
  }
  sequencer_ = std::make_unique<TaskSequencer>(config.tasks, *arm_, seq);
}

Eigen::VectorXd Plant::arm_joint_positions() const {
  Eigen::VectorXd q(arm_->size());
  for (int i = 0; i < arm_->size(); ++i) q[i] = robot_->joint_position(arm_->model_joint(i));
  return q;
}

}  // namespace aerowrench::runtime
