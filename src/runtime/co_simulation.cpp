#include "runtime/co_simulation.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

#include "control/angle_wrap.hpp"
#include "control/euler_kinematics.hpp"
#include "runtime/fault_detection.hpp"
#include "runtime/fault_injection.hpp"
#include "runtime/ground_truth_wrench.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim/grasp_monitor.hpp"
#include "sim/gripper_drive.hpp"
#include "sim/ground_contact.hpp"
#include "sim/robot.hpp"
#include "sim/rotor_model.hpp"
#include "sim/scene_objects.hpp"
#include "sim/servo_model.hpp"
#include "sim/urdf_model.hpp"
#include "sim/vehicle_config.hpp"
#include "sim/world.hpp"

namespace aerowrench::runtime {
namespace {

using control::Vec3;

// Physics steps before the end of a period at which the controller thread is woken (kHybrid,
// no compute delay).
constexpr int kPrepareStepsAhead = 1;
// Spin budget of each hybrid wait (~30 ns each): a woken worker answers within ~1 µs, and a
// longer spin only delays running the step on the sim thread when the worker is not there.
constexpr int kHandoffSpinIterations = 50;

// Adds a point mass at p_L (link frame) to a link's inertial, and scales its inertia tensor.
void apply_mismatch(sim::UrdfModel& model, const ModelMismatch& mismatch) {
  if (!model.links[0].inertial) {
    throw std::invalid_argument(model.source_path.string() +
                                ": the root link has no <inertial> to apply the mismatch to");
  }
  sim::Inertial& inertial = *model.links[0].inertial;
  const Eigen::Matrix3d R_LI = inertial.X_LI.linear();
  Eigen::Matrix3d I_L = R_LI * (mismatch.inertia_scale * inertial.I_I) * R_LI.transpose();
  const double m0 = inertial.mass_kg, m1 = mismatch.added_mass_kg;
  const Vec3 c0 = inertial.X_LI.translation(), c1 = mismatch.added_mass_position_B_m;
  const double m = m0 + m1;
  const Vec3 c = (m0 * c0 + m1 * c1) / m;
  auto parallel_axis = [](double mass, const Vec3& r) {
    return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  I_L += parallel_axis(m0, c0 - c) + parallel_axis(m1, c1 - c);
  inertial.mass_kg = m;
  inertial.X_LI = Eigen::Isometry3d::Identity();
  inertial.X_LI.translation() = c;
  inertial.I_I = I_L;
}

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

// Euler angles (paper) → ZYX roll, pitch, yaw of the URDF body in W.
Vec3 euler_world(const Vec3& eta_paper) { return {eta_paper[0], -eta_paper[1], -eta_paper[2]}; }

// A generalized moment in Euler coordinates (paper) → the moment on the body in W.
Vec3 moment_world(const Vec3& tau_eta, const Vec3& eta_paper) {
  const control::Mat3 Q = control::euler_rate_to_body_rate(eta_paper);
  const Vec3 moment_Bp = Q.transpose().partialPivLu().solve(tau_eta);  // τ_η = Qᵀ τ_B
  const control::Mat3 R_I_B = control::rotation_from_euler(eta_paper);
  return inertial_to_world(R_I_B * moment_Bp);
}

// Rotor numbers within the vehicle's rotors, stalled joints among its servos.
void check_fault_targets(const CoSimulationConfig& config, int rotor_count,
                         const std::vector<std::string>& servo_joints) {
  for (std::size_t i = 0; i < config.faults.size(); ++i) {
    const FaultSpec& f = config.faults[i];
    const std::string prefix = "faults[" + std::to_string(i) + "]";
    if (f.kind == FaultKind::rotor_thrust_loss && f.rotor > rotor_count) {
      throw std::invalid_argument(prefix + ".rotor = " + std::to_string(f.rotor) +
                                  ": expected 1.." + std::to_string(rotor_count) +
                                  " (the rotors of " + config.vehicle_path.string() + ")");
    }
    if (f.kind == FaultKind::servo_stall &&
        std::find(servo_joints.begin(), servo_joints.end(), f.joint) == servo_joints.end()) {
      std::string names;
      for (const auto& j : servo_joints) names += (names.empty() ? "" : ", ") + j;
      throw std::invalid_argument(prefix + ".joint = '" + f.joint + "': not a servo joint of " +
                                  config.vehicle_path.string() +
                                  " (servos: " + (names.empty() ? "none" : names) + ")");
    }
  }
}

bool finite(const BodyStateWorld& s) {
  return s.p_W_m.allFinite() && s.v_W_mps.allFinite() && s.q_W_B.coeffs().allFinite() &&
         s.omega_W_radps.allFinite();
}

}  // namespace

void ModelMismatch::validate() const {
  auto check = [](const char* field, double value, bool ok, const char* expected) {
    if (!ok) {
      throw std::invalid_argument(std::string("mismatch.") + field + " = " + std::to_string(value) +
                                  ": expected " + expected);
    }
  };
  check("added_mass_kg", added_mass_kg, std::isfinite(added_mass_kg) && added_mass_kg >= 0,
        "a finite value >= 0");
  check("inertia_scale", inertia_scale, std::isfinite(inertia_scale) && inertia_scale > 0,
        "a finite value > 0");
  check("thrust_coeff_scale", thrust_coeff_scale,
        std::isfinite(thrust_coeff_scale) && thrust_coeff_scale > 0, "a finite value > 0");
  check("drag_coeff_scale", drag_coeff_scale,
        std::isfinite(drag_coeff_scale) && drag_coeff_scale > 0, "a finite value > 0");
  if (!added_mass_position_B_m.allFinite()) {
    throw std::invalid_argument("mismatch.added_mass_position_B_m: expected finite numbers");
  }
}

void FailureLimits::validate() const {
  auto positive = [](const char* field, double value) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("failure.") + field + " = " + std::to_string(value) +
                                  ": expected a finite value > 0");
    }
  };
  positive("max_position_error_m", max_position_error_m);
  positive("max_tilt_rad", max_tilt_rad);
  positive("max_saturation_s", max_saturation_s);
  positive("airborne_reference_height_m", airborne_reference_height_m);
}

