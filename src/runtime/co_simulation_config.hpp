#pragma once
// Everything the co-simulation needs, as plain data (the experiment layer fills it from YAML).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/controller_stack.hpp"
#include "runtime/fault_detection.hpp"
#include "runtime/faults/fault.hpp"
#include "runtime/lockstep_worker.hpp"
#include "runtime/task_sequence.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/world_settings.hpp"

namespace aerowrench::runtime {

// What the simulated vehicle has and the controller does not know (docs/design.md "Unknown
// wrench"). Applied to the URDF base link and the vehicle file's rotors.
struct ModelMismatch {
  double added_mass_kg = 0.0;                                         // point mass on the base link
  Eigen::Vector3d added_mass_position_B_m = Eigen::Vector3d::Zero();  // in the URDF base frame
  double inertia_scale = 1.0;       // multiplies the base link's inertia tensor
  double thrust_coeff_scale = 1.0;  // multiplies every rotor's ρ_u
  double drag_coeff_scale = 1.0;    // multiplies every rotor's c
  void validate() const;            // throws std::invalid_argument naming the field
};

// When the run stops early, and why (the run's status).
struct FailureLimits {
  double max_position_error_m = 5.0;  // ‖p − p_d‖ beyond it: "diverged"
  double max_tilt_rad = 1.4;          // roll or pitch beyond it: "diverged"
  // Any link touching the ground while the base is this far below its reference: "crashed" [m]
  // (a take-off or landing touches the ground with the reference near the base).
  double airborne_reference_height_m = 0.2;
  double max_saturation_s = 2.0;  // mixer saturated this long without a break: "saturated"
  void validate() const;
};

// The ranges of the run's timing (docs/scenario.md `runtime`, `duration_s`). The physics steps
// of a control period and the periods of a run are counted in an int, and the Python module keeps
// one log row per period in memory: 10^5 steps per period and 10^6 periods at most.
constexpr double kMinPhysicsDt_s = 1e-5;
constexpr double kMaxControlPeriod_s = 1.0;
constexpr double kMaxRunPeriods = 1e6;

// Throws check::ParameterError unless control_period_s is in [kMinPhysicsDt_s,
// kMaxControlPeriod_s], physics_dt_s in [kMinPhysicsDt_s, control_period_s] and the period an
// integer multiple of the step.
void check_timing(double physics_dt_s, double control_period_s);
// Throws check::ParameterError (naming `field`) unless a run of duration_s >= 0 lasts at most
// kMaxRunPeriods periods of control_period_s.
void check_run_length(std::string_view field, double duration_s, double control_period_s);

struct CoSimulationConfig {
  std::filesystem::path urdf_path;
  std::filesystem::path vehicle_path;  // rotors and servos (sim::VehicleConfig)
  sim::WorldSettings world;
  ControllerStackConfig controller;  // nominal vehicle, gains, estimator, period, delay
  ModelMismatch mismatch;
  FailureLimits failure;
  double physics_dt_s = 0.001;  // [s]; controller.period_s must be an integer multiple
  HandoffMode handoff = HandoffMode::kHybrid;  // chosen by measurement: lockstep_worker.hpp
  bool controller_thread = true;               // false: the controller runs inline (for comparison)
  int cpus = 0;  // CPUs the run may count on (lockstep_worker.hpp); 0: the process's affinity mask
  // Log the physical wrench on the base by source (physical_wrench.hpp, LogRow::physical_W);
  // it reads every body's motion and the contact manifolds each physics step.
  bool physical_wrench = false;
  Eigen::Vector3d initial_position_W_m = Eigen::Vector3d::Zero();  // base link origin
  double initial_yaw_rad = 0.0;
  std::vector<std::string> servo_joint_targets_names;  // servo joint → target (arm pose)
  std::vector<double> servo_joint_targets;             // [rad or m]

  // Manipulation (co_simulation.hpp "Tasks").
  std::vector<sim::SceneObjectSpec> objects;  // tables (mass 0) and free objects
  std::vector<TaskSpec> tasks;                // empty: the reference function alone flies
  std::string grasp_object;                   // the free object the grasp monitor watches
  bool use_attachment = false;                // false: the grasp holds by friction alone
  // control_period_s and arm_limits are set by the co-simulation (controller period; the arm
  // servos' velocity limits × arm_velocity_fraction, arm_acceleration_radps2).
  SequencerConfig sequencer;
  double arm_velocity_fraction = 0.5;     // of each arm servo's no-load speed, in (0, 1]
  double arm_acceleration_radps2 = 20.0;  // arm trajectory acceleration limit [rad/s²], > 0
  double arm_kp_scale = 1.0;        // multiplies the vehicle file's arm (non-finger) servo kp, > 0
  double arm_kd_scale = 1.0;        // multiplies their kd, > 0
  double vehicle_speed_mps = 0.5;   // limit of the move to a task's vehicle goal [m/s], > 0
  double vehicle_accel_mps2 = 1.0;  // its acceleration limit [m/s²], > 0
  double vehicle_yaw_rate_radps = 0.5;  // its yaw rate limit [rad/s], > 0

  // Faults (runtime/faults/, applied by runtime/fault_injection.hpp) and their detectors
  // (runtime/fault_detection.hpp).
  FaultList faults;
  FaultDetectionParams fault_detection;
  SensorSuiteParams fault_sensors;  // the run's sensors: σ of a noise burst, detector thresholds
  std::uint64_t fault_seed = 1;     // the run's seed (a noise burst's random stream)
  void validate() const;
};

}  // namespace aerowrench::runtime
