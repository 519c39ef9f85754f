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
#include <optional>
#include <string>
#include <vector>

#include "runtime/co_simulation_config.hpp"
#include "runtime/controller_stack.hpp"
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

// What the step-by-step mode shows of period k at t_k (CoSimulation::begin_period).
struct PeriodObservation {
  int period_index = 0;           // k
  double t_s = 0.0;               // t_k [s]
  BodyStateWorld measured;        // the sensors' sample, W and the URDF body
  BodyStatePaper measured_paper;  // the same in the paper's frames (what the controller sees)
  control::Vec6 wrench_estimate = control::Vec6::Zero();  // r_k = [f̂ in Σi; τ̂ in Euler coords]
  ReferenceWorld reference;  // the planner's (or the task's) reference at t_k, W
  BodyStateWorld truth;      // ground truth at t_k
  BodyStatePaper truth_paper;
  Eigen::VectorXd rotor_speeds_radps;  // true rotor speeds at t_k (after lag and limits)
  Eigen::VectorXd joint_q;             // true servo joint positions [rad or m], logged order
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

  // Step by step (the Python module): start(), then for each period begin_period() and
  // end_period() until begin_period() returns nullptr (duration reached or a failure), then
  // finish(). run() is this same loop, so with no external commands both give the same rows.
  // Step by step the controller stack always runs on the calling thread (the log is the same,
  // ControllerChannel; summary "controller_handoff" says so). `reference` and `sink` are kept
  // until finish().
  void start(double duration_s, ReferenceFunction reference, RowSink sink);
  // Observes, checks for failures and samples period k; nullptr when the run is over. The
  // observation stays valid until end_period().
  const PeriodObservation* begin_period();
  // Hands request k over — with `command` instead of the passivity controller's when set — and
  // runs the period's physics under the response to request k − d. `servo_targets` (size: the
  // servos, logged_joint_names() order; empty: unchanged) are set at once, after the tasks'.
  void end_period(const std::optional<ExternalCommand>& command,
                  const Eigen::VectorXd& servo_targets);
  // Completes the pending rows and returns the status; the run cannot be stepped after it.
  RunStatus finish();

  // The controller's configuration as flown: the nominal vehicle, and its rotors (filled in
  // from the vehicle file when the config had none).
  const ControllerStackConfig& controller_config() const;
  // Rotors of the vehicle (LogRow::rotor_cmd_radps entries).
  int rotor_count() const;
  // Names of the servo-driven joints, in LogRow::joint_q order.
  const std::vector<std::string>& logged_joint_names() const;
  // The robot's URDF as loaded (joint types and limits of the logged joints, say).
  const sim::UrdfModel& robot_model() const;
  // True when rows carry the tool position LogRow::p_tool_W_m (runs with tasks: an arm chain).
  bool logs_tool_position() const;
  // True when rows carry LogRow::physical_W (CoSimulationConfig::physical_wrench).
  bool logs_physical_wrench() const;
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
  struct Stepping;  // the state of a run between start() and finish()
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<Stepping> stepping_;
  // start() with the controller thread as configured (run()) or on the calling thread.
  void start_run(double duration_s, ReferenceFunction reference, RowSink sink, bool threaded);
};

}  // namespace aerowrench::runtime
