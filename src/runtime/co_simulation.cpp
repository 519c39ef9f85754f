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
  const Eigen::Isometry3d X_WB = robot.base_pose_W();
  s.p_W_m = X_WB.translation();
  s.q_W_B = Eigen::Quaterniond(X_WB.linear());
  s.v_W_mps = robot.base_linear_velocity_W();
  s.omega_W_radps = robot.base_angular_velocity_W();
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
  std::vector<double> rotor_speeds;  // scratch: the disturbances' view of the rotors

  // 3. The physics steps of the period starting at t_k (truth: the state at t_k), the rotors
  // commanded rotor_command. Adds every step's state to the ground truth.
  void physics_period(double t_k, const BodyStateWorld& truth, const BodyStatePaper& truth_paper,
                      const Eigen::VectorXd& rotor_command, const FaultEffects& faults,
                      GroundTruthWrench& ground_truth, ControllerChannel& channel);
};

void CoSimulation::Impl::physics_period(double t_k, const BodyStateWorld& truth,
                                        const BodyStatePaper& truth_paper,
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
    const BodyStateWorld state = i == 0 ? truth : base_state(robot);
    ground_truth.add_step(i == 0 ? truth_paper : runtime::to_paper(state), dt);
    if (faults.acts_on_rotors()) faults.apply_to_rotors(t_k + i * dt, rotors);
    rotors.step(rotor_command, dt);
    rotors.apply(robot);
    if (sim::ServoSet* servos = plant->servos()) servos->apply(robot, dt);
    if (sim::GripperDrive* gripper = plant->gripper()) gripper->apply(robot, dt);
    if (!disturbances.empty()) {
      const Eigen::VectorXd speeds = rotors.speeds_radps();
      for (std::size_t r = 0; r < rotor_speeds.size(); ++r) rotor_speeds[r] = speeds[int(r)];
      const sim::VehicleState vehicle = disturbance_state(state);
      sim::Wrench total;
      for (auto& d : disturbances) total += d->wrench(t_k + i * dt, vehicle, rotor_speeds);
      robot.apply_force_W(0, total.force_W_N, state.p_W_m);
      robot.apply_torque_W(0, total.torque_W_Nm);
    }
    plant->world().step(dt);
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
}

CoSimulation::~CoSimulation() = default;

int CoSimulation::rotor_count() const { return impl_->plant->rotors().size(); }

const std::vector<std::string>& CoSimulation::logged_joint_names() const {
  return impl_->plant->servo_joints();
}

bool CoSimulation::logs_tool_position() const { return impl_->plant->arm() != nullptr; }

void CoSimulation::set_controller_hook(std::function<void(int)> hook) {
  impl_->hook = std::move(hook);
}