void CoSimulationConfig::validate() const {
  mismatch.validate();
  failure.validate();
  world.validate();
  if (!(physics_dt_s > 0) || !std::isfinite(physics_dt_s)) {
    throw std::invalid_argument("runtime.physics_dt_s = " + std::to_string(physics_dt_s) +
                                ": expected a finite value > 0");
  }
  const double ratio = controller.period_s / physics_dt_s;
  if (!(std::abs(ratio - std::round(ratio)) < 1e-9 * ratio) || std::round(ratio) < 1) {
    throw std::invalid_argument(
        "runtime.control_period_s = " + std::to_string(controller.period_s) +
        ": expected an integer multiple of runtime.physics_dt_s = " + std::to_string(physics_dt_s));
  }
  if (controller.delay_periods < 0) {
    throw std::invalid_argument(
        "runtime.delay_periods = " + std::to_string(controller.delay_periods) + ": expected >= 0");
  }
  if (servo_joint_targets_names.size() != servo_joint_targets.size()) {
    throw std::invalid_argument("arm targets: names and values differ in number");
  }
  auto positive = [](const char* field, double value) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                                  ": expected a finite value > 0");
    }
  };
  positive("arm_velocity_fraction", arm_velocity_fraction);
  if (arm_velocity_fraction > 1.0) {
    throw std::invalid_argument("arm_velocity_fraction = " + std::to_string(arm_velocity_fraction) +
                                ": expected a value in (0, 1]");
  }
  positive("arm_acceleration_radps2", arm_acceleration_radps2);
  positive("arm_kp_scale", arm_kp_scale);
  positive("arm_kd_scale", arm_kd_scale);
  positive("vehicle_speed_mps", vehicle_speed_mps);
  positive("vehicle_accel_mps2", vehicle_accel_mps2);
  positive("vehicle_yaw_rate_radps", vehicle_yaw_rate_radps);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    tasks[i].validate("tasks[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    objects[i].validate("objects[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < faults.size(); ++i)
    faults[i].validate("faults[" + std::to_string(i) + "]");
  fault_detection.validate();
  if (!grasp_object.empty()) {
    const auto it =
        std::find_if(objects.begin(), objects.end(),
                     [&](const sim::SceneObjectSpec& o) { return o.name == grasp_object; });
    if (it == objects.end() || it->mass_kg <= 0) {
      throw std::invalid_argument("grasp.object = '" + grasp_object +
                                  "': expected the name of a free object (mass_kg > 0) of objects");
    }
  }
}

