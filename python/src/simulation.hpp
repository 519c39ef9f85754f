#pragma once
// aerowrench.Simulation: one scenario flown period by period from Python (docs/python.md). Each
// reset() builds the scenario's co-simulation afresh (experiment::ScenarioRun) and starts it in
// step-by-step mode (runtime::CoSimulation::start): the same sensors, zero-order hold, compute
// delay and log as `run`, the command of each period from the caller or, given None, from the
// passivity controller. The GIL is released while the physics runs.

#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "experiment/runner.hpp"

namespace aerowrench::python {

class Simulation {
 public:
  // seed, compensation and duration_s [s] replace the scenario's when given; out_dir: write
  // log.csv and summary.json there ("" : nothing). Builds the co-simulation (bad input raises
  // here); reset() starts it.
  Simulation(const experiment::Scenario& scenario, std::optional<unsigned long long> seed,
             std::optional<bool> compensation, std::optional<double> duration_s,
             std::string out_dir);

  // A fresh run; the observation of period 0.
  pybind11::dict reset();
  // (obs, info) after one control period under `command` (command.hpp).
  pybind11::tuple step(const pybind11::handle& command);
  // Ends the run (if it is not over) and returns summary.json as a dict.
  pybind11::object summary();
  // The rows completed so far, {column: numpy array} (docs/log-format.md).
  pybind11::dict log() const;

  const experiment::Scenario& scenario() const { return scenario_; }
  int rotor_count() const;
  std::vector<std::string> servo_joints() const;
  const runtime::ControllerStackConfig& controller_config() const;
  bool done() const { return outcome_.has_value(); }

 private:
  runtime::CoSimulation& co_simulation() const;
  // With the GIL released: the summary once begin_period() has said the run is over.
  void finish();

  experiment::Scenario scenario_;
  experiment::RunOptions options_;
  std::unique_ptr<experiment::ScenarioRun> run_;  // built, started by reset()
  bool started_run_ = false;                      // run_ was started: reset() builds another
  const runtime::PeriodObservation* observation_ = nullptr;
  pybind11::object last_observation_;
  std::optional<experiment::RunOutcome> outcome_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace aerowrench::python
