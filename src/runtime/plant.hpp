#pragma once
// The simulated side of a co-simulation, assembled from its config: the world, the true robot
// (URDF with the model mismatch applied), its rotors and servos, and — for runs with tasks — the
// scene objects, the arm the tasks use, its gripper drive, the grasp monitor and the task
// sequencer. Everything named comes from the URDF, the vehicle file (sim/model/vehicle_config.hpp)
// and the scenario; nothing here knows a shipped robot.
//
// The true vehicle: the vehicle file's rotors with ρ_u and c scaled by the mismatch, the URDF's
// root link with the mismatch's added point mass and inertia scale (apply_mismatch()). With
// tasks, the first arm of the vehicle file is the one they use; its gripper (if any) is driven by
// a sim::GripperDrive, which replaces the servos of the finger joints, and its arm servos' gains
// are scaled by arm_kp_scale, arm_kd_scale.

#include <memory>
#include <string>
#include <vector>

#include "runtime/co_simulation_config.hpp"
#include "runtime/task_sequence.hpp"
#include "sim/actuators/gripper_drive.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/arm_kinematics.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/objects/grasp_monitor.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::runtime {

// Adds the mismatch's point mass (at its position in the root link frame) to the root link's
// inertial and scales its inertia tensor. Throws std::invalid_argument when the root link has no
// <inertial>.
void apply_mismatch(sim::UrdfModel& model, const ModelMismatch& mismatch);

class Plant {
 public:
  // Loads and checks the URDF and vehicle file, builds everything. Throws sim::ModelError,
  // sim::VehicleConfigError or std::invalid_argument on bad input.
  explicit Plant(const CoSimulationConfig& config);
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // The vehicle file as loaded (rotor constants before the mismatch).
  const sim::VehicleConfig& vehicle() const { return vehicle_; }
  sim::World& world() { return *world_; }
  sim::Robot& robot() { return *robot_; }
  const sim::Robot& robot() const { return *robot_; }
  sim::RotorSet& rotors() { return *rotors_; }
  const sim::RotorSet& rotors() const { return *rotors_; }
  sim::ServoSet* servos() { return servos_.get(); }  // nullptr without servos
  const std::vector<std::string>& servo_joints() const { return servo_joints_; }
  // Tasks only (nullptr otherwise; the monitor also without a grasp object).
  sim::SceneObjects* objects() { return objects_.get(); }
  const sim::ArmKinematics* arm() const { return arm_.get(); }
  sim::GripperDrive* gripper() { return gripper_.get(); }
  sim::GraspMonitor* monitor() { return monitor_.get(); }
  TaskSequencer* sequencer() { return sequencer_.get(); }
  // Servo index of arm chain joint i.
  int arm_servo(int i) const { return arm_servo_.at(static_cast<std::size_t>(i)); }

  // Positions of the arm chain's joints, in chain order [rad or m].
  Eigen::VectorXd arm_joint_positions() const;

 private:
  void add_servos(const CoSimulationConfig& config, std::vector<sim::ServoParams> params);
  void add_manipulation(const CoSimulationConfig& config, const sim::VehicleConfig& vehicle);

  sim::VehicleConfig vehicle_;
  std::unique_ptr<sim::World> world_;
  sim::Robot* robot_ = nullptr;
  std::unique_ptr<sim::RotorSet> rotors_;
  std::unique_ptr<sim::ServoSet> servos_;
  std::vector<std::string> servo_joints_;
  std::unique_ptr<sim::SceneObjects> objects_;
  std::unique_ptr<sim::ArmKinematics> arm_;
  std::unique_ptr<sim::GripperDrive> gripper_;
  std::unique_ptr<sim::GraspMonitor> monitor_;
  std::unique_ptr<TaskSequencer> sequencer_;
  std::vector<int> arm_servo_;
};

}  // namespace aerowrench::runtime