// The controller stack behind one interface, on its own thread or inline.
class ControllerChannel {
 public:
  ControllerChannel(std::unique_ptr<ControllerStack> stack, bool threaded, HandoffMode mode,
                    int delay, int cpus, std::function<void(int)>* hook)
      : stack_(std::move(stack)), hook_(hook) {
    if (threaded) {
      worker_ = std::make_unique<LockstepWorker<ControlRequest, ControlResponse>>(
          [this](const ControlRequest& request) { return step(request); }, mode, delay + 1,
          kHandoffSpinIterations, cpus > 0 ? cpus : cpus_of_this_process());
    }
  }
  void submit(const ControlRequest& request) {
    if (worker_) {
      worker_->submit(request);
    } else {
      inline_.push_back(step(request));
    }
  }
  // A request follows shortly (see LockstepWorker::prepare).
  void prepare() {
    if (worker_) worker_->prepare();
  }
  int in_flight() const {
    return worker_ ? worker_->in_flight() : static_cast<int>(inline_.size());
  }
  ControlResponse receive() {
    if (worker_) return worker_->receive();
    ControlResponse r = inline_.front();
    inline_.pop_front();
    return r;
  }

 private:
  ControlResponse step(const ControlRequest& request) {
    if (*hook_) (*hook_)(request.period_index);
    return stack_->step(request);
  }
  std::unique_ptr<ControllerStack> stack_;
  std::function<void(int)>* hook_;
  std::deque<ControlResponse> inline_;
  std::unique_ptr<LockstepWorker<ControlRequest, ControlResponse>> worker_;
};

struct CoSimulation::Impl {
  CoSimulationConfig config;
  std::vector<std::unique_ptr<sim::Disturbance>> disturbances;
  std::unique_ptr<StateSensor> sensor;
  std::unique_ptr<sim::World> world;
  sim::Robot* robot = nullptr;
  std::unique_ptr<sim::RotorSet> rotors;
  std::unique_ptr<sim::ServoSet> servos;
  std::vector<std::string> joint_names;
  std::function<void(int)> hook;
  // Manipulation (tasks only).
  std::unique_ptr<sim::SceneObjects> objects;
  std::unique_ptr<sim::ArmKinematics> arm;
  std::unique_ptr<sim::GripperDrive> gripper;
  std::unique_ptr<sim::GraspMonitor> monitor;
  std::unique_ptr<TaskSequencer> sequencer;
  std::vector<int> arm_servo;  // servo index of each arm chain joint
};

