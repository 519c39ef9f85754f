#include "runtime/co_simulation.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "runtime/controller_channel.hpp"
#include "runtime/failure_check.hpp"
#include "runtime/fault_injection.hpp"
#include "runtime/ground_truth_wrench.hpp"
#include "runtime/nominal_vehicle.hpp"
#include "runtime/period_log.hpp"
#include "runtime/physical_wrench.hpp"
#include "runtime/plant.hpp"
#include "runtime/task_driver.hpp"

namespace aerowrench::runtime {
namespace {

using control::Vec3;

// Physics steps before the end of a period at which the controller thread is woken (kHybrid,
// no compute delay).
constexpr int kPrepareStepsAhead = 1;

BodyStateWorld base_state(const sim::Robot& robot) {
  BodyStateWorld s;
  const sim::Robot::BaseMotionW base = robot.base_motion_W();
  s.p_W_m = base.X_WB.translation();
  s.q_W_B = Eigen::Quaterniond(base.X_WB.linear());
  s.v_W_mps = base.v_W_mps;
  s.omega_W_radps = base.omega_W_radps;
  return s;
}

sim::VehicleState disturbance_state(const BodyStateWorld& s) {
  sim::VehicleState v;
  v.p_W_m = s.p_W_m;
  v.v_W_mps = s.v_W_mps;
  v.q_W_B = s.q_W_B;
  v.omega_W_radps = s.omega_W_radps;
  return v;
}

control::FlatReference to_paper(const ReferenceWorld& r) {
  control::FlatReference f;
  f.p_d_I_m = world_to_inertial(r.p_W_m);
  f.p_dot_d_I_mps = world_to_inertial(r.v_W_mps);
  f.p_ddot_d_I_mps2 = world_to_inertial(r.a_W_mps2);
  f.psi_d_rad = yaw_world_to_paper(r.yaw_rad);
  f.psi_dot_d_radps = yaw_world_to_paper(r.yaw_rate_radps);
  f.psi_ddot_d_radps2 = yaw_world_to_paper(r.yaw_accel_radps2);
  return f;
}

}  // namespace

struct CoSimulation::Impl {
  CoSimulationConfig config;
  std::vector<std::unique_ptr<sim::Disturbance>> disturbances;
  std::unique_ptr<StateSensor> sensor;
  std::unique_ptr<Plant> plant;
  std::function<void(int)> hook;
  std::vector<double> rotor_speeds;             // scratch: the disturbances' view of the rotors
  std::optional<PhysicalWrenchSplit> physical;  // with config.physical_wrench
  std::vector<sim::RotorLoad> rotor_loads;      // scratch: what the rotors applied in a step
  std::unique_ptr<PoseSampler> poses;
  PoseSink pose_sink;
  int pose_every_periods = 1;
  std::vector<Eigen::Isometry3d> pose_scratch;

