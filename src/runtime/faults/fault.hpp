#pragma once
// One injected fault (docs/scenario.md "faults"): what the scenario says (Fault, immutable, shared
// by the copies of a run's config) and what a run applies (FaultEffect, started from it per run,
// holding the run's state: a random stream, a held position). The period loop of
// runtime/co_simulation.cpp calls every effect's hooks through runtime/fault_injection.hpp's
// FaultEffects; a hook that a type does not override does nothing.
//
// Adding a fault type takes: a Fault and its FaultEffect in a file pair of their own under
// src/runtime/faults/ (its keys as fields with their units, its checks, the hooks it overrides,
// the detector that watches for it); its reader, src/experiment/fault_type_<name>.cpp; one
// registration line in src/experiment/fault_types.cpp (experiment/fault_types.hpp lists the
// steps).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/sensor_suite.hpp"
#include "runtime/state_sensor.hpp"
#include "sim/actuators/servo_model.hpp"

namespace aerowrench::runtime {

// The runtime's detectors (runtime/fault_detection.hpp), each named after the fault kind it
// looks for (summary.json "fault_events" kind).
enum class DetectorKind {
  rotor_thrust_loss,
  sensor_dropout,
  sensor_freeze,
  noise_burst,
  servo_stall
};
std::string_view to_string(DetectorKind kind);

// A sensor fault stage's view of one control period's sample, per sensor.
struct SampleFreshness {
  bool motion_capture = true;  // a new motion capture message arrived this period
  bool imu = true;             // a new IMU message arrived this period
};

// What a fault's targets are checked against: the vehicle of the run.
struct FaultVehicle {
  int rotor_count = 0;
  std::vector<std::string> servo_joints;  // in ServoSet order
  std::filesystem::path vehicle_path;     // named in the errors
};

// What a fault's effect is started with, once per run.
struct FaultRun {
  std::size_t index = 0;    // the fault's position in the run's list (names its random stream)
  std::uint64_t seed = 1;   // the run's seed
  SensorSuiteParams noise;  // nominal_sensor_noise() of the run's sensors: a burst's σ
  std::vector<std::string> servo_joints;  // the servos' joints, in ServoSet order
};

// A fault's part in one run. The hooks are called in the order of the run's list.
class FaultEffect {
 public:
  virtual ~FaultEffect() = default;

  // Once per control period at t_s [s], on the sensors' measurement: first every effect's
  // corrupt_sample (what the sensor measures: noise), then, from the second period on, every
  // effect's hold_sample (what arrives: `last` is what the controller got the period before).
  virtual void corrupt_sample(double /*t_s*/, BodyStateWorld& /*sample*/) {}
  virtual void hold_sample(double /*t_s*/, const BodyStateWorld& /*last*/,
                           BodyStateWorld& /*sample*/, SampleFreshness& /*fresh*/) const {}

  // Every physics step at t_s [s], when some effect of the run acts_on_rotors(): rotor i's
  // (0-based) efficiency is the product of every effect's factor (1 without a fault).
  virtual bool acts_on_rotors() const { return false; }
  virtual double rotor_efficiency(double /*t_s*/, int /*rotor*/) const { return 1.0; }

  // Once per control period at t_s [s], when some effect of the run acts_on_servos(): the
  // servos got back their commanded targets at the period's start and the period's targets are
  // set; `q` holds the joint positions [rad or m] in ServoSet order.
  virtual bool acts_on_servos() const { return false; }
  virtual void hold_servos(double /*t_s*/, const Eigen::VectorXd& /*q*/,
                           sim::ServoSet& /*servos*/) {}
};

class Fault {
 public:
  virtual ~Fault() = default;

  double start_s = 0.0;                                    // [s], >= 0
  double end_s = std::numeric_limits<double>::infinity();  // [s], > start_s (inf: to the end)

  // Active at t when start_s − 1 ns ≤ t < end_s − 1 ns.
  bool active(double t_s) const { return t_s >= start_s - 1e-9 && t_s < end_s - 1e-9; }

  // The scenario's `kind:` (summary.json "faults" kind).
  virtual std::string_view kind() const = 0;
  // What fails: "rotor 1", "motion_capture", "imu" or the joint name (as FaultEvent::target).
  virtual std::string target() const = 0;
  // The detector whose events on target() report this fault; none: never detected.
  virtual std::optional<DetectorKind> detector() const = 0;

  // Throws std::invalid_argument naming `prefix`.field, its value and what was expected: the
  // window, then the type's own fields (check_params).
  void validate(std::string_view prefix) const;
  // Throws std::invalid_argument, named as validate(), when a target is not on the vehicle.
  virtual void check_vehicle(const FaultVehicle& /*vehicle*/, std::string_view /*prefix*/) const {}

  // The effect of this fault on one run.
  virtual std::unique_ptr<FaultEffect> start(const FaultRun& run) const = 0;

 protected:
  virtual void check_params(std::string_view /*prefix*/) const {}
};

// A run's faults, in the scenario's order.
using FaultList = std::vector<std::shared_ptr<const Fault>>;

}  // namespace aerowrench::runtime