RunStatus CoSimulation::run(double duration_s, const ReferenceFunction& reference,
                            const RowSink& sink) {
  Impl& s = *impl_;
  const CoSimulationConfig& cfg = s.config;
  Plant& plant = *s.plant;
  sim::Robot& robot = plant.robot();
  sim::RotorSet& rotors = plant.rotors();
  const double T = cfg.controller.period_s;
  check_run_length("duration_s", duration_s, T);
  const int delay = cfg.controller.delay_periods;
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

  BodyStateWorld truth = base_state(robot);
  auto stack =
      std::make_unique<ControllerStack>(cfg.controller, runtime::to_paper(truth), initial_thrust_N);
  ControllerChannel channel(std::move(stack), cfg.controller_thread, cfg.handoff, delay, cfg.cpus,
                            s.hook);

  GroundTruthWrench ground_truth(nominal);
  FaultEffects faults(cfg.faults, cfg.fault_sensors, cfg.fault_seed, plant.servo_joints());
  std::vector<Eigen::Vector2d> rotor_hubs_B_m;
  for (const control::RotorGeometry& r : cfg.controller.rotors) {
    rotor_hubs_B_m.push_back(r.position_B_m.head<2>());
  }
  FaultDetector detector(cfg.fault_detection, T, nominal_sensor_noise(cfg.fault_sensors),
                         rotor_hubs_B_m, plant.servo_joints());
  std::optional<TaskDriver> tasks;
  if (plant.sequencer()) tasks.emplace(plant, cfg, reference);
  PeriodLog log(control::passivity_params(cfg.controller.controller, nominal.mass_kg,
                                          nominal.inertia_body_kgm2),
                T);
  const auto emit = [&](const ControlResponse& response) {
    const LogRow row = log.complete(response);
    detector.observe_estimate(row.t_s, response.wrench_estimate);
    sink(row);
  };

  RunStatus status;
  status.handoff_fell_back = channel.spin_fell_back();
  Eigen::VectorXd rotor_command = initial_speeds;
  double acting_thrust = initial_thrust_N;
  Vec3 acting_torque = Vec3::Zero();
  double saturated_since_s = -1.0;
  std::optional<control::Vec6> truth_last_period;
  const int periods = static_cast<int>(std::floor(duration_s / T + 1e-9));
  for (int k = 0; k <= periods; ++k) {
    // 0. Observe the state at t_k; the tasks and servo faults set the period's targets.
    const double t_k = k * T;
    truth = base_state(robot);
    const BodyStatePaper truth_paper = runtime::to_paper(truth);
    if (k > 0) truth_last_period = ground_truth.end_period(truth_paper);
    sim::ServoSet* servos = plant.servos();
    if (servos && faults.acts_on_servos()) faults.restore_commanded_targets(*servos);
    if (tasks) tasks->step(t_k);
    if (servos) {
      const ServoObservation seen = faults.apply_to_servos(t_k, *servos, robot);
      detector.observe_servos(t_k, seen.commanded, seen.q, seen.qd);
    }
    const ReferenceWorld ref = tasks ? tasks->reference(t_k) : reference(t_k);
    if (const auto failure =
            check_failure(cfg.failure, t_k, truth, ref, saturated_since_s, plant.world(), robot)) {
      status.status = failure->status;
      status.reason = failure->reason;
    }
    if (status.status != "ok" || k == periods) {
      status.sim_time_s = t_k;
      break;
    }

    // 1. Sample and hand over to the controller thread.
    SampleFreshness freshness;
    const BodyStateWorld measured =
        faults.apply_to_sample(t_k, s.sensor ? s.sensor->measure(t_k, truth) : truth, freshness);
    detector.observe_sample(t_k, measured, freshness);
    ControlRequest request;
    request.period_index = k;
    request.measured = runtime::to_paper(measured);
    request.reference = to_paper(ref);
    channel.submit(request);
    log.begin(t_k, truth, truth_paper, ref, truth_last_period, plant);

    // 2. The command for [t_k, t_{k+1}): the response to request k − d.
    if (channel.in_flight() > delay) {
      const ControlResponse response = channel.receive();
      rotor_command = response.rotor_speed_cmd_radps;
      acting_thrust = response.thrust_cmd_N;
      acting_torque = response.torque_cmd_B_Nm;
      if (response.allocation.saturated) {
        if (saturated_since_s < 0) saturated_since_s = t_k;
        ++status.saturated_periods;
      } else {
        saturated_since_s = -1.0;
      }
      emit(response);
    }
    ground_truth.begin_period(truth_paper, acting_thrust, acting_torque);

    // 3. Physics over the period.
    s.physics_period(t_k, truth, truth_paper, rotor_command, faults, ground_truth, channel);
    ++status.periods;
  }
  // Rows whose estimate is still in the pipeline get it now.
  while (channel.in_flight() > 0) emit(channel.receive());
  status.controller_handoff = channel.handoff();
  status.fault_events = detector.events();
  status.faults = match_faults(cfg.faults, status.fault_events, cfg.fault_detection);
  if (tasks) {
    status.tasks = plant.sequencer()->records();
    status.tasks_ok = plant.sequencer()->succeeded();
    status.max_grasp_drift_m = tasks->max_grasp_drift_m();
    status.grasp_slip_s = tasks->slip_s();
  }
  if (sim::GraspMonitor* monitor = plant.monitor()) {
    status.object_final_p_W_m = plant.objects()->pose_W(monitor->object()).translation();
  }
  return status;
}

}  // namespace aerowrench::runtime