  // 3. The physics steps of the period starting at t_k (truth: the state at t_k; truth_paper: it in
  // the paper's frames, with its trig), the rotors commanded rotor_command. Adds every step's
  // state to the ground truth.
  void physics_period(double t_k, const BodyStateWorld& truth, const PaperStateTrig& truth_paper,
                      const Eigen::VectorXd& rotor_command, const FaultEffects& faults,
                      GroundTruthWrench& ground_truth, ControllerChannel& channel);
};

void CoSimulation::Impl::physics_period(double t_k, const BodyStateWorld& truth,
                                        const PaperStateTrig& truth_paper,
                                        const Eigen::VectorXd& rotor_command,
                                        const FaultEffects& faults, GroundTruthWrench& ground_truth,
                                        ControllerChannel& channel) {
  const double dt = config.physics_dt_s;
  const int steps = static_cast<int>(std::lround(config.controller.period_s / dt));
  sim::Robot& robot = plant->robot();
  sim::RotorSet& rotors = plant->rotors();
  for (int i = 0; i < steps; ++i) {
    // Without compute delay the next sample waits for the controller at once: wake it a step
    // ahead so that its wake-up overlaps the last physics step.
    if (config.controller.delay_periods == 0 && i == steps - kPrepareStepsAhead) channel.prepare();
    // The base at the step's start: the period's truth first, then Bullet's state with its pose
    // as a matrix (a quaternion only for the disturbances).
    Vec3 p_W_m = truth.p_W_m, v_W_mps = truth.v_W_mps, omega_W_radps = truth.omega_W_radps;
    Mat3 R_W_B = Mat3::Identity();
    StepStatePaper state_paper;
    if (i == 0) {
      state_paper = to_paper_step(truth_paper.state, truth_paper.trig);
    } else {
      const sim::Robot::BaseMotionW base = robot.base_motion_W();
      p_W_m = base.X_WB.translation();
      R_W_B = base.X_WB.linear();
      v_W_mps = base.v_W_mps;
      omega_W_radps = base.omega_W_radps;
      state_paper = to_paper_step(p_W_m, v_W_mps, R_W_B, omega_W_radps);
    }
    ground_truth.add_step(state_paper, dt);
    if (faults.acts_on_rotors()) faults.apply_to_rotors(t_k + i * dt, rotors);
    rotors.step(rotor_command, dt);
    if (physical) {
      rotors.apply(robot, rotor_loads);
    } else {
      rotors.apply(robot);
    }
    if (sim::ServoSet* servos = plant->servos()) servos->apply(robot, dt);
    if (sim::GripperDrive* gripper = plant->gripper()) gripper->apply(robot, dt);
    AppliedWrench aero;
    if (!disturbances.empty()) {
      for (std::size_t r = 0; r < rotor_speeds.size(); ++r) {
        rotor_speeds[r] = rotors.rotor(static_cast<int>(r)).speed_radps();
      }
      sim::VehicleState vehicle = disturbance_state(truth);
      if (i > 0) {
        vehicle.p_W_m = p_W_m;
        vehicle.v_W_mps = v_W_mps;
        vehicle.q_W_B = Eigen::Quaterniond(R_W_B);
        vehicle.omega_W_radps = omega_W_radps;
      }
      sim::Wrench total;
      for (auto& d : disturbances) total += d->wrench(t_k + i * dt, vehicle, rotor_speeds);
      robot.apply_force_W(0, total.force_W_N, p_W_m);
      robot.apply_torque_W(0, total.torque_W_Nm);
      aero = {total.force_W_N, p_W_m, total.torque_W_Nm};
    }
    plant->world().step(dt);
    if (physical) {
      physical->add_step(state_paper, rotor_loads, aero, plant->world(), robot, dt);
    }
    // Its status is read once per period (the tasks, the attachment) and holds no memory of
    // earlier steps, so it is refreshed after the period's last step only.
    if (sim::GraspMonitor* monitor = plant->monitor(); monitor && i == steps - 1) {
      monitor->update(dt);
    }
  }
}

CoSimulation::CoSimulation(const CoSimulationConfig& config,
                           std::vector<std::unique_ptr<sim::Disturbance>> disturbances,
                           std::unique_ptr<StateSensor> sensor)
    : impl_(std::make_unique<Impl>()) {
  config.validate();
  Impl& s = *impl_;
  s.config = config;
  s.disturbances = std::move(disturbances);
  s.sensor = std::move(sensor);
  s.plant = std::make_unique<Plant>(s.config);
  const int rotor_count = s.plant->rotors().size();
  std::vector<control::RotorGeometry>& nominal_rotors = s.config.controller.rotors;
  if (nominal_rotors.empty()) {
    nominal_rotors = runtime::nominal_rotors(s.plant->vehicle(), s.plant->robot().model());
  }
  if (static_cast<int>(nominal_rotors.size()) != rotor_count) {
    throw std::invalid_argument("controller.rotors: " + std::to_string(nominal_rotors.size()) +
                                " nominal rotors for the " + std::to_string(rotor_count) +
                                " rotors of " + config.vehicle_path.string());
  }
  const control::VehicleParams& nominal = s.config.controller.nominal;
  try {
    control::check_rotor_layout(nominal_rotors, nominal.mass_kg * nominal.gravity_mps2);
  } catch (const control::RotorLayoutError& e) {
    throw std::invalid_argument(config.vehicle_path.string() + " (" + config.urdf_path.string() +
                                "): " + e.what());
  }
  s.rotor_speeds.resize(static_cast<std::size_t>(rotor_count));
  if (s.config.physical_wrench) s.physical.emplace(s.config.world.gravity_W);
  s.poses = std::make_unique<PoseSampler>(*s.plant);
}

const ControllerStackConfig& CoSimulation::controller_config() const {
  return impl_->config.controller;
}

int CoSimulation::rotor_count() const { return impl_->plant->rotors().size(); }

const std::vector<std::string>& CoSimulation::logged_joint_names() const {
  return impl_->plant->servo_joints();
}

const sim::UrdfModel& CoSimulation::robot_model() const { return impl_->plant->robot().model(); }

bool CoSimulation::logs_tool_position() const { return impl_->plant->arm() != nullptr; }

bool CoSimulation::logs_physical_wrench() const { return impl_->physical.has_value(); }
const std::vector<PoseBody>& CoSimulation::pose_bodies() const { return impl_->poses->bodies(); }

bool CoSimulation::has_articulation_or_objects() const {
  return impl_->poses->has_articulation_or_objects();
}

void CoSimulation::set_pose_sink(int every_periods, PoseSink sink) {
  if (every_periods < 1) throw std::invalid_argument("set_pose_sink: every_periods < 1");
  impl_->pose_every_periods = every_periods;
  impl_->pose_sink = std::move(sink);
}

void CoSimulation::set_controller_hook(std::function<void(int)> hook) {
  impl_->hook = std::move(hook);
}

// The locals of the period loop, kept between start() and finish().
struct CoSimulation::Stepping {
  Stepping(const CoSimulationConfig& cfg, Plant& plant, ReferenceFunction reference_fn,
           RowSink row_sink, std::unique_ptr<ControllerStack> stack, bool threaded,
           const std::function<void(int)>& hook)
      : reference(std::move(reference_fn)),
        sink(std::move(row_sink)),
        channel(std::move(stack), threaded, cfg.handoff, cfg.controller.delay_periods, cfg.cpus,
                hook),
        ground_truth(cfg.controller.nominal),
        faults(cfg.faults, cfg.fault_sensors, cfg.fault_seed, plant.servo_joints()),
        detector(cfg.fault_detection, cfg.controller.period_s,
                 nominal_sensor_noise(cfg.fault_sensors), hubs(cfg), plant.servo_joints()),
        log(control::passivity_params(cfg.controller.controller, cfg.controller.nominal.mass_kg,
                                      cfg.controller.nominal.inertia_body_kgm2),
            cfg.controller.period_s) {}

