#pragma once
// The faults of a run (runtime/faults/fault.hpp; one file pair per type under runtime/faults/)
// applied where the period loop of runtime/co_simulation.cpp calls them: FaultEffects starts
// every fault's effect and calls their hooks, on the measured sample once per control period, on
// the rotors every physics step, on the servo targets once per period.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/faults/fault.hpp"
#include "runtime/sensor_suite.hpp"
#include "runtime/state_sensor.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/robot.hpp"

namespace aerowrench::runtime {

// What the servos were asked for and did at one control period (for the fault detector).
struct ServoObservation {
  Eigen::VectorXd commanded;  // targets before any stall [rad or m]
  Eigen::VectorXd q;          // joint positions [rad or m]
  Eigen::VectorXd qd;         // joint velocities [rad/s or m/s]
};

class FaultEffects {
 public:
  // `sensors`: the configured sensors (the σ of a burst); `seed`: the run's seed;
  // `servo_joints`: the servos' joints, in ServoSet order.
  FaultEffects(const FaultList& faults, const SensorSuiteParams& sensors, std::uint64_t seed,
               std::vector<std::string> servo_joints = {});

  bool acts_on_rotors() const { return !rotor_effects_.empty(); }
  bool acts_on_servos() const { return !servo_effects_.empty(); }

  // The measurement the controller gets at t_s [s] from the sensors' `measured`; `freshness`
  // receives which sensors delivered a new message. Call once per period with t_s increasing.
  BodyStateWorld apply_to_sample(double t_s, const BodyStateWorld& measured,
                                 SampleFreshness& freshness);
  // Every physics step at t_s [s]: each rotor's efficiency is the product of the factors of the
  // effects (1 without a fault).
  void apply_to_rotors(double t_s, sim::RotorSet& rotors) const;
  // At a period's start, before anything sets new targets: the servos get back the targets
  // they were commanded (stalls held them elsewhere over the last period).
  void restore_commanded_targets(sim::ServoSet& servos) const;
  // After the period's targets are set at t_s [s]: remembers them as commanded, then lets the
  // effects hold their joints. Returns what the detector sees.
  ServoObservation apply_to_servos(double t_s, sim::ServoSet& servos, const sim::Robot& robot);

 private:
  std::vector<std::unique_ptr<FaultEffect>> effects_;  // in the order of the list
  std::vector<const FaultEffect*> rotor_effects_;
  std::vector<FaultEffect*> servo_effects_;
  bool has_last_ = false;
  BodyStateWorld last_;  // what the controller got last period
  Eigen::VectorXd commanded_targets_;
};

// The configured std where it is > 0, else the sensor's default std (per component).
SensorSuiteParams nominal_sensor_noise(const SensorSuiteParams& sensors);

}  // namespace aerowrench::runtime