CoSimulation::CoSimulation(const CoSimulationConfig& config,
                           std::vector<std::unique_ptr<sim::Disturbance>> disturbances,
                           std::unique_ptr<StateSensor> sensor)
    : impl_(std::make_unique<Impl>()) {
  config.validate();
  Impl& s = *impl_;
  s.config = config;
  s.disturbances = std::move(disturbances);
  s.sensor = std::move(sensor);

  sim::UrdfModel model = sim::parse_urdf_file(config.urdf_path);
  const sim::VehicleConfig vehicle = sim::load_vehicle_config(config.vehicle_path);
  sim::check_vehicle_config(vehicle, model);
  apply_mismatch(model, config.mismatch);

  s.world = std::make_unique<sim::World>(config.world);
  sim::RobotOptions options;
  options.X_WB.translation() = config.initial_position_W_m;
  options.X_WB.linear() =
      Eigen::AngleAxisd(config.initial_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.robot = &s.world->add_robot(std::move(model), options);

  std::vector<sim::RotorParams> rotor_params = vehicle.rotors;
  for (auto& r : rotor_params) {
    r.thrust_coeff_Ns2 *= config.mismatch.thrust_coeff_scale;
    r.drag_coeff_Nms2 *= config.mismatch.drag_coeff_scale;
  }
  s.rotors = std::make_unique<sim::RotorSet>(rotor_params, s.robot->model());
  std::vector<sim::ServoParams> servo_params = vehicle.servos;
  const bool manipulation = !config.tasks.empty();
  if (manipulation) {
    const sim::GripperDriveParams gripper_params;
    auto is_finger = [&](const sim::ServoParams& p) {
      return std::find(gripper_params.finger_joints.begin(), gripper_params.finger_joints.end(),
                       p.joint) != gripper_params.finger_joints.end();
    };
    const auto fingers = std::count_if(servo_params.begin(), servo_params.end(), is_finger);
    if (fingers == 2) {
      servo_params.erase(std::remove_if(servo_params.begin(), servo_params.end(), is_finger),
                         servo_params.end());
      for (const std::string& j : gripper_params.finger_joints) {
        s.robot->set_joint_position(s.robot->joint_index(j), gripper_params.open_position_m);
      }
      s.gripper = std::make_unique<sim::GripperDrive>(*s.robot, gripper_params);
    }
    for (sim::ServoParams& p : servo_params) {
      p.kp *= config.arm_kp_scale;
      p.kd *= config.arm_kd_scale;
    }
  }
  if (!servo_params.empty()) {
    s.servos = std::make_unique<sim::ServoSet>(servo_params, *s.robot);
    Eigen::VectorXd targets = Eigen::VectorXd::Zero(s.servos->size());
    for (int i = 0; i < s.servos->size(); ++i) {
      s.joint_names.push_back(s.servos->params(i).joint);
      for (std::size_t j = 0; j < config.servo_joint_targets_names.size(); ++j) {
        if (config.servo_joint_targets_names[j] == s.servos->params(i).joint) {
          targets[i] = config.servo_joint_targets[j];
          s.robot->set_joint_position(s.servos->joint_index(i), targets[i]);
        }
      }
    }
    s.servos->set_targets(targets);
    s.servos->refresh_effective_inertias(*s.robot);
  }
  for (const std::string& name : config.servo_joint_targets_names) {
    if (std::find(s.joint_names.begin(), s.joint_names.end(), name) == s.joint_names.end()) {
      std::string servos;
      for (const auto& j : s.joint_names) servos += (servos.empty() ? "" : ", ") + j;
      throw std::invalid_argument("robot.joint_targets: '" + name + "' is not a servo joint of " +
                                  config.vehicle_path.string() +
                                  " (servos: " + (servos.empty() ? "none" : servos) + ")");
    }
  }
  check_fault_targets(config, s.rotors->size(), s.joint_names);
  if (manipulation) {
    s.objects = std::make_unique<sim::SceneObjects>(*s.world);
    for (const sim::SceneObjectSpec& o : config.objects) s.objects->add(o);
    s.arm = std::make_unique<sim::ArmKinematics>(s.robot->model(), sim::pelican_arm_chain_spec());
    std::vector<sim::ServoParams> arm_servos;
    for (int i = 0; i < s.arm->size(); ++i) {
      const int joint = s.arm->model_joint(i);
      int found = -1;
      for (int j = 0; s.servos && j < s.servos->size(); ++j) {
        if (s.servos->joint_index(j) == joint) found = j;
      }
      if (found < 0) {
        throw std::invalid_argument(config.vehicle_path.string() + ": arm joint '" +
                                    s.robot->model().joints[joint].name +
                                    "' has no servo (tasks need every arm chain joint servoed)");
      }
      s.arm_servo.push_back(found);
      arm_servos.push_back(s.servos->params(found));
    }
    if (!config.grasp_object.empty()) {
      s.monitor = std::make_unique<sim::GraspMonitor>(*s.world, *s.robot, *s.objects,
                                                      s.objects->index(config.grasp_object));
    }
    SequencerConfig seq = config.sequencer;
    seq.control_period_s = config.controller.period_s;
    seq.arm_limits = motion_limits_from_servos(arm_servos, config.arm_velocity_fraction,
                                               config.arm_acceleration_radps2);
    s.sequencer = std::make_unique<TaskSequencer>(config.tasks, *s.arm, seq);
  }
  // A robot placed into the ground would be shot out of it by the contact solver.
  if (s.world->ground()) {
    for (int link = 0; link < s.robot->link_count(); ++link) {
      btVector3 lo, hi;
      const btMultiBodyLinkCollider& collider = s.robot->collider(link);
      const auto* shape = static_cast<const btCompoundShape*>(collider.getCollisionShape());
      shape->getAabb(collider.getWorldTransform(), lo, hi);
      if (shape->getNumChildShapes() > 0 && lo.z() < -0.005) {
        throw std::invalid_argument(
            "robot.initial_position_m: link '" + s.robot->model().links[link].name + "' starts " +
            std::to_string(-lo.z()) + " m below the ground (z = 0); raise the initial position");
      }
    }
  }
}

CoSimulation::~CoSimulation() = default;

const std::vector<std::string>& CoSimulation::logged_joint_names() const {
  return impl_->joint_names;
}

bool CoSimulation::logs_tool_position() const { return impl_->arm != nullptr; }

void CoSimulation::set_controller_hook(std::function<void(int)> hook) {
  impl_->hook = std::move(hook);
}

RunStatus CoSimulation::run(double duration_s, const ReferenceFunction& reference,
                            const RowSink& sink) {
  Impl& s = *impl_;
  const CoSimulationConfig& cfg = s.config;
  const double dt = cfg.physics_dt_s;
  const double T = cfg.controller.period_s;
  const int steps_per_period = static_cast<int>(std::lround(T / dt));
  const int delay = cfg.controller.delay_periods;
  const control::VehicleParams& nominal = cfg.controller.nominal;

  // Rotors start at the speed that holds the true vehicle in hover; the controller assumes the
  // nominal hover command until its first one arrives.
  const double true_mass_kg = s.robot->total_mass_kg();
  const double gravity = -cfg.world.gravity_W.z();
  const double rho = s.rotors->rotor(0).params().thrust_coeff_Ns2;
  const double hover_speed = std::sqrt(true_mass_kg * gravity / (s.rotors->size() * rho));
  s.rotors->reset(Eigen::VectorXd::Constant(s.rotors->size(), hover_speed));
  const double initial_thrust_N = nominal.mass_kg * nominal.gravity_mps2;

  BodyStateWorld truth = base_state(*s.robot);
  ControllerStackConfig stack_config = cfg.controller;
  stack_config.rotor_limits.min_speed_radps = s.rotors->rotor(0).params().min_speed_radps;
  stack_config.rotor_limits.max_speed_radps = s.rotors->rotor(0).params().max_speed_radps;
  auto stack =
      std::make_unique<ControllerStack>(stack_config, runtime::to_paper(truth), initial_thrust_N);
  const control::Vec4 initial_speeds = control::RotorMixer(nominal, stack_config.rotor_limits)
                                           .mix(initial_thrust_N, Vec3::Zero())
                                           .rotor_speeds_radps;
  ControllerChannel channel(std::move(stack), cfg.controller_thread, cfg.handoff, delay, cfg.cpus,
                            &s.hook);

  GroundTruthWrench ground_truth(nominal);
  RunStatus status;
  Eigen::VectorXd rotor_command = initial_speeds;
  double acting_thrust = initial_thrust_N;
  Vec3 acting_torque = Vec3::Zero();
  std::deque<LogRow> pending;  // rows waiting for their estimate (compute delay)
  double saturated_since_s = -1.0;
  std::vector<double> rotor_speeds(static_cast<std::size_t>(s.rotors->size()));
  std::optional<control::Vec6> truth_last_period;

  const int periods = static_cast<int>(std::floor(duration_s / T + 1e-9));
  // Faults (runtime/fault_injection.hpp) and the detectors (runtime/fault_detection.hpp).
  SensorFaults sensor_faults(cfg.faults, cfg.fault_sensors, cfg.fault_seed);
  FaultDetector detector(cfg.fault_detection, T, nominal_sensor_noise(cfg.fault_sensors),
                         nominal.arm_length_m, s.joint_names);
  std::vector<const FaultSpec*> rotor_faults, stall_faults;
  for (const FaultSpec& f : cfg.faults) {
    if (f.kind == FaultKind::rotor_thrust_loss) rotor_faults.push_back(&f);
    if (f.kind == FaultKind::servo_stall) stall_faults.push_back(&f);
  }
  std::vector<std::optional<double>> stall_hold(stall_faults.size());  // held position per stall
  Eigen::VectorXd commanded_targets = s.servos ? s.servos->targets() : Eigen::VectorXd();
  auto servo_of = [&](const std::string& joint) {
    return static_cast<int>(std::find(s.joint_names.begin(), s.joint_names.end(), joint) -
                            s.joint_names.begin());
  };
  // The servos' commanded targets, then the stalled ones held; the detector sees both.
  auto step_servo_faults = [&](double t_s) {
    if (!s.servos) return;
    commanded_targets = s.servos->targets();
    Eigen::VectorXd q(s.servos->size()), qd(s.servos->size());
    for (int i = 0; i < s.servos->size(); ++i) {
      q[i] = s.robot->joint_position(s.servos->joint_index(i));
      qd[i] = s.robot->joint_velocity(s.servos->joint_index(i));
    }
    for (std::size_t f = 0; f < stall_faults.size(); ++f) {
      const int i = servo_of(stall_faults[f]->joint);
      if (!stall_faults[f]->active(t_s)) {
        stall_hold[f].reset();
        continue;
      }
      if (!stall_hold[f]) stall_hold[f] = q[i];
      s.servos->set_target(i, *stall_hold[f]);
    }
    detector.observe_servos(t_s, commanded_targets, q, qd);
  };
  auto rotor_efficiencies = [&](double t_s) {
    for (int r = 0; r < s.rotors->size(); ++r) {
      double efficiency = 1.0;
      for (const FaultSpec* f : rotor_faults) {
        if (f->rotor == r + 1 && f->active(t_s)) efficiency *= f->remaining_fraction;
      }
      s.rotors->set_efficiency(r, efficiency);
    }
  };
  // Tasks: the move to the sequencer's vehicle goal (x, y, z, yaw), once there is one.
  std::optional<JointTrajectory> goal_move;
  JointMotionLimits goal_limits;
  goal_limits.velocity_max = Eigen::Vector4d(cfg.vehicle_speed_mps, cfg.vehicle_speed_mps,
                                             cfg.vehicle_speed_mps, cfg.vehicle_yaw_rate_radps);
  goal_limits.acceleration_max =
      Eigen::Vector4d(cfg.vehicle_accel_mps2, cfg.vehicle_accel_mps2, cfg.vehicle_accel_mps2,
                      cfg.vehicle_yaw_rate_radps);
  ReferenceWorld last_ref;
  bool k_reference_valid = false;
  std::optional<Eigen::Vector3d> grasp_offset_T;
  auto current_reference = [&](double t_s) {
    if (!goal_move) return reference(t_s);
    const JointTrajectorySample g = goal_move->sample(t_s);
    ReferenceWorld r;
    r.p_W_m = g.q.head<3>();
    r.v_W_mps = g.qd.head<3>();
    r.a_W_mps2 = g.qdd.head<3>();
    r.yaw_rad = g.q[3];
    r.yaw_rate_radps = g.qd[3];
    r.yaw_accel_radps2 = g.qdd[3];
    return r;
  };
  auto step_tasks = [&](double t_s) {
    TaskObservation obs;
    obs.t_s = t_s;
    obs.X_WB = s.robot->base_pose_W();
    obs.v_WB_mps = s.robot->base_linear_velocity_W();
    obs.q_arm.resize(s.arm->size());
    for (int i = 0; i < s.arm->size(); ++i) {
      obs.q_arm[i] = s.robot->joint_position(s.arm->model_joint(i));
    }
    if (s.monitor) {
      obs.grasped = s.monitor->status().grasped;
      obs.object_contact = s.monitor->status().any_contact;
      if (obs.grasped) {
        const Eigen::Vector3d p_T = s.monitor->status().p_object_T_m;
        if (!grasp_offset_T) {
          grasp_offset_T = p_T;
          status.max_grasp_drift_m = 0.0;
        }
        status.max_grasp_drift_m =
            std::max(status.max_grasp_drift_m, (p_T - *grasp_offset_T).norm());
      }
    }
    obs.landed = t_s > 0 && !sim::links_touching_ground(*s.world, *s.robot).empty();
    const TaskCommand cmd = s.sequencer->step(obs);
    Eigen::VectorXd targets = s.servos->targets();
    for (int i = 0; i < s.arm->size(); ++i) targets[s.arm_servo[i]] = cmd.arm_targets_rad[i];
    s.servos->set_targets(targets);
    if (s.gripper) {
      if (cmd.grip_force_N > 0.0) {
        s.gripper->close(cmd.grip_force_N);
      } else {
        s.gripper->open();
      }
    }
    if (s.monitor && cmd.attach_request && cfg.use_attachment) s.monitor->attach(dt);
    if (s.monitor && cmd.release_request) s.monitor->release();
    if (cmd.vehicle_goal_changed) {
      const ReferenceWorld from = k_reference_valid ? last_ref : reference(t_s);
      Eigen::Vector4d q0, q1;
      q0 << from.p_W_m, from.yaw_rad;
      q1 << cmd.vehicle_goal_W,
          from.yaw_rad + control::wrap_to_pi(cmd.vehicle_yaw_rad - from.yaw_rad);
      goal_move = JointTrajectory::rest_to_rest(q0, q1, goal_limits, t_s, T);
    }
  };
  auto emit = [&](const ControlResponse& response) {
    LogRow row = pending.front();
    pending.pop_front();
    const control::Vec3 eta_paper(row.eta_W_rad[0], -row.eta_W_rad[1], -row.eta_W_rad[2]);
    row.estimate_paper = response.wrench_estimate;
    row.f_hat_W_N = inertial_to_world(response.wrench_estimate.head<3>());
    row.tau_hat_W_Nm = moment_world(response.wrench_estimate.tail<3>(), eta_paper);
    row.eta_d_W_rad = euler_world(response.controller.eta_d_rad);
    // The true attitude against the desired one (the controller's own e_η uses the measured one).
    control::Vec3 e_eta = eta_paper - response.controller.eta_d_rad;
    e_eta[2] = control::wrap_to_pi(e_eta[2]);
    row.e_eta_norm_rad = e_eta.norm();
    row.rotor_cmd_radps = response.rotor_speed_cmd_radps;
    row.thrust_cmd_N = response.thrust_cmd_N;
    row.mixer_saturated = response.mixer.saturated;
    detector.observe_estimate(row.t_s, response.wrench_estimate);
    sink(row);
  };

  for (int k = 0; k <= periods; ++k) {
    const double t_k = k * T;
    truth = base_state(*s.robot);
    const BodyStatePaper truth_paper = runtime::to_paper(truth);
    if (k > 0) truth_last_period = ground_truth.end_period(truth_paper);

    // The servos get their commanded targets back before the tasks update them.
    if (s.servos && !stall_faults.empty()) s.servos->set_targets(commanded_targets);
    if (s.sequencer) step_tasks(t_k);
    step_servo_faults(t_k);
    // Failure checks on the state at t_k.
    const ReferenceWorld ref = current_reference(t_k);
    last_ref = ref;
    k_reference_valid = true;
    const double position_error = (truth.p_W_m - ref.p_W_m).norm();
    std::vector<int> touching;
    const double tilt = std::acos(std::clamp(truth.q_W_B.toRotationMatrix()(2, 2), -1.0, 1.0));
    if (!finite(truth)) {
      status.status = "nan";
      status.reason = "non-finite vehicle state at t = " + std::to_string(t_k) + " s";
    } else if (position_error > cfg.failure.max_position_error_m) {
      status.status = "diverged";
      status.reason = "position error " + std::to_string(position_error) + " m exceeds " +
                      std::to_string(cfg.failure.max_position_error_m) +
                      " m at t = " + std::to_string(t_k) + " s";
    } else if (tilt > cfg.failure.max_tilt_rad) {
      status.status = "diverged";
      status.reason = "tilt " + std::to_string(tilt) + " rad exceeds " +
                      std::to_string(cfg.failure.max_tilt_rad) +
                      " rad at t = " + std::to_string(t_k) + " s";
    } else if (ref.p_W_m.z() - truth.p_W_m.z() > cfg.failure.airborne_reference_height_m &&
               !(touching = sim::links_touching_ground(*s.world, *s.robot)).empty()) {
      status.status = "crashed";
      status.reason = "link '" + s.robot->model().links[touching.front()].name +
                      "' hit the ground at t = " + std::to_string(t_k) + " s, " +
                      std::to_string(ref.p_W_m.z() - truth.p_W_m.z()) + " m below the reference";
    } else if (saturated_since_s >= 0 && t_k - saturated_since_s > cfg.failure.max_saturation_s) {
      status.status = "saturated";
      status.reason =
          "rotors saturated without a break since t = " + std::to_string(saturated_since_s) + " s";
    }
    if (status.status != "ok" || k == periods) {
      status.sim_time_s = t_k;
      break;
    }

    // 1. Sample and hand over to the controller thread.
    SampleFreshness freshness;
    const BodyStateWorld measured =
        sensor_faults.apply(t_k, s.sensor ? s.sensor->measure(t_k, truth) : truth, freshness);
    detector.observe_sample(t_k, measured, freshness);
    ControlRequest request;
    request.period_index = k;
    request.measured = runtime::to_paper(measured);
    request.reference = to_paper(ref);
    channel.submit(request);

    LogRow row;
    row.t_s = t_k;
    row.p_W_m = truth.p_W_m;
    row.p_d_W_m = ref.p_W_m;
    row.eta_W_rad = euler_world(truth_paper.eta_rad);
    row.e_p_norm_m = position_error;
    if (truth_last_period) {
      row.truth_paper = *truth_last_period;
      row.f_true_W_N = inertial_to_world(truth_last_period->head<3>());
      row.tau_true_W_Nm = moment_world(truth_last_period->tail<3>(), truth_paper.eta_rad);
    }
    row.rotor_applied_radps = s.rotors->speeds_radps();
    if (s.servos) {
      for (int i = 0; i < s.servos->size(); ++i) {
        row.joint_q.push_back(s.robot->joint_position(s.servos->joint_index(i)));
        row.joint_tau.push_back(s.servos->applied_torques()[i]);
      }
    }
    if (s.arm) {
      Eigen::VectorXd q_arm(s.arm->size());
      for (int i = 0; i < s.arm->size(); ++i) {
        q_arm[i] = s.robot->joint_position(s.arm->model_joint(i));
      }
      row.p_tool_W_m = s.robot->base_pose_W() * s.arm->tool_position_B(q_arm);
    }
    pending.push_back(std::move(row));

    // 2. The command for [t_k, t_{k+1}): the response to request k − d.
    if (channel.in_flight() > delay) {
      const ControlResponse response = channel.receive();
      rotor_command = response.rotor_speed_cmd_radps;
      acting_thrust = response.thrust_cmd_N;
      acting_torque = response.torque_cmd_B_Nm;
      if (response.mixer.saturated) {
        if (saturated_since_s < 0) saturated_since_s = t_k;
        ++status.saturated_periods;
      } else {
        saturated_since_s = -1.0;
      }
      emit(response);
    }
    ground_truth.begin_period(truth_paper, acting_thrust, acting_torque);

    // 3. Physics over the period.
    for (int i = 0; i < steps_per_period; ++i) {
      // Without compute delay the next sample waits for the controller at once: wake it a step
      // ahead so that its wake-up overlaps the last physics step.
      if (delay == 0 && i == steps_per_period - kPrepareStepsAhead) channel.prepare();
      const BodyStateWorld state = i == 0 ? truth : base_state(*s.robot);
      ground_truth.add_step(i == 0 ? truth_paper : runtime::to_paper(state), dt);
      if (!rotor_faults.empty()) rotor_efficiencies(t_k + i * dt);
      s.rotors->step(rotor_command, dt);
      s.rotors->apply(*s.robot);
      if (s.servos) s.servos->apply(*s.robot, dt);
      if (s.gripper) s.gripper->apply(*s.robot, dt);
      if (!s.disturbances.empty()) {
        const Eigen::VectorXd speeds = s.rotors->speeds_radps();
        for (std::size_t r = 0; r < rotor_speeds.size(); ++r) rotor_speeds[r] = speeds[int(r)];
        const sim::VehicleState vehicle = disturbance_state(state);
        sim::Wrench total;
        for (auto& d : s.disturbances) total += d->wrench(t_k + i * dt, vehicle, rotor_speeds);
        s.robot->apply_force_W(0, total.force_W_N, state.p_W_m);
        s.robot->apply_torque_W(0, total.torque_W_Nm);
      }
      s.world->step(dt);
      // Its status is read once per period (the tasks, the attachment) and holds no memory of
      // earlier steps, so it is refreshed after the period's last step only.
      if (s.monitor && i == steps_per_period - 1) s.monitor->update(dt);
    }
    ++status.periods;
  }
  // Rows whose estimate is still in the pipeline get it now.
  while (channel.in_flight() > 0) emit(channel.receive());
  status.fault_events = detector.events();
  status.faults = match_faults(cfg.faults, status.fault_events, cfg.fault_detection);
  if (s.sequencer) {
    status.tasks = s.sequencer->records();
    status.tasks_ok = s.sequencer->succeeded();
  }
  if (s.monitor) status.object_final_p_W_m = s.objects->pose_W(s.monitor->object()).translation();
  return status;
}

}  // namespace aerowrench::runtime