  static std::vector<Eigen::Vector2d> hubs(const CoSimulationConfig& cfg) {
    std::vector<Eigen::Vector2d> rotor_hubs_B_m;
    for (const control::RotorGeometry& r : cfg.controller.rotors) {
      rotor_hubs_B_m.push_back(r.position_B_m.head<2>());
    }
    return rotor_hubs_B_m;
  }

  void emit(const ControlResponse& response) {
    const LogRow row = log.complete(response);
    detector.observe_estimate(row.t_s, response.wrench_estimate);
    sink(row);
  }

  ReferenceFunction reference;
  RowSink sink;
  ControllerChannel channel;
  GroundTruthWrench ground_truth;
  FaultEffects faults;
  FaultDetector detector;
  std::optional<TaskDriver> tasks;
  PeriodLog log;
  RunStatus status;
  Eigen::VectorXd rotor_command;
  double acting_thrust = 0.0;
  Vec3 acting_torque = Vec3::Zero();
  double saturated_since_s = -1.0;
  std::optional<control::Vec6> truth_last_period;
  std::optional<WrenchSplit> physical_last_period;
  // Of the truth the last begin_period observed (observation.truth_paper while a period is open):
  control::EulerTrig truth_trig;      // its η's, read from R_I_B
  control::EulerTrig truth_eta_trig;  // control::EulerTrig(η)
  int periods = 0;
  int k = 0;
  bool estimates_ahead = false;  // step by step: the observation carries r_k
  bool observed = false;         // begin_period() returned period k, end_period() is due
  bool over = false;
  PeriodObservation observation;
  ControlRequest request;
};

CoSimulation::~CoSimulation() = default;

RunStatus CoSimulation::run(double duration_s, const ReferenceFunction& reference,
                            const RowSink& sink) {
  start_run(duration_s, reference, sink, impl_->config.controller_thread);
  const Eigen::VectorXd no_servo_targets;
  while (begin_period()) end_period(std::nullopt, no_servo_targets);
  return finish();
}

void CoSimulation::start(double duration_s, ReferenceFunction reference, RowSink sink) {
  start_run(duration_s, std::move(reference), std::move(sink), false);
  stepping_->estimates_ahead = true;
}

void CoSimulation::start_run(double duration_s, ReferenceFunction reference, RowSink sink,
                             bool threaded) {
  stepping_.reset();
  Impl& s = *impl_;
  const CoSimulationConfig& cfg = s.config;
  Plant& plant = *s.plant;
  sim::Robot& robot = plant.robot();
  sim::RotorSet& rotors = plant.rotors();
  const double T = cfg.controller.period_s;
  check_run_length("duration_s", duration_s, T);
  const control::VehicleParams& nominal = cfg.controller.nominal;

  // Rotors start at the speeds that hold the true vehicle (its mass, its rotors' constants) in
  // hover; the controller assumes the nominal hover command until its first one arrives.
  std::vector<control::RotorGeometry> true_rotors = cfg.controller.rotors;
  for (int i = 0; i < rotors.size(); ++i) {
    true_rotors[i].thrust_coeff_Ns2 = rotors.rotor(i).params().thrust_coeff_Ns2;
    true_rotors[i].drag_coeff_Nms2 = rotors.rotor(i).params().drag_coeff_Nms2;
  }
  const double true_weight_N = robot.total_mass_kg() * -cfg.world.gravity_W.z();
  rotors.reset(
      control::RotorAllocation(true_rotors).mix(true_weight_N, Vec3::Zero()).rotor_speeds_radps);
  const double initial_thrust_N = nominal.mass_kg * nominal.gravity_mps2;
  const Eigen::VectorXd initial_speeds = control::RotorAllocation(cfg.controller.rotors)
                                             .mix(initial_thrust_N, Vec3::Zero())
                                             .rotor_speeds_radps;

  if (s.physical) s.physical.emplace(cfg.world.gravity_W);  // a run starts from the robot's motion
  const BodyStateWorld truth = base_state(robot);
  auto stack =
      std::make_unique<ControllerStack>(cfg.controller, runtime::to_paper(truth), initial_thrust_N);
  stepping_ = std::make_unique<Stepping>(cfg, plant, std::move(reference), std::move(sink),
                                         std::move(stack), threaded, s.hook);
  Stepping& run = *stepping_;
  if (plant.sequencer()) run.tasks.emplace(plant, cfg, run.reference);
  run.status.handoff_fell_back = run.channel.spin_fell_back();
  run.rotor_command = initial_speeds;
  run.acting_thrust = initial_thrust_N;
  run.periods = static_cast<int>(std::floor(duration_s / T + 1e-9));
}

const PeriodObservation* CoSimulation::begin_period() {
  if (!stepping_ || stepping_->observed) {
    throw std::logic_error("CoSimulation::begin_period: start() first, end_period() after");
  }
  Stepping& run = *stepping_;
  if (run.over) return nullptr;
  Impl& s = *impl_;
  const CoSimulationConfig& cfg = s.config;
  Plant& plant = *s.plant;
  sim::Robot& robot = plant.robot();
  const int k = run.k;

  // 0. Observe the state at t_k; the tasks and servo faults set the period's targets.
  const double t_k = k * cfg.controller.period_s;
  const BodyStateWorld truth = base_state(robot);
  if (s.pose_sink && k % s.pose_every_periods == 0) {
    s.poses->sample(s.pose_scratch);
    s.pose_sink(t_k, s.pose_scratch);
  }
  const PaperStateTrig truth_with_trig = runtime::to_paper_with_trig(truth);
  const BodyStatePaper& truth_paper = truth_with_trig.state;
  run.truth_trig = truth_with_trig.trig;
  run.truth_eta_trig = control::EulerTrig(truth_paper.eta_rad);
  if (k > 0) {
    run.truth_last_period = run.ground_truth.end_period(truth_paper, run.truth_eta_trig);
    if (s.physical) run.physical_last_period = s.physical->end_period(*run.truth_last_period);
  }
  sim::ServoSet* servos = plant.servos();
  if (servos && run.faults.acts_on_servos()) run.faults.restore_commanded_targets(*servos);
  if (run.tasks) run.tasks->step(t_k);
  if (servos) {
    const ServoObservation seen = run.faults.apply_to_servos(t_k, *servos, robot);
    run.detector.observe_servos(t_k, seen.commanded, seen.q, seen.qd);
  }
  const ReferenceWorld ref = run.tasks ? run.tasks->reference(t_k) : run.reference(t_k);
  if (const auto failure = check_failure(cfg.failure, t_k, truth, ref, run.saturated_since_s,
                                         plant.world(), robot)) {
    run.status.status = failure->status;
    run.status.reason = failure->reason;
  }
  if (run.status.status != "ok" || k == run.periods) {
    run.status.sim_time_s = t_k;
    run.over = true;
    return nullptr;
  }

  // 1. Sample.
  SampleFreshness freshness;
  const BodyStateWorld measured =
      run.faults.apply_to_sample(t_k, s.sensor ? s.sensor->measure(t_k, truth) : truth, freshness);
  run.detector.observe_sample(t_k, measured, freshness);
  run.request = ControlRequest{};
  run.request.period_index = k;
  run.request.measured = runtime::to_paper(measured);
  run.request.reference = to_paper(ref);

  PeriodObservation& obs = run.observation;
  obs.period_index = k;
  obs.t_s = t_k;
  obs.truth = truth;
  obs.truth_paper = truth_paper;
  obs.measured = measured;
  obs.measured_paper = run.request.measured;
  obs.reference = ref;
  if (run.estimates_ahead) {
    obs.wrench_estimate = run.channel.estimate(run.request);
    obs.rotor_speeds_radps = plant.rotors().speeds_radps();
    obs.joint_q.resize(servos ? servos->size() : 0);
    for (int i = 0; i < obs.joint_q.size(); ++i) {
      obs.joint_q[i] = robot.joint_position(servos->joint_index(i));
    }
  }
  run.log.begin(t_k, truth, truth_paper, run.truth_eta_trig, ref, run.truth_last_period,
                run.physical_last_period, plant);
  run.observed = true;
  return &obs;
}

void CoSimulation::end_period(const std::optional<ExternalCommand>& command,
                              const Eigen::VectorXd& servo_targets) {
  if (!stepping_ || !stepping_->observed) {
    throw std::logic_error("CoSimulation::end_period: begin_period() first");
  }
  Stepping& run = *stepping_;
  Impl& s = *impl_;
  if (servo_targets.size() > 0) {
    sim::ServoSet* servos = s.plant->servos();
    if (!servos || servos->size() != servo_targets.size()) {
      throw std::invalid_argument("servo targets: " + std::to_string(servo_targets.size()) +
                                  " values for " + std::to_string(servos ? servos->size() : 0) +
                                  " servos");
    }
    servos->set_targets(servo_targets);
  }
  run.observed = false;
  const double t_k = run.observation.t_s;

  // Hand over to the controller, which answers with `command` if set.
  run.request.external = command;
  run.channel.submit(run.request);

  // 2. The command for [t_k, t_{k+1}): the response to request k − d.
  if (run.channel.in_flight() > s.config.controller.delay_periods) {
    const ControlResponse response = run.channel.receive();
    run.rotor_command = response.rotor_speed_cmd_radps;
    run.acting_thrust = response.thrust_cmd_N;
    run.acting_torque = response.torque_cmd_B_Nm;
    if (response.allocation.saturated) {
      if (run.saturated_since_s < 0) run.saturated_since_s = t_k;
      ++run.status.saturated_periods;
    } else {
      run.saturated_since_s = -1.0;
    }
    run.emit(response);
  }
  run.ground_truth.begin_period(run.observation.truth_paper, run.truth_eta_trig, run.acting_thrust,
                                run.acting_torque);
  if (s.physical) {
    const sim::GraspMonitor* monitor = s.plant->monitor();
    s.physical->begin_period(run.acting_thrust, run.acting_torque, s.plant->robot(),
                             s.plant->objects(),
                             monitor && monitor->attached() ? monitor->object() : -1);
  }

  // 3. Physics over the period.
  s.physics_period(t_k, run.observation.truth,
                   PaperStateTrig{run.observation.truth_paper, run.truth_trig}, run.rotor_command,
                   run.faults, run.ground_truth, run.channel);
  ++run.status.periods;
  ++run.k;
}

RunStatus CoSimulation::finish() {
  if (!stepping_) throw std::logic_error("CoSimulation::finish: start() first");
  Stepping& run = *stepping_;
  Plant& plant = *impl_->plant;
  if (!run.over) {  // stopped early by the caller
    run.status.sim_time_s = run.k * impl_->config.controller.period_s;
    run.over = true;
  }
  // Rows whose estimate is still in the pipeline get it now.
  while (run.channel.in_flight() > 0) run.emit(run.channel.receive());
  RunStatus status = run.status;
  status.controller_handoff = run.channel.handoff();
  status.fault_events = run.detector.events();
  status.faults =
      match_faults(impl_->config.faults, status.fault_events, impl_->config.fault_detection);
  if (run.tasks) {
    status.tasks = plant.sequencer()->records();
    status.tasks_ok = plant.sequencer()->succeeded();
    status.max_grasp_drift_m = run.tasks->max_grasp_drift_m();
    status.grasp_slip_s = run.tasks->slip_s();
  }
  if (sim::GraspMonitor* monitor = plant.monitor()) {
    status.object_final_p_W_m = plant.objects()->pose_W(monitor->object()).translation();
  }
  return status;
}

}  // namespace aerowrench::runtime
