#pragma once
// Faults injected into a run (docs/scenario.md "faults"), as plain data, and the stages that
// apply them: SensorFaults on the measured state, ActuatorFaults on the rotors and servos:
//  - rotor_thrust_loss: rotor `rotor` (1-based, the vehicle file's order) keeps
//    remaining_fraction η of its thrust AND of its reaction torque (sim::Rotor::set_efficiency)
//    over [start_s, end_s), checked every physics step. The controller is not told.
//  - servo_stall: over [start_s, end_s) the servo ignores its commanded target and holds the
//    position the joint had at the first control period of the fault (its target is set to that
//    position: a stuck servo that keeps its position loop on the old set point; the PD holds it
//    against the load, |Δq| is the load change over kp). At end_s the commanded target returns.
//  - sensor_dropout: over [start_s, end_s) no message of that sensor arrives; the controller
//    keeps the last value it received (the sample is marked not fresh).
//  - sensor_freeze: over [start_s, end_s) the sensor keeps sending (fresh messages) the last
//    value it sent before start_s: stuck.
//  - noise_burst: over [start_s, end_s) the sensor's noise std is noise_scale × σ, σ the
//    configured std of each channel (motion capture position and velocity, IMU attitude and
//    rate); where that is 0 (noise-free sensors) σ is the sensor's default std
//    (MotionCaptureParams{}, ImuParams{}). Implemented as extra white noise of std
//    σ·√(noise_scale² − 1) on each sample, from the fault's own random stream
//    sim::make_stream(seed, "fault.noise_burst", index) (other streams are unchanged).
// A fault is active at t when start_s − 1 ns ≤ t < end_s − 1 ns.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/sensor_suite.hpp"
#include "runtime/state_sensor.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/robot.hpp"
#include "sim/random.hpp"

namespace aerowrench::runtime {

enum class FaultKind { rotor_thrust_loss, sensor_dropout, sensor_freeze, noise_burst, servo_stall };
enum class FaultSensor { motion_capture, imu };

std::string_view to_string(FaultKind kind);
std::string_view to_string(FaultSensor sensor);

struct FaultSpec {
  FaultKind kind = FaultKind::rotor_thrust_loss;
  int rotor = 1;                    // rotor_thrust_loss: 1 .. rotor count
  double remaining_fraction = 0.0;  // rotor_thrust_loss: η in [0, 1] (0: all thrust lost)
  FaultSensor sensor = FaultSensor::motion_capture;  // sensor_dropout, sensor_freeze, noise_burst
  double noise_scale = 10.0;                         // noise_burst: > 1
  std::string joint;                                 // servo_stall: a servo joint
  double start_s = 0.0;                              // [s], >= 0
  double end_s = std::numeric_limits<double>::infinity();  // [s], > start_s (inf: to the end)

  bool active(double t_s) const { return t_s >= start_s - 1e-9 && t_s < end_s - 1e-9; }
  // "rotor 1", "motion_capture", "imu" or the joint name.
  std::string target() const;
  // Throws std::invalid_argument naming `prefix`.field, its value and what was expected (the
  // rotor count and the joint names are checked by the co-simulation against the vehicle).
  void validate(std::string_view prefix) const;
};

// A sensor fault stage's view of one control period's sample, per sensor.
struct SampleFreshness {
  bool motion_capture = true;  // a new motion capture message arrived this period
  bool imu = true;             // a new IMU message arrived this period
};

// Applies the sensor faults of a list to the measured state, once per control period.
class SensorFaults {
 public:
  // `sensors`: the configured sensors (the σ of a burst); `seed`: the run's seed.
  SensorFaults(const std::vector<FaultSpec>& faults, const SensorSuiteParams& sensors,
               std::uint64_t seed);

  // The measurement the controller gets at t_s [s] from the sensors' `measured`; `freshness`
  // receives which sensors delivered a new message. Call with t_s increasing.
  BodyStateWorld apply(double t_s, const BodyStateWorld& measured, SampleFreshness& freshness);

  // The per-channel nominal std [m, m/s, rad, rad/s] used for bursts and detection.
  const MotionCaptureParams& motion_capture_noise() const { return mocap_noise_; }
  const ImuParams& imu_noise() const { return imu_noise_; }

 private:
  struct Burst {
    FaultSpec spec;
    sim::Rng rng;
  };
  std::vector<FaultSpec> faults_;
  std::vector<Burst> bursts_;
  MotionCaptureParams mocap_noise_;
  ImuParams imu_noise_;
  bool has_last_ = false;
  BodyStateWorld last_;  // what the controller got last period
};

// What the servos were asked for and did at one control period (for the fault detector).
struct ServoObservation {
  Eigen::VectorXd commanded;  // targets before any stall [rad or m]
  Eigen::VectorXd q;          // joint positions [rad or m]
  Eigen::VectorXd qd;         // joint velocities [rad/s or m/s]
};

// Applies the rotor_thrust_loss and servo_stall faults of a list.
class ActuatorFaults {
 public:
  // servo_joints: the servos' joints, in ServoSet order.
  ActuatorFaults(const std::vector<FaultSpec>& faults, std::vector<std::string> servo_joints);

  bool has_rotor_faults() const { return !rotor_faults_.empty(); }
  bool has_servo_stalls() const { return !stall_faults_.empty(); }

  // Every physics step at t_s: each rotor's efficiency is the product of the remaining
  // fractions of its active faults (1 without one).
  void apply_rotor_faults(double t_s, sim::RotorSet& rotors) const;
  // At a period's start, before anything sets new targets: the servos get back the targets
  // they were commanded (stalls held them elsewhere over the last period).
  void restore_commanded_targets(sim::ServoSet& servos) const;
  // After the period's targets are set at t_s: remembers them as commanded, then holds each
  // stalled joint where it was at the fault's first period. Returns what the detector sees.
  ServoObservation stall_servos(double t_s, sim::ServoSet& servos, const sim::Robot& robot);

 private:
  std::vector<const FaultSpec*> rotor_faults_;
  std::vector<const FaultSpec*> stall_faults_;
  std::vector<int> stall_servo_;                   // servo index of each stall fault
  std::vector<std::optional<double>> stall_hold_;  // held position per stall fault
  Eigen::VectorXd commanded_targets_;
};

// The configured std where it is > 0, else the sensor's default std (per component).
SensorSuiteParams nominal_sensor_noise(const SensorSuiteParams& sensors);

}  // namespace aerowrench::runtime
