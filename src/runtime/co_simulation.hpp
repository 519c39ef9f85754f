#pragma once
// The co-simulation: the Bullet world (sim thread) and the controller stack (its own thread),
// in deterministic lockstep (docs/design.md "Timing and the controller thread").
//
// Every control period T = N·dt, at t_k = k·T:
//   0. observe: the true state; the tasks (task_driver.hpp) and the servo faults set the period's
//      targets; the reference is taken; the failure checks (failure_check.hpp) may end the run;
//   1. sample: the sensors sample the simulated base; the sample (paper frames) and the
//      reference go to the controller thread as request k;
//   2. hand-off: the runtime takes the response to request k − d (d = compute delay) — waiting
//      for it if it is not there yet — and holds its rotor commands over [t_k, t_{k+1})
//      (zero-order hold); before the first response the initial command (hover thrust, zero
//      torque) is held;
//   3. physics: N steps — rotor faults, motor lag, rotor forces, servo and gripper forces,
//      disturbances, Bullet.
// The physics never runs ahead of the command it needs, and the controller thread sees the same
// requests in the same order whatever the scheduling, so a run is bit-identical every time.
//
// A LogRow per period (period_log.hpp) pairs the state at t_k with the estimate r_k and the true
// unknown wrench averaged over [t_{k−1}, t_k] (ground_truth_wrench.hpp).
//
// Tasks. With config.tasks the plant (plant.hpp) adds config.objects to the world, and a
// TaskDriver (task_driver.hpp) runs the TaskSequencer (task_sequence.hpp) once per period, at t_k
// before the reference is taken. A failed or timed-out task does not stop the run: the records
// go to RunStatus::tasks and tasks_ok says whether every task succeeded.
//
// Faults. config.faults (one file pair per type under runtime/faults/) are injected through the
// hooks of runtime/faults/fault.hpp, which runtime/fault_injection.hpp calls: on the sample
// after the sensors, on the rotors every physics step, on the servo targets after the tasks; the
// detectors of runtime/fault_detection.hpp watch the samples, the estimates and the servos.
// RunStatus::faults says what was detected and when.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "runtime/co_simulation_config.hpp"
#include "runtime/fault_detection.hpp"
#include "runtime/log_row.hpp"
#include "runtime/pose_sampler.hpp"
#include "runtime/reference.hpp"
#include "runtime/state_sensor.hpp"
#include "sim/aero/disturbance.hpp"

namespace aerowrench::runtime {

struct RunStatus {
  std::string status = "ok";  // ok | nan | diverged | crashed | saturated | error
  std::string reason;
  double sim_time_s = 0.0;
  int periods = 0;
  int saturated_periods = 0;
  std::vector<TaskRecord> tasks;  // one per config task (empty without tasks)
  bool tasks_ok = true;           // every task ended ok (true without tasks)
  // The grasped object (config.grasp_object) relative to the tool link: the largest distance
  // from where it sat at the first grasped period, over the periods it was grasped [m]; and its
  // final position in W [m]. NaN without a grasp object / without a grasp.
  double max_grasp_drift_m = std::numeric_limits<double>::quiet_NaN();
  // When that drift first exceeded the slip tolerance (SequencerConfig::slip_tolerance_m) [s];
  // NaN if it never did.
  double grasp_slip_s = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d object_final_p_W_m =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  // Faults: one record per config fault (detected or not), and every detector event of the run
  // (also those that match no injected fault: false alarms).
  std::vector<FaultRecord> faults;
  std::vector<FaultEvent> fault_events;
  // Where the controller steps ran (ControllerChannel::handoff()), and whether a requested spin
  // hand-off fell back to the sim thread for want of a second CPU.
  std::string controller_handoff;
  bool handoff_fell_back = false;
};

class CoSimulation {
 public:
  using ReferenceFunction = runtime::ReferenceFunction;
  using RowSink = std::function<void(const LogRow&)>;
  // The poses X_W of pose_bodies() at t_s [s] (pose_sampler.hpp).
  using PoseSink = std::function<void(double t_s, const std::vector<Eigen::Isometry3d>& X_W)>;

  // Loads the URDF and vehicle file, applies the mismatch, builds the world. Throws
  // sim::ModelError, sim::VehicleConfigError or std::invalid_argument on bad input.
  CoSimulation(const CoSimulationConfig& config,
               std::vector<std::unique_ptr<sim::Disturbance>> disturbances,
               std::unique_ptr<StateSensor> sensor = nullptr);
  ~CoSimulation();
  CoSimulation(const CoSimulation&) = delete;
  CoSimulation& operator=(const CoSimulation&) = delete;

  // Runs for duration_s [s] or until a failure; every period's row goes to `sink`.
  RunStatus run(double duration_s, const ReferenceFunction& reference, const RowSink& sink);

  // Rotors of the vehicle (LogRow::rotor_cmd_radps entries).
  int rotor_count() const;
  // Names of the servo-driven joints, in LogRow::joint_q order.
  const std::vector<std::string>& logged_joint_names() const;
  // True when rows carry the tool position LogRow::p_tool_W_m (runs with tasks: an arm chain).
  bool logs_tool_position() const;
  // The bodies of the pose log, and whether the robot has moving joints or the scene objects.
  const std::vector<PoseBody>& pose_bodies() const;
  bool has_articulation_or_objects() const;
  // Poses to `sink` at t_k = k·T for every k that is a multiple of every_periods (>= 1), the
  // last sample of the run included; read at step 0 of the period, before anything acts.
  void set_pose_sink(int every_periods, PoseSink sink);
  // Test hook: called on the controller thread before every step (e.g. a random stall).
  void set_controller_hook(std::function<void(int period_index)> hook);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerowrench::runtime
