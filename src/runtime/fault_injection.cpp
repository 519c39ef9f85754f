#include "runtime/fault_injection.hpp"

namespace aerowrench::runtime {
namespace {

Vec3 or_default(const Vec3& configured, const Vec3& fallback) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = configured[i] > 0 ? configured[i] : fallback[i];
  return out;
}

}  // namespace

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

FaultEffects::FaultEffects(const FaultList& faults, const SensorSuiteParams& sensors,
                           std::uint64_t seed, std::vector<std::string> servo_joints) {
  FaultRun run;
  run.seed = seed;
  run.noise = nominal_sensor_noise(sensors);
  run.servo_joints = std::move(servo_joints);
  for (std::size_t i = 0; i < faults.size(); ++i) {
    run.index = i;
    effects_.push_back(faults[i]->start(run));
    FaultEffect* effect = effects_.back().get();
    if (effect->acts_on_rotors()) rotor_effects_.push_back(effect);
    if (effect->acts_on_servos()) servo_effects_.push_back(effect);
  }
}

BodyStateWorld FaultEffects::apply_to_sample(double t_s, const BodyStateWorld& measured,
                                             SampleFreshness& freshness) {
  freshness = SampleFreshness{};
  BodyStateWorld out = measured;
  for (auto& effect : effects_) effect->corrupt_sample(t_s, out);
  if (has_last_) {
    for (const auto& effect : effects_) effect->hold_sample(t_s, last_, out, freshness);
  }
  last_ = out;
  has_last_ = true;
  return out;
}

void FaultEffects::apply_to_rotors(double t_s, sim::RotorSet& rotors) const {
  for (int r = 0; r < rotors.size(); ++r) {
    double efficiency = 1.0;
    for (const FaultEffect* effect : rotor_effects_) efficiency *= effect->rotor_efficiency(t_s, r);
    rotors.set_efficiency(r, efficiency);
  }
}

void FaultEffects::restore_commanded_targets(sim::ServoSet& servos) const {
  if (commanded_targets_.size() > 0) servos.set_targets(commanded_targets_);
}

ServoObservation FaultEffects::apply_to_servos(double t_s, sim::ServoSet& servos,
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
  for (FaultEffect* effect : servo_effects_) effect->hold_servos(t_s, seen.q, servos);
  return seen;
}

}  // namespace aerowrench::runtime
