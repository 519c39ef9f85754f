#include "runtime/fault_injection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "check/parameter_check.hpp"
#include "runtime/sensor_noise.hpp"

namespace aerowrench::runtime {
namespace {

Vec3 or_default(const Vec3& configured, const Vec3& fallback) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = configured[i] > 0 ? configured[i] : fallback[i];
  return out;
}

bool is_sensor_fault(FaultKind kind) {
  return kind == FaultKind::sensor_dropout || kind == FaultKind::sensor_freeze ||
         kind == FaultKind::noise_burst;
}

}  // namespace

std::string_view to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::rotor_thrust_loss:
      return "rotor_thrust_loss";
    case FaultKind::sensor_dropout:
      return "sensor_dropout";
    case FaultKind::sensor_freeze:
      return "sensor_freeze";
    case FaultKind::noise_burst:
      return "noise_burst";
    case FaultKind::servo_stall:
      return "servo_stall";
  }
  return "unknown";
}

std::string_view to_string(FaultSensor sensor) {
  return sensor == FaultSensor::imu ? "imu" : "motion_capture";
}

std::string FaultSpec::target() const {
  if (kind == FaultKind::rotor_thrust_loss) return "rotor " + std::to_string(rotor);
  if (kind == FaultKind::servo_stall) return joint;
  return std::string(to_string(sensor));
}

void FaultSpec::validate(std::string_view prefix) const {
  check::require_non_negative(check::field(prefix, "start_s"), start_s);
  if (!(end_s > start_s)) {
    throw std::invalid_argument(check::field(prefix, "end_s") + " = " + std::to_string(end_s) +
                                ": expected a time after start_s = " + std::to_string(start_s) +
                                " s (for duration_s: a value > 0)");
  }
  if (kind == FaultKind::rotor_thrust_loss) {
    if (rotor < 1) {
      throw std::invalid_argument(check::field(prefix, "rotor") + " = " + std::to_string(rotor) +
                                  ": expected a rotor number >= 1 (the vehicle file's order)");
    }
    check::require_in_closed_range(check::field(prefix, "remaining_fraction"), remaining_fraction,
                                   0.0, 1.0);
  }
  if (kind == FaultKind::noise_burst) {
    check::require_greater_than(check::field(prefix, "noise_scale"), noise_scale, 1.0);
    check::require_finite(check::field(prefix, "noise_scale"), noise_scale);
  }
  if (kind == FaultKind::servo_stall && joint.empty()) {
    throw std::invalid_argument(check::field(prefix, "joint") + ": expected a servo joint name");
  }
}

SensorSuiteParams nominal_sensor_noise(const SensorSuiteParams& sensors) {
  const MotionCaptureParams mocap_default;
  const ImuParams imu_default;
  SensorSuiteParams out = sensors;
  const bool free = sensors.noise_free;
  auto pick = [free](const Vec3& configured, const Vec3& fallback) {
    return free ? fallback : or_default(configured, fallback);
  };
  out.motion_capture.position_noise_std_m =
      pick(sensors.motion_capture.position_noise_std_m, mocap_default.position_noise_std_m);
  out.motion_capture.velocity_noise_std_mps =
      pick(sensors.motion_capture.velocity_noise_std_mps, mocap_default.velocity_noise_std_mps);
  out.imu.attitude_noise_std_rad =
      pick(sensors.imu.attitude_noise_std_rad, imu_default.attitude_noise_std_rad);
  out.imu.rate_noise_std_radps =
      pick(sensors.imu.rate_noise_std_radps, imu_default.rate_noise_std_radps);
  return out;
}

SensorFaults::SensorFaults(const std::vector<FaultSpec>& faults, const SensorSuiteParams& sensors,
                           std::uint64_t seed) {
  const SensorSuiteParams nominal = nominal_sensor_noise(sensors);
  mocap_noise_ = nominal.motion_capture;
  imu_noise_ = nominal.imu;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    if (!is_sensor_fault(faults[i].kind)) continue;
    faults_.push_back(faults[i]);
    if (faults[i].kind == FaultKind::noise_burst) {
      bursts_.push_back({faults[i], sim::make_stream(seed, "fault.noise_burst", i)});
    }
  }
}

BodyStateWorld SensorFaults::apply(double t_s, const BodyStateWorld& measured,
                                   SampleFreshness& freshness) {
  freshness = SampleFreshness{};
  BodyStateWorld out = measured;
  for (Burst& b : bursts_) {
    if (!b.spec.active(t_s)) continue;
    const double extra = std::sqrt(b.spec.noise_scale * b.spec.noise_scale - 1.0);
    if (b.spec.sensor == FaultSensor::motion_capture) {
      out.p_W_m += gaussian_noise(b.rng, extra * mocap_noise_.position_noise_std_m);
      out.v_W_mps += gaussian_noise(b.rng, extra * mocap_noise_.velocity_noise_std_mps);
    } else {
      const Vec3 omega_B = out.q_W_B.conjugate() * out.omega_W_radps;
      out.q_W_B = out.q_W_B * rotation_from_vector(
                                  gaussian_noise(b.rng, extra * imu_noise_.attitude_noise_std_rad));
      out.omega_W_radps =
          out.q_W_B * (omega_B + gaussian_noise(b.rng, extra * imu_noise_.rate_noise_std_radps));
    }
  }
  for (const FaultSpec& f : faults_) {
    if (f.kind == FaultKind::noise_burst || !f.active(t_s) || !has_last_) continue;
    const bool dropout = f.kind == FaultKind::sensor_dropout;
    if (f.sensor == FaultSensor::motion_capture) {
      out.p_W_m = last_.p_W_m;
      out.v_W_mps = last_.v_W_mps;
      if (dropout) freshness.motion_capture = false;
    } else {
      out.q_W_B = last_.q_W_B;
      out.omega_W_radps = last_.omega_W_radps;
      if (dropout) freshness.imu = false;
    }
  }
  last_ = out;
  has_last_ = true;
  return out;
}

ActuatorFaults::ActuatorFaults(const std::vector<FaultSpec>& faults,
                               std::vector<std::string> servo_joints) {
  for (const FaultSpec& f : faults) {
    if (f.kind == FaultKind::rotor_thrust_loss) rotor_faults_.push_back(&f);
    if (f.kind == FaultKind::servo_stall) {
      stall_faults_.push_back(&f);
      stall_servo_.push_back(static_cast<int>(
          std::find(servo_joints.begin(), servo_joints.end(), f.joint) - servo_joints.begin()));
    }
  }
  stall_hold_.resize(stall_faults_.size());
}

void ActuatorFaults::apply_rotor_faults(double t_s, sim::RotorSet& rotors) const {
  for (int r = 0; r < rotors.size(); ++r) {
    double efficiency = 1.0;
    for (const FaultSpec* f : rotor_faults_) {
      if (f->rotor == r + 1 && f->active(t_s)) efficiency *= f->remaining_fraction;
    }
    rotors.set_efficiency(r, efficiency);
  }
}

void ActuatorFaults::restore_commanded_targets(sim::ServoSet& servos) const {
  if (commanded_targets_.size() > 0) servos.set_targets(commanded_targets_);
}

ServoObservation ActuatorFaults::stall_servos(double t_s, sim::ServoSet& servos,
                                              const sim::Robot& robot) {
  ServoObservation seen;
  commanded_targets_ = servos.targets();
  seen.commanded = commanded_targets_;
  seen.q.resize(servos.size());
  seen.qd.resize(servos.size());
  for (int i = 0; i < servos.size(); ++i) {
    seen.q[i] = robot.joint_position(servos.joint_index(i));
    seen.qd[i] = robot.joint_velocity(servos.joint_index(i));
  }
  for (std::size_t f = 0; f < stall_faults_.size(); ++f) {
    if (!stall_faults_[f]->active(t_s)) {
      stall_hold_[f].reset();
      continue;
    }
    if (!stall_hold_[f]) stall_hold_[f] = seen.q[stall_servo_[f]];
    servos.set_target(stall_servo_[f], *stall_hold_[f]);
  }
  return seen;
}

}  // namespace aerowrench::runtime
